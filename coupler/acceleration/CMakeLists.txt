target_sources(fsci_coupler PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/acceleration.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/convergence.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/weighted_vectors.cpp)

if(FSCI_BUILD_TESTS)
  fsci_coupler_test(coupler_acceleration_tests
    tests/acceleration_tests.cpp
    tests/convergence_tests.cpp)
endif()
