// Cook's membrane through the whole application: the gmsh mesh of
// tests/data/cook_membrane.geo (N = 4, physical names), `Material law =
// nearly incompressible neo-Hookean` chosen by the factory, Q2 (so the P1
// dilatation), the application's Newton solver over 10 load steps, and the
// tip probe. The tip displacement must equal that of the serial Newton loop
// of cook_membrane_tests.cc on the same mesh (6.88212 mm, a different solver
// of the same discrete problem) to solver tolerance, on 1 and 2 ranks.
#include "solid_dealii/tests/solid_test_support.h"
#include "solid_dealii/thermo_elastic_problem.h"

#include <cstdlib>
#include <gtest/gtest.h>
#include <string>

namespace
{
  using fsci::solid::testing::parameters_from_text;

  TEST(CookMembraneApplication, TipDisplacementEqualsTheCellLevelSolve)
  {
    const char *data_directory = std::getenv("FSCI_SOLID_TEST_DATA");
    ASSERT_NE(data_directory, nullptr) << "FSCI_SOLID_TEST_DATA is not set";
    const auto parameters =
      parameters_from_text("cook_membrane.prm",
                           fsci::solid::testing::cook_membrane_parameter_text(
                             "cook_membrane_output"));
    fsci::solid::ThermoElasticProblem<2> problem(*parameters, MPI_COMM_WORLD);
    problem.run();
    ASSERT_TRUE(problem.run_summary().stable());

    const auto &last = problem.point_probes().last_values();
    ASSERT_EQ(last.size(), 1u);
    EXPECT_NEAR(last[0][1], 6.88212e-3, 2e-8);
  }
} // namespace
