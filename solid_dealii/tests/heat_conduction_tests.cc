// heat_conduction: the steady manufactured solution T = sin(πx) sin(πy)
// (sin(πz) in 3D) and the transient half-space solution
// T = T0 + (Ts − T0) erfc(x / (2 √(κ t))).
#include "solid_dealii/heat_solver.h"
#include "solid_dealii/solid_model.h"
#include "solid_dealii/tests/solid_test_support.h"

#include <cmath>
#include <deal.II/base/function_parser.h>
#include <gtest/gtest.h>
#include <sstream>
#include <vector>

namespace
{
  using namespace dealii;
  using fsci::solid::testing::is_root;
  using fsci::solid::testing::parameters_from_text;

  /**
   * Unit square/cube, T = 0 on every face, k = 2, ρ = 3, ρ q = k dim π² T:
   * the steady solution is the product of sines.
   */
  template <int dim>
  double
  manufactured_l2_error(const unsigned int refinements)
  {
    const std::string sines =
      dim == 2 ? "sin(pi*x)*sin(pi*y)" : "sin(pi*x)*sin(pi*y)*sin(pi*z)";
    std::ostringstream prm;
    prm << "subsection Mesh\n"
        << "  set Dimension = " << dim << "\n"
        << "  set Lower corner = " << (dim == 2 ? "0, 0" : "0, 0, 0") << "\n"
        << "  set Upper corner = " << (dim == 2 ? "1, 1" : "1, 1, 1") << "\n"
        << "  set Subdivisions = " << (dim == 2 ? "1, 1" : "1, 1, 1") << "\n"
        << "  set Global refinements = " << refinements << "\n"
        << "end\n"
        << "subsection Materials\n"
        << "  subsection solid\n"
        << "    set Thermal conductivity = 2\n"
        << "    set Density = 3\n"
        << "  end\n"
        << "end\n"
        << "subsection Boundary conditions\n"
        << "  set Boundaries = x_min, x_max, y_min, y_max"
        << (dim == 3 ? ", z_min, z_max" : "") << "\n";
    for (const std::string face :
         {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"})
      if (dim == 3 || face[0] != 'z')
        prm << "  subsection " << face << "\n"
            << "    set Thermal type = temperature\n"
            << "    set Temperature = 0\n"
            << "  end\n";
    prm << "end\n"
        << "subsection Heat\n"
        << "  set Enabled = true\n"
        << "  set Transient = false\n"
        << "  set Heat source = 2 * " << dim << " * pi^2 * " << sines
        << " / 3\n"
        << "end\n"
        << "subsection Linear solver\n"
        << "  set Relative tolerance = 1e-12\n"
        << "end\n";
    const auto parameters =
      parameters_from_text("manufactured_heat_" + std::to_string(dim) + "d.prm",
                           prm.str());
    fsci::solid::SolidModel<dim> model(*parameters, MPI_COMM_WORLD);
    fsci::solid::HeatSolver<dim> heat(model);
    heat.setup();
    model.set_time(1.);
    heat.advance(0., 1.);
    FunctionParser<dim> exact(sines,
                              "pi=3.141592653589793",
                              dim == 2 ? "x,y" : "x,y,z");
    return heat.l2_error(exact);
  }

  template <int dim>
  void
  check_manufactured_order(const std::vector<unsigned int> &refinements,
                           const double                     finest_error_bound)
  {
    std::vector<double> errors;
    for (const unsigned int r : refinements)
      errors.push_back(manufactured_l2_error<dim>(r));
    for (unsigned int i = 1; i < errors.size(); ++i)
      {
        const double order = std::log2(errors[i - 1] / errors[i]);
        if (is_root())
          std::cout << "  [" << dim << "D Q1] h = 1/" << (1u << refinements[i])
                    << ": L2 error " << errors[i] << ", order " << order
                    << std::endl;
        EXPECT_GT(order, 1.9);
        EXPECT_LT(order, 2.1);
      }
    EXPECT_LT(errors.back(), finest_error_bound);
  }

  TEST(HeatConduction, SteadyManufacturedSolutionConvergesAtOrderTwoIn2D)
  {
    // The Q1 interpolation error of the sines at h = 1/64 is ≈ 1e-4.
    check_manufactured_order<2>({3, 4, 5, 6}, 2e-4);
  }

  TEST(HeatConduction, SteadyManufacturedSolutionConvergesAtOrderTwoIn3D)
  {
    check_manufactured_order<3>({2, 3, 4}, 5e-3);
  }

  /**
   * A strip [0, 1] x [0, 0.02] at T0 = 300 K whose face x = 0 is held at
   * Ts = 400 K from t = 0 on; κ = k / (ρ c) = 1e-2 m²/s, t_end = 0.25 s, so the
   * heated layer 2 √(κ t) = 0.1 stays far from the insulated end x = 1 and
   * the half-space solution holds to 1e-20. Returns the L2 error relative to
   * (Ts − T0) times the square root of the strip's area.
   */
  double
  half_space_relative_error(const double theta, const unsigned int n_steps)
  {
    const double       end_time = 0.25;
    std::ostringstream prm;
    prm << "subsection Mesh\n"
        << "  set Dimension = 2\n"
        << "  set Lower corner = 0, 0\n"
        << "  set Upper corner = 1, 0.02\n"
        << "  set Subdivisions = 400, 8\n"
        << "end\n"
        << "subsection Materials\n"
        << "  subsection solid\n"
        << "    set Thermal conductivity = 10\n"
        << "    set Density = 1000\n"
        << "    set Specific heat capacity = 1\n"
        << "  end\n"
        << "end\n"
        << "subsection Boundary conditions\n"
        << "  set Boundaries = x_min\n"
        << "  subsection x_min\n"
        << "    set Thermal type = temperature\n"
        << "    set Temperature = 400\n"
        << "  end\n"
        << "end\n"
        << "subsection Heat\n"
        << "  set Enabled = true\n"
        << "  set Theta = " << theta << "\n"
        << "  set Initial temperature = 300\n"
        << "end\n"
        << "subsection Linear solver\n"
        << "  set Relative tolerance = 1e-12\n"
        << "end\n";
    const auto parameters =
      parameters_from_text("half_space_heat.prm", prm.str());
    fsci::solid::SolidModel<2> model(*parameters, MPI_COMM_WORLD);
    fsci::solid::HeatSolver<2> heat(model);
    heat.setup();
    const double time_step = end_time / n_steps;
    for (unsigned int step = 1; step <= n_steps; ++step)
      {
        model.set_time(step * time_step);
        heat.advance((step - 1) * time_step, step * time_step);
      }
    const FunctionParser<2> exact("300 + 100 * erfc(x / (2 * sqrt(1e-2 * " +
                                    std::to_string(end_time) + ")))",
                                  "",
                                  "x,y");
    return heat.l2_error(exact) / (100. * std::sqrt(0.02));
  }

  TEST(HeatConduction, TransientHalfSpaceMatchesErfcSolution)
  {
    const double crank_nicolson = half_space_relative_error(0.5, 100);
    const double implicit_euler = half_space_relative_error(1.0, 100);
    if (is_root())
      std::cout << "  [erfc half-space, h = 1/400, 100 steps] relative L2 "
                   "error: Crank-Nicolson "
                << crank_nicolson << ", implicit Euler " << implicit_euler
                << std::endl;
    EXPECT_LT(crank_nicolson, 1e-3);
    EXPECT_LT(implicit_euler, 1e-3);
  }
} // namespace
