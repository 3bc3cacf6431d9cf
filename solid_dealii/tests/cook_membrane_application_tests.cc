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
    const auto parameters = parameters_from_text(
      "cook_membrane.prm",
      "subsection Mesh\n"
      "  set Dimension = 2\n"
      "  set Source = gmsh\n"
      "  set Gmsh file = " +
        std::string(data_directory) +
        "/cook_membrane_4.msh\n"
        "  set Polynomial degree = 2\n"
        "end\n"
        "subsection Materials\n"
        "  set Bodies = membrane\n"
        "  subsection membrane\n"
        "    set Material law = nearly incompressible neo-Hookean\n"
        // μ = 80.194 MPa, ν = 0.4999: E = 2 μ (1 + ν).
        "    set Young's modulus = 240565961.2\n"
        "    set Poisson's ratio = 0.4999\n"
        "  end\n"
        "end\n"
        "subsection Boundary conditions\n"
        "  set Boundaries = clamped, loaded\n"
        "  subsection clamped\n"
        "    set Mechanical type = displacement\n"
        "    set Constrained components = x, y\n"
        "    set Displacement = 0; 0\n"
        "  end\n"
        "  subsection loaded\n"
        "    set Mechanical type = traction\n"
        "    set Traction = 0; 6.25e6 * t\n"
        "  end\n"
        "end\n"
        "subsection Time\n"
        "  set Scheme = quasi-static\n"
        "  set End time = 1\n"
        "  set Time step = 0.1\n"
        "end\n"
        "subsection Output\n"
        "  set Directory = cook_membrane_output\n"
        "  set Interval = 0\n"
        "  set Probes = tip: 0.048, 0.060\n"
        "end\n");
    fsci::solid::ThermoElasticProblem<2> problem(*parameters, MPI_COMM_WORLD);
    problem.run();
    ASSERT_TRUE(problem.run_summary().stable());

    const auto &last = problem.point_probes().last_values();
    ASSERT_EQ(last.size(), 1u);
    EXPECT_NEAR(last[0][1], 6.88212e-3, 2e-8);
  }
} // namespace
