// SolutionErrors: the L2 and H1-seminorm errors of the Verification section
// against closed forms. A field interpolated by an element that contains it
// has zero error; a zero field has the norms of the exact solution, which are
// integrals of polynomials that the quadrature integrates exactly. Bad
// expressions are input errors naming the entry.
#include "solid_dealii/input_error.h"
#include "solid_dealii/run_summary.h"
#include "solid_dealii/solution_errors.h"

#include <cmath>
#include <deal.II/base/function_parser.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/numerics/vector_tools.h>
#include <gtest/gtest.h>
#include <regex>

namespace
{
  using namespace dealii;
  using fsci::solid::RunSummary;
  using fsci::solid::SolutionErrors;
  using fsci::solid::VerificationParameters;

  /** A value of the summary's JSON (the pipeline's reading of it). */
  double
  summary_value(const RunSummary &summary, const std::string &name)
  {
    std::smatch       match;
    const std::string json = summary.to_json();
    if (!std::regex_search(json,
                           match,
                           std::regex("\"" + name + "\": ([-+0-9.eE]+)")))
      return std::nan("");
    return std::stod(match[1]);
  }

  /**
   * A field on the unit square/cube (8 cells across, distributed): the
   * interpolant of `expressions` (empty: zero), with ghost entries.
   */
  template <int dim>
  struct Field
  {
    Field(const unsigned int              degree,
          const unsigned int              n_components,
          const std::vector<std::string> &expressions)
        : triangulation(MPI_COMM_WORLD)
        , fe(FE_Q<dim>(degree), n_components)
        , dofs(triangulation)
    {
      GridGenerator::hyper_cube(triangulation);
      triangulation.refine_global(3);
      dofs.distribute_dofs(fe);
      IndexSet relevant;
      DoFTools::extract_locally_relevant_dofs(dofs, relevant);
      TrilinosWrappers::MPI::Vector owned(dofs.locally_owned_dofs(),
                                          MPI_COMM_WORLD);
      if (!expressions.empty())
        {
          FunctionParser<dim> function(n_components);
          function.initialize(dim == 2 ? "x,y" : "x,y,z",
                              expressions,
                              {{"pi", numbers::PI}});
          VectorTools::interpolate(dofs, function, owned);
        }
      solution.reinit(dofs.locally_owned_dofs(), relevant, MPI_COMM_WORLD);
      solution = owned;
    }

    parallel::distributed::Triangulation<dim> triangulation;
    FESystem<dim>                             fe;
    DoFHandler<dim>                           dofs;
    TrilinosWrappers::MPI::Vector             solution;
  };


  TEST(SolutionErrors, ZeroForAFieldTheElementContains)
  {
    VerificationParameters parameters;
    parameters.exact_displacement = "x*x - 2*x*y; 3*y*y*x + t";
    parameters.exact_temperature  = "1 + x*y*y";
    const Field<2> displacement(2, 2, {"x*x - 2*x*y", "3*y*y*x + 0.5"});
    const Field<2> temperature(2, 1, {"1 + x*y*y"});
    RunSummary     summary;
    SolutionErrors<2>(parameters, "zero.prm")
      .record(0.5,
              displacement.dofs,
              displacement.solution,
              temperature.dofs,
              temperature.solution,
              summary);
    for (const std::string name : {"displacement_L2_error",
                                   "displacement_H1_seminorm_error",
                                   "temperature_L2_error",
                                   "temperature_H1_seminorm_error"})
      EXPECT_LT(summary_value(summary, name), 1e-10) << name;
  }


  TEST(SolutionErrors, NormsOfTheExactSolutionAgainstAZeroField)
  {
    // u = (x² y, 0, z): ‖u‖² = 1/15 + 1/3, |u|²_H1 = ∫ 4x²y² + x⁴ + 1
    // = 4/9 + 1/5 + 1; T = x y z: ‖T‖² = 1/27, |T|²_H1 = 3/9.
    VerificationParameters parameters;
    parameters.exact_displacement = "x*x*y; 0; z";
    parameters.exact_temperature  = "x*y*z";
    const Field<3> displacement(1, 3, {});
    const Field<3> temperature(1, 1, {});
    RunSummary     summary;
    SolutionErrors<3>(parameters, "norms.prm")
      .record(0.,
              displacement.dofs,
              displacement.solution,
              temperature.dofs,
              temperature.solution,
              summary);
    EXPECT_NEAR(summary_value(summary, "displacement_L2_error"),
                std::sqrt(1. / 15 + 1. / 3),
                1e-12);
    EXPECT_NEAR(summary_value(summary, "displacement_H1_seminorm_error"),
                std::sqrt(4. / 9 + 1. / 5 + 1.),
                1e-9);
    EXPECT_NEAR(summary_value(summary, "temperature_L2_error"),
                std::sqrt(1. / 27),
                1e-12);
    EXPECT_NEAR(summary_value(summary, "temperature_H1_seminorm_error"),
                std::sqrt(1. / 3),
                1e-9);
  }


  TEST(SolutionErrors, OnlyTheFieldsWithAnExactSolution)
  {
    VerificationParameters parameters;
    parameters.exact_temperature = "x";
    const Field<2> displacement(1, 2, {});
    const Field<2> temperature(1, 1, {"x"});
    RunSummary     summary;
    SolutionErrors<2>(parameters, "some.prm")
      .record(0.,
              displacement.dofs,
              displacement.solution,
              temperature.dofs,
              temperature.solution,
              summary);
    EXPECT_TRUE(std::isnan(summary_value(summary, "displacement_L2_error")));
    EXPECT_LT(summary_value(summary, "temperature_L2_error"), 1e-12);
  }


  TEST(SolutionErrors, BadExpressionsNameTheEntry)
  {
    const auto message = [](const std::string &displacement,
                            const std::string &temperature) {
      VerificationParameters parameters;
      parameters.exact_displacement = displacement;
      parameters.exact_temperature  = temperature;
      try
        {
          SolutionErrors<2>(parameters, "bad.prm");
        }
      catch (const fsci::solid::InputError &error)
        {
          return std::string(error.what());
        }
      return std::string("no error");
    };
    EXPECT_EQ(message("x; y; 0", ""),
              "parameter file 'bad.prm', entry 'Verification/Exact "
              "displacement' = 'x; y; 0': expected 2 expression(s) "
              "separated by ';', found 3");
    EXPECT_NE(message("", "sin(w)")
                .find("parameter file 'bad.prm', entry 'Verification/Exact "
                      "temperature' = 'sin(w)': "),
              std::string::npos);
  }
} // namespace
