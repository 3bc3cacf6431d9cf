target_sources(fsci_coupler PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/channel.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/file_channel.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/message_codec.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mpi_port_channel.cpp)
# The watchdog of the mpi_ports transport is a thread.
find_package(Threads REQUIRED)
target_link_libraries(fsci_coupler PUBLIC Threads::Threads)

if(FSCI_BUILD_TESTS)
  # One side of a channel as a program of its own, so that the tests can run
  # the two sides as two separate processes (two mpiruns for mpi-ports).
  add_executable(coupler_channel_peer tests/channel_peer.cpp)
  target_link_libraries(coupler_channel_peer PRIVATE fsci::coupler)

  fsci_coupler_test(coupler_channel_tests
    tests/message_codec_tests.cpp
    tests/channel_tests.cpp)
  add_dependencies(coupler_channel_tests coupler_channel_peer)
  target_compile_definitions(coupler_channel_tests PRIVATE
    FSCI_COUPLER_CHANNEL_PEER="$<TARGET_FILE:coupler_channel_peer>"
    FSCI_COUPLER_MPIRUN="${FSCI_COUPLER_MPIRUN}"
    FSCI_COUPLER_OMPI_SERVER="${FSCI_COUPLER_OMPI_SERVER}")
endif()
