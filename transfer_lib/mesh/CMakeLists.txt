target_sources(fsci_transfer PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cell_decomposition.cpp)
fsci_transfer_test(fsci-mesh-test tests/mesh_test.cpp)
