target_sources(fsci_transfer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/broad_phase.cpp)
fsci_transfer_test(fsci-broadphase-test tests/broad_phase_test.cpp)
