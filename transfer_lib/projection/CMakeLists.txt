target_sources(fsci_transfer PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/cell_functions.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/l2_projection.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sparse_matrix.cpp)

fsci_transfer_test(fsci-projection-test
  tests/cell_functions_test.cpp
  tests/projection_test.cpp)
