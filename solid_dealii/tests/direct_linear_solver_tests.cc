// `Linear solver/Type = direct` (Trilinos Amesos KLU) against the default CG
// + ML AMG, on 1 and 2 ranks: on a small well-conditioned problem (a linear
// elastic Q2 cantilever, ν = 0.3) both solves must give the same
// displacements to 1e-8 relative; and the nearly incompressible Cook's
// membrane (N = 4, Q2–P1, 10 load steps of Newton) must run with it to the
// tip displacement of the CG run, 6.88212 mm
// (cook_membrane_application_tests.cc). The summary's linear_iterations_total =
// 0 shows the direct path was taken.
#include "solid_dealii/tests/solid_test_support.h"
#include "solid_dealii/thermo_elastic_problem.h"

#include <cstdlib>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace
{
  using fsci::solid::testing::parameters_from_text;

  /** A value of the summary's `values` (the JSON text: no getter exists). */
  double
  summary_value(const fsci::solid::RunSummary &summary, const std::string &name)
  {
    const std::string json = summary.to_json();
    const std::string key  = "\"" + name + "\": ";
    const auto        at   = json.find(key);
    EXPECT_NE(at, std::string::npos) << name << " not in " << json;
    return at == std::string::npos ? -1. :
                                     std::stod(json.substr(at + key.size()));
  }

  std::string
  linear_solver_section(const std::string &type)
  {
    return "subsection Linear solver\n"
           "  set Type = " +
           type +
           "\n"
           "  set Relative tolerance = 1e-13\n"
           "end\n";
  }

  /** Probe displacements (x, y per probe) of a Q2 cantilever 4 × 1 m,
   * clamped at x = 0, a shear traction at x = 4. */
  std::vector<double>
  cantilever_probes(const std::string &type)
  {
    const auto parameters = parameters_from_text(
      "cantilever_" + type + ".prm",
      "subsection Mesh\n"
      "  set Dimension = 2\n"
      "  set Source = rectangle\n"
      "  set Lower corner = 0, 0\n"
      "  set Upper corner = 4, 1\n"
      "  set Subdivisions = 8, 2\n"
      "  set Global refinements = 1\n"
      "  set Polynomial degree = 2\n"
      "end\n"
      "subsection Materials\n"
      "  subsection solid\n"
      "    set Young's modulus = 2e11\n"
      "    set Poisson's ratio = 0.3\n"
      "  end\n"
      "end\n"
      "subsection Boundary conditions\n"
      "  set Boundaries = x_min, x_max\n"
      "  subsection x_min\n"
      "    set Mechanical type = displacement\n"
      "    set Constrained components = x, y\n"
      "  end\n"
      "  subsection x_max\n"
      "    set Mechanical type = traction\n"
      "    set Traction = 1e6 * y; -1e6\n"
      "  end\n"
      "end\n" +
        linear_solver_section(type) +
        "subsection Output\n"
        "  set Directory = cantilever_" +
        type +
        "\n"
        "  set Interval = 0\n"
        "  set Probes = tip: 4, 0.5; middle: 2, 1; quarter: 1, 0.25\n"
        "end\n");
    fsci::solid::ThermoElasticProblem<2> problem(*parameters, MPI_COMM_WORLD);
    problem.run();
    EXPECT_TRUE(problem.run_summary().stable());
    if (type == "direct")
      {
        EXPECT_EQ(summary_value(problem.run_summary(),
                                "linear_iterations_total"),
                  0.);
      }
    std::vector<double> displacements;
    for (const auto &probe : problem.point_probes().last_values())
      displacements.insert(displacements.end(), {probe[0], probe[1]});
    return displacements;
  }

  TEST(DirectLinearSolver, EqualsConjugateGradientsOnAWellConditionedCase)
  {
    const std::vector<double> cg     = cantilever_probes("cg");
    const std::vector<double> direct = cantilever_probes("direct");
    ASSERT_EQ(cg.size(), 6u);
    ASSERT_EQ(direct.size(), cg.size());
    const double scale = std::abs(cg[1]); // the tip deflection
    ASSERT_GT(scale, 1e-6);
    for (unsigned int i = 0; i < cg.size(); ++i)
      EXPECT_NEAR(direct[i], cg[i], 1e-8 * scale) << "component " << i;
  }

  TEST(DirectLinearSolver, SolvesNearlyIncompressibleCookMembrane)
  {
    const char *data_directory = std::getenv("FSCI_SOLID_TEST_DATA");
    ASSERT_NE(data_directory, nullptr) << "FSCI_SOLID_TEST_DATA is not set";
    const auto parameters =
      parameters_from_text("cook_membrane_direct.prm",
                           fsci::solid::testing::cook_membrane_parameter_text(
                             "cook_membrane_direct_output",
                             linear_solver_section("direct")));
    fsci::solid::ThermoElasticProblem<2> problem(*parameters, MPI_COMM_WORLD);
    problem.run();
    ASSERT_TRUE(problem.run_summary().stable());
    EXPECT_EQ(summary_value(problem.run_summary(), "linear_iterations_total"),
              0.);

    const auto &last = problem.point_probes().last_values();
    ASSERT_EQ(last.size(), 1u);
    EXPECT_NEAR(last[0][1], 6.88212e-3, 2e-8);
  }
} // namespace
