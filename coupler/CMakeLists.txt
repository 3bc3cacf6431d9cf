# coupler: the exchange between the coupled programs (channel/) and the
# fixed-point acceleration of their Picard loop (acceleration/). Plain C++17
# and MPI: no OpenFOAM or deal.II type, so the OpenFOAM fluid library (built
# with wmake, -std=c++17) and the deal.II solid driver both link it.
find_package(MPI REQUIRED COMPONENTS CXX)

add_library(fsci_coupler STATIC)
add_library(fsci::coupler ALIAS fsci_coupler)
# Headers are included as "coupler/<module>/<header>.hpp".
target_include_directories(fsci_coupler PUBLIC ${PROJECT_SOURCE_DIR})
# MPI without its C++ bindings: they would have to be linked into the
# OpenFOAM library too (OpenFOAM itself compiles with OMPI_SKIP_MPICXX).
target_link_libraries(fsci_coupler PUBLIC MPI::MPI_CXX)
target_compile_definitions(fsci_coupler PUBLIC OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
target_compile_features(fsci_coupler PUBLIC cxx_std_17)
target_compile_options(fsci_coupler PRIVATE -Wall -Wextra)
# Linked into an OpenFOAM shared library.
set_target_properties(fsci_coupler PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(FSCI_BUILD_TESTS)
  find_program(FSCI_COUPLER_MPIRUN NAMES mpirun mpiexec REQUIRED)
  find_program(FSCI_COUPLER_OMPI_SERVER NAMES ompi-server REQUIRED)
endif()

# fsci_coupler_test(<name> <sources...>): one gtest executable of a module,
# registered with ctest test by test (names "<suite>.<test>" of the
# coupler_*_tests executables).
function(fsci_coupler_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE fsci::coupler GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES
    TEST_PREFIX "coupler."
    PROPERTIES ENVIRONMENT
      "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endfunction()

add_subdirectory(channel)
add_subdirectory(acceleration)
