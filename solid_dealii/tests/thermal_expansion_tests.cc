// thermal_expansion: a bar (3D) and a plane-strain plate (2D) under a uniform
// temperature rise ΔT with roller supports chosen so that each case has a
// closed-form, spatially constant stress and a linear displacement. Q1
// represents both exactly, so the only error is the solver's: asserted to
// 1e-8 relative.
#include "solid_dealii/elasticity_solver.h"
#include "solid_dealii/heat_solver.h"
#include "solid_dealii/solid_model.h"
#include "solid_dealii/tests/solid_test_support.h"
#include "solid_dealii/thermo_elastic_problem.h"

#include <deal.II/base/function.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/mapping_q1.h>
#include <gtest/gtest.h>
#include <map>
#include <sstream>

namespace
{
  using namespace dealii;
  using fsci::solid::testing::parameters_from_text;

  constexpr double youngs_modulus        = 200e9;
  constexpr double poisson_ratio         = 0.3;
  constexpr double alpha                 = 1.2e-5;
  constexpr double reference_temperature = 293.15;
  constexpr double temperature_rise      = 100.;
  constexpr double thermal_strain        = alpha * temperature_rise;
  constexpr double thermal_stress_scale =
    youngs_modulus * alpha * temperature_rise;
  constexpr double relative_tolerance = 1e-8;

  /** u_i = strain_i x_i: the supports sit on the planes x_i = 0. */
  template <int dim>
  class LinearDisplacement : public Function<dim>
  {
  public:
    explicit LinearDisplacement(const Tensor<1, dim> &strains)
        : Function<dim>(dim)
        , strains(strains)
    {
    }

    double
    value(const Point<dim> &p, const unsigned int component) const override
    {
      return strains[component] * p[component];
    }

  private:
    const Tensor<1, dim> strains;
  };

  /**
   * A 2 x 1 (x 1) block with zero-displacement rollers: each entry of
   * `rollers` is a boundary of the built-in box and the components held
   * there. ΔT = 100 K, heat off (the temperature stays uniform).
   */
  std::string
  block_parameters(const unsigned int                        dim,
                   const std::map<std::string, std::string> &rollers,
                   const double                              temperature)
  {
    std::ostringstream prm;
    prm << "subsection Mesh\n"
        << "  set Dimension = " << dim << "\n"
        << "  set Source = rectangle\n"
        << "  set Lower corner = " << (dim == 2 ? "0, 0" : "0, 0, 0") << "\n"
        << "  set Upper corner = " << (dim == 2 ? "2, 1" : "2, 1, 1") << "\n"
        << "  set Subdivisions = " << (dim == 2 ? "4, 2" : "4, 2, 2") << "\n"
        << "  set Global refinements = " << (dim == 2 ? 1 : 0) << "\n"
        << "end\n"
        << "subsection Materials\n"
        << "  set Bodies = solid\n"
        << "  subsection solid\n"
        << "    set Young's modulus = " << youngs_modulus << "\n"
        << "    set Poisson's ratio = " << poisson_ratio << "\n"
        << "    set Thermal expansion coefficient = " << alpha << "\n"
        << "  end\n"
        << "end\n"
        << "subsection Boundary conditions\n"
        << "  set Boundaries = ";
    std::string separator;
    for (const auto &roller : rollers)
      {
        prm << separator << roller.first;
        separator = ", ";
      }
    prm << "\n";
    for (const auto &roller : rollers)
      prm << "  subsection " << roller.first << "\n"
          << "    set Mechanical type = displacement\n"
          << "    set Constrained components = " << roller.second << "\n"
          << "  end\n";
    prm << "end\n"
        << "subsection Heat\n"
        << "  set Enabled = false\n"
        << "  set Initial temperature = " << temperature << "\n"
        << "  set Reference temperature = " << reference_temperature << "\n"
        << "end\n"
        << "subsection Linear solver\n"
        << "  set Relative tolerance = 1e-13\n"
        << "end\n"
        << "subsection Output\n"
        << "  set Interval = 0\n"
        << "end\n";
    return prm.str();
  }

  /**
   * Run the case and check the stress (relative to E α ΔT) and the nodal
   * displacement (relative to α ΔT times the block length 2).
   */
  template <int dim>
  void
  check_case(const std::string                        &name,
             const std::map<std::string, std::string> &rollers,
             const SymmetricTensor<2, dim>            &expected_stress,
             const Tensor<1, dim>                     &expected_strains)
  {
    const auto parameters = parameters_from_text(
      name + ".prm",
      block_parameters(dim, rollers, reference_temperature + temperature_rise));
    fsci::solid::ThermoElasticProblem<dim> problem(*parameters, MPI_COMM_WORLD);
    problem.run();

    const double stress_error =
      problem.elasticity().max_stress_deviation(expected_stress) /
      thermal_stress_scale;
    const double displacement_error =
      problem.elasticity().max_nodal_displacement_deviation(
        LinearDisplacement<dim>(expected_strains)) /
      (2. * thermal_strain);
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::cout << "  [" << name << "] relative stress error " << stress_error
                << ", relative displacement error " << displacement_error
                << std::endl;
    EXPECT_LT(stress_error, relative_tolerance);
    EXPECT_LT(displacement_error, relative_tolerance);
  }

  const double nu = poisson_ratio;

  // 2D plane strain ---------------------------------------------------------

  TEST(ThermalExpansion, FreePlaneStrainPlateExpandsByOnePlusNuAlphaDeltaT)
  {
    // Rollers on x = 0 (u_x = 0) and y = 0 (u_y = 0) only remove the rigid
    // motions: the plate is free, σ = 0 in plane, ε = (1 + ν) α ΔT because
    // ε_zz = 0 pushes the expansion into the plane.
    Tensor<1, 2> strains;
    strains[0] = strains[1] = (1. + nu) * thermal_strain;
    check_case<2>("free_plate_2d",
                  {{"x_min", "x"}, {"y_min", "y"}},
                  SymmetricTensor<2, 2>(),
                  strains);
  }

  TEST(ThermalExpansion,
       PlaneStrainPlateHeldInXGivesMinusEAlphaDeltaTOverOneMinusNu)
  {
    // u_x = 0 on both x faces, y free: with ε_xx = ε_zz = 0 and σ_yy = 0,
    // σ_xx = σ_zz = −E α ΔT / (1 − ν), ε_yy = (1 + ν) α ΔT / (1 − ν).
    SymmetricTensor<2, 2> stress;
    stress[0][0] = -thermal_stress_scale / (1. - nu);
    Tensor<1, 2> strains;
    strains[1] = (1. + nu) / (1. - nu) * thermal_strain;
    check_case<2>("held_x_plate_2d",
                  {{"x_min", "x"}, {"x_max", "x"}, {"y_min", "y"}},
                  stress,
                  strains);
  }

  TEST(ThermalExpansion,
       FullyConstrainedPlaneStrainPlateGivesMinusEAlphaDeltaTOverOneMinusTwoNu)
  {
    // Every boundary held in every component: ε = 0, σ = −E α ΔT/(1 − 2ν) I.
    SymmetricTensor<2, 2> stress =
      -thermal_stress_scale / (1. - 2. * nu) * unit_symmetric_tensor<2>();
    check_case<2>("clamped_plate_2d",
                  {{"x_min", "x, y"},
                   {"x_max", "x, y"},
                   {"y_min", "x, y"},
                   {"y_max", "x, y"}},
                  stress,
                  Tensor<1, 2>());
  }

  // 3D ----------------------------------------------------------------------

  TEST(ThermalExpansion, FreeBarExpandsByAlphaDeltaT)
  {
    // Rollers on the three planes x_i = 0: free expansion, ε = α ΔT, σ = 0.
    Tensor<1, 3> strains;
    strains[0] = strains[1] = strains[2] = thermal_strain;
    check_case<3>("free_bar_3d",
                  {{"x_min", "x"}, {"y_min", "y"}, {"z_min", "z"}},
                  SymmetricTensor<2, 3>(),
                  strains);
  }

  TEST(ThermalExpansion, BarHeldAxiallyGivesMinusEAlphaDeltaT)
  {
    // u_x = 0 on both ends, the sides free: uniaxial σ_xx = −E α ΔT and
    // the lateral strains (1 + ν) α ΔT.
    SymmetricTensor<2, 3> stress;
    stress[0][0] = -thermal_stress_scale;
    Tensor<1, 3> strains;
    strains[1] = strains[2] = (1. + nu) * thermal_strain;
    check_case<3>(
      "held_x_bar_3d",
      {{"x_min", "x"}, {"x_max", "x"}, {"y_min", "y"}, {"z_min", "z"}},
      stress,
      strains);
  }

  TEST(ThermalExpansion,
       BarHeldInTwoDirectionsGivesMinusEAlphaDeltaTOverOneMinusNu)
  {
    // u_x = 0 on both x faces and u_y = 0 on both y faces, z free: biaxial
    // σ_xx = σ_yy = −E α ΔT / (1 − ν), ε_zz = (1 + ν) α ΔT / (1 − ν).
    SymmetricTensor<2, 3> stress;
    stress[0][0] = stress[1][1] = -thermal_stress_scale / (1. - nu);
    Tensor<1, 3> strains;
    strains[2] = (1. + nu) / (1. - nu) * thermal_strain;
    check_case<3>("held_xy_bar_3d",
                  {{"x_min", "x"},
                   {"x_max", "x"},
                   {"y_min", "y"},
                   {"y_max", "y"},
                   {"z_min", "z"}},
                  stress,
                  strains);
  }

  TEST(ThermalExpansion,
       FullyConstrainedBarGivesMinusEAlphaDeltaTOverOneMinusTwoNu)
  {
    SymmetricTensor<2, 3> stress =
      -thermal_stress_scale / (1. - 2. * nu) * unit_symmetric_tensor<3>();
    std::map<std::string, std::string> clamped;
    for (const std::string face :
         {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"})
      clamped[face] = "x, y, z";
    check_case<3>("clamped_bar_3d", clamped, stress, Tensor<1, 3>());
  }
} // namespace

namespace
{
  /** u_x = (1 + ν)/(1 − ν) α c x² / 2, u_y = 0. */
  class LaterallyHeldBarDisplacement : public Function<2>
  {
  public:
    explicit LaterallyHeldBarDisplacement(const double gradient)
        : Function<2>(2)
        , gradient(gradient)
    {
    }

    double
    value(const Point<2> &p, const unsigned int component) const override
    {
      return component == 1 ?
               0. :
               (1. + nu) / (1. - nu) * alpha * gradient * p[0] * p[0] / 2.;
    }

  private:
    const double gradient;
  };

  TEST(ThermalExpansion, SteadyHeatGradientDrivesTheThermalStrain)
  {
    // The staggered path heat → elasticity: T = T* at x = 0 and T* + 100 K
    // at x = 1 (steady conduction: T linear), the strip held in y on both
    // y faces and in x at x = 0, free at x = 1. Then σ_xx = 0 and
    // ε_xx = (1 + ν)/(1 − ν) α (T − T*): u_x is quadratic, which Q2
    // represents exactly, as it does the linear T.
    const double gradient = 100.;
    const auto   parameters =
      parameters_from_text("heated_strip.prm",
                           "subsection Mesh\n"
                           "  set Upper corner = 1, 0.2\n"
                           "  set Subdivisions = 4, 1\n"
                           "  set Polynomial degree = 2\n"
                           "end\n"
                           "subsection Materials\n"
                           "  subsection solid\n"
                           "    set Young's modulus = 200e9\n"
                           "    set Poisson's ratio = 0.3\n"
                           "    set Thermal expansion coefficient = 1.2e-5\n"
                           "  end\n"
                           "end\n"
                           "subsection Boundary conditions\n"
                           "  set Boundaries = x_min, x_max, y_min, y_max\n"
                           "  subsection x_min\n"
                           "    set Mechanical type = displacement\n"
                           "    set Constrained components = x\n"
                           "    set Thermal type = temperature\n"
                           "    set Temperature = 293.15\n"
                           "  end\n"
                           "  subsection x_max\n"
                           "    set Thermal type = temperature\n"
                           "    set Temperature = 393.15\n"
                           "  end\n"
                           "  subsection y_min\n"
                           "    set Mechanical type = displacement\n"
                           "    set Constrained components = y\n"
                           "  end\n"
                           "  subsection y_max\n"
                           "    set Mechanical type = displacement\n"
                           "    set Constrained components = y\n"
                           "  end\n"
                           "end\n"
                           "subsection Time\n"
                           "  set End time = 1\n"
                           "  set Time step = 1\n"
                           "end\n"
                           "subsection Heat\n"
                           "  set Enabled = true\n"
                           "  set Transient = false\n"
                           "  set Reference temperature = 293.15\n"
                           "end\n"
                           "subsection Linear solver\n"
                           "  set Relative tolerance = 1e-13\n"
                           "end\n"
                           "subsection Output\n"
                           "  set Interval = 0\n"
                           "end\n");
    fsci::solid::ThermoElasticProblem<2> problem(*parameters, MPI_COMM_WORLD);
    problem.run();
    const double end_displacement =
      (1. + nu) / (1. - nu) * alpha * gradient / 2.;
    const double displacement_error =
      problem.elasticity().max_nodal_displacement_deviation(
        LaterallyHeldBarDisplacement(gradient)) /
      end_displacement;
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::cout << "  [heated strip Q2] relative displacement error "
                << displacement_error << std::endl;
    EXPECT_LT(displacement_error, relative_tolerance);
  }
} // namespace
