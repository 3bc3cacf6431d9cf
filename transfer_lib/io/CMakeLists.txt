# io: readers of the mesh files of the pipeline (gmsh .msh, OpenFOAM polyMesh).
find_package(ZLIB REQUIRED)

target_sources(fsci_transfer PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/text_scanner.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gmsh_reader.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/openfoam_reader.cpp)
target_link_libraries(fsci_transfer PRIVATE ZLIB::ZLIB)

fsci_transfer_test(io_gmsh_reader_test tests/gmsh_reader_test.cpp)
fsci_transfer_test(io_openfoam_reader_test tests/openfoam_reader_test.cpp)
