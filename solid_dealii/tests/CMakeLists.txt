# The solid's tests: gtest executables with an MPI-aware main. Each one runs
# on 1 and on 2 ranks and asserts the same numbers on both, which is how the
# "same results on 1 and 2 ranks" requirement is checked.
find_program(FSCI_MPIEXEC NAMES mpirun mpiexec REQUIRED)

function(fsci_solid_test name)
  add_executable(${name} ${ARGN} mpi_test_main.cc)
  deal_ii_setup_target(${name} RELEASE)
  target_link_libraries(${name} fsci_solid GTest::gtest)
  foreach(ranks 1 2)
    # One working directory per rank count: the tests write parameter files
    # and fields, and ctest -j may run both variants at once.
    set(run_directory ${CMAKE_CURRENT_BINARY_DIR}/np${ranks})
    file(MAKE_DIRECTORY ${run_directory})
    add_test(NAME solid.${name}.np${ranks}
      COMMAND ${FSCI_MPIEXEC} -np ${ranks} --oversubscribe
              $<TARGET_FILE:${name}>
      WORKING_DIRECTORY ${run_directory})
    # Open MPI refuses root without both variables; the machines here run
    # the tests as root.
    set_tests_properties(solid.${name}.np${ranks} PROPERTIES
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;FSCI_SOLID_TEST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data"
      PROCESSORS ${ranks})
  endforeach()
endfunction()

fsci_solid_test(solid_thermal_expansion_tests thermal_expansion_tests.cc)
fsci_solid_test(solid_elasticity_loads_tests elasticity_loads_tests.cc)
fsci_solid_test(solid_heat_conduction_tests heat_conduction_tests.cc)
fsci_solid_test(solid_input_tests input_tests.cc)
fsci_solid_test(solid_field_output_tests field_output_tests.cc)
fsci_solid_test(solid_cantilever_dynamics_tests cantilever_dynamics_tests.cc)
fsci_solid_test(solid_coupling_tests coupling_tests.cc)

# Material-point tests of the finite-strain laws: no mesh, no MPI, so one
# process and gtest's own main; the laws are header-only, so the test does
# not wait for the fsci_solid library.
add_executable(solid_finite_strain_material_tests
  finite_strain_material_tests.cc)
deal_ii_setup_target(solid_finite_strain_material_tests RELEASE)
target_include_directories(solid_finite_strain_material_tests
  PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(solid_finite_strain_material_tests GTest::gtest_main)
add_test(NAME solid.solid_finite_strain_material_tests
  COMMAND solid_finite_strain_material_tests)
