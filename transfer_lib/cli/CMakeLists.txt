# cli: the fsci-transfer command of the pipeline (metrics.json, fields as
# HDF5 + XDMF). Its pieces are a static library so the tests can use them.
# FindHDF5 probes its C library with a C compile.
enable_language(C)
find_package(HDF5 REQUIRED COMPONENTS C)

add_library(fsci_transfer_cli STATIC
  discrete_fields.cpp
  field_output.cpp
  json_object.cpp
  transfer_command.cpp)
target_link_libraries(fsci_transfer_cli PUBLIC fsci::transfer PRIVATE HDF5::HDF5)
# Debian's parallel HDF5 flavour includes mpi.h from its headers.
if(HDF5_IS_PARALLEL)
  find_package(MPI REQUIRED COMPONENTS C)
  target_link_libraries(fsci_transfer_cli PRIVATE MPI::MPI_C)
endif()
target_compile_options(fsci_transfer_cli PRIVATE -Wall -Wextra)

add_executable(fsci-transfer main.cpp)
target_link_libraries(fsci-transfer PRIVATE fsci_transfer_cli)

if(FSCI_BUILD_TESTS)
  fsci_transfer_test(cli_discrete_fields_test tests/discrete_fields_test.cpp)
  target_link_libraries(cli_discrete_fields_test PRIVATE fsci_transfer_cli)
  fsci_transfer_test(cli_field_output_test tests/field_output_test.cpp)
  target_link_libraries(cli_field_output_test PRIVATE fsci_transfer_cli HDF5::HDF5)

  # The command itself on the io/ fixtures: metrics values and bad options.
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME cli_fsci_transfer_command
    COMMAND Python3::Interpreter
            ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_fsci_transfer.py
            $<TARGET_FILE:fsci-transfer>
            ${CMAKE_CURRENT_SOURCE_DIR}/../io/tests/data)
endif()
