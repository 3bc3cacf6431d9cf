// The Newton solver of the finite-strain laws (total Lagrangian, line
// search), against closed forms and published references:
//  - homogeneous deformations (Q1 represents them exactly): a block under a
//    dead uniaxial traction (neo-Hookean, 3D) and a square in simple shear
//    (St. Venant–Kirchhoff, 2D), nodal displacements and Cauchy stress
//    against the material law at the exact F, 1e-8 relative;
//  - quadratic convergence of Newton (the residual exponent);
//  - the small-strain limit: the neo-Hookean cantilever under a tiny load
//    equals the linear solver;
//  - the elastica: a slender cantilever under a dead end load
//    P L² / (E I) = 1 against the inextensible elastica (Bisshopp &
//    Drucker 1945), computed here by shooting;
//  - Newmark (β = 1/4, γ = 1/2) free vibration of a large-deflection
//    cantilever: the energy balance.
#include "solid_dealii/finite_strain_materials.h"
#include "solid_dealii/heat_solver.h"
#include "solid_dealii/nonlinear_elasticity_solver.h"
#include "solid_dealii/solid_model.h"
#include "solid_dealii/tests/solid_test_support.h"

#include <array>
#include <cmath>
#include <deal.II/base/function.h>
#include <gtest/gtest.h>
#include <sstream>

namespace
{
  using namespace dealii;
  using fsci::solid::testing::is_root;
  using fsci::solid::testing::parameters_from_text;

  /** The model, heat and the elasticity solver the laws ask for. */
  template <int dim>
  struct Solid
  {
    Solid(const std::string &name, const std::string &prm)
        : parameters(parameters_from_text(name + ".prm", prm))
        , model(*parameters, MPI_COMM_WORLD)
        , heat(model)
        , elasticity(fsci::solid::create_elasticity_solver(model))
    {
      heat.setup();
      elasticity->setup(heat.dof_handler(), heat.temperature());
    }

    const fsci::solid::NonlinearElasticitySolver<dim> &
    newton() const
    {
      return dynamic_cast<const fsci::solid::NonlinearElasticitySolver<dim> &>(
        *elasticity);
    }

    std::unique_ptr<fsci::solid::SolidParameters>       parameters;
    fsci::solid::SolidModel<dim>                        model;
    fsci::solid::HeatSolver<dim>                        heat;
    std::unique_ptr<fsci::solid::ElasticitySolver<dim>> elasticity;
  };

  /** u = (F − I) X. */
  template <int dim>
  class HomogeneousDisplacement : public Function<dim>
  {
  public:
    explicit HomogeneousDisplacement(const Tensor<2, dim> &F)
        : Function<dim>(dim)
        , displacement_gradient(F -
                                Tensor<2, dim>(unit_symmetric_tensor<dim>()))
    {
    }

    double
    value(const Point<dim> &p, const unsigned int component) const override
    {
      return displacement_gradient[component] * p;
    }

  private:
    const Tensor<2, dim> displacement_gradient;
  };

  /** max over cells and components of |σ_h − σ| / max |σ|. */
  template <int dim>
  double
  relative_stress_deviation(const fsci::solid::ElasticitySolver<dim> &solver,
                            const SymmetricTensor<2, dim>            &expected)
  {
    std::vector<SymmetricTensor<2, dim>> stresses;
    std::vector<double>                  von_mises;
    solver.compute_cell_stresses(stresses, von_mises);
    double deviation = 0., scale = 0.;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        scale = std::max(scale, std::abs(expected[i][j]));
    for (const auto &cell : solver.dof_handler().active_cell_iterators())
      if (cell->is_locally_owned())
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
            deviation =
              std::max(deviation,
                       std::abs(stresses[cell->active_cell_index()][i][j] -
                                expected[i][j]));
    return Utilities::MPI::max(deviation, MPI_COMM_WORLD) / scale;
  }

  std::string
  material(const std::string &law, const double E, const double nu)
  {
    std::ostringstream prm;
    prm << "subsection Materials\n"
        << "  subsection solid\n"
        << "    set Material law = " << law << "\n"
        << "    set Young's modulus = " << E << "\n"
        << "    set Poisson's ratio = " << nu << "\n"
        << "    set Density = 1000\n"
        << "    set Thermal expansion coefficient = 0\n"
        << "  end\n"
        << "end\n";
    return prm.str();
  }

  const std::string tight_solvers = "subsection Linear solver\n"
                                    "  set Relative tolerance = 1e-12\n"
                                    "end\n"
                                    "subsection Output\n"
                                    "  set Interval = 0\n"
                                    "end\n";

  constexpr double E = 1e6;

  /**
   * Unit cube, 2³ Q1 cells, rollers on x, y, z = 0, a dead traction s on
   * x = 1 reached in `steps` load steps.
   */
  std::string
  uniaxial_block(const double s, const unsigned int steps)
  {
    std::ostringstream prm;
    prm << "subsection Mesh\n"
        << "  set Dimension = 3\n"
        << "  set Lower corner = 0, 0, 0\n"
        << "  set Upper corner = 1, 1, 1\n"
        << "  set Subdivisions = 2, 2, 2\n"
        << "end\n"
        << material("neo-Hookean", E, 0.3) << "subsection Boundary conditions\n"
        << "  set Boundaries = x_min, y_min, z_min, x_max\n";
    for (const std::string axis : {"x", "y", "z"})
      prm << "  subsection " << axis << "_min\n"
          << "    set Mechanical type = displacement\n"
          << "    set Constrained components = " << axis << "\n"
          << "  end\n";
    prm << "  subsection x_max\n"
        << "    set Mechanical type = traction\n"
        << "    set Traction = " << s << " * t; 0; 0\n"
        << "  end\n"
        << "end\n"
        << "subsection Time\n"
        << "  set End time = 1\n"
        << "  set Time step = " << 1. / steps << "\n"
        << "end\n"
        << "subsection Nonlinear solver\n"
        << "  set Relative residual tolerance = 1e-13\n"
        << "end\n"
        << tight_solvers;
    return prm.str();
  }

  /** F = diag(λ₁, λ₂, λ₂) with P_xx = s, P_yy = P_zz = 0 (Newton on 2×2). */
  Tensor<2, 3>
  uniaxial_deformation_gradient(const fsci::solid::NeoHookeanMaterial<3> &law,
                                const double                              s)
  {
    double stretch[2] = {1., 1.};
    for (unsigned int iteration = 0; iteration < 50; ++iteration)
      {
        Tensor<2, 3> F;
        F[0][0] = stretch[0];
        F[1][1] = F[2][2]     = stretch[1];
        const Tensor<2, 3> P  = law.first_piola_kirchhoff_stress(F);
        const Tensor<4, 3> A  = law.first_piola_kirchhoff_tangent(F);
        const double       r0 = P[0][0] - s, r1 = P[1][1];
        // d/dλ₂ moves F_yy and F_zz together.
        const double j00 = A[0][0][0][0], j01 = A[0][0][1][1] + A[0][0][2][2];
        const double j10 = A[1][1][0][0], j11 = A[1][1][1][1] + A[1][1][2][2];
        const double det = j00 * j11 - j01 * j10;
        stretch[0] -= (j11 * r0 - j01 * r1) / det;
        stretch[1] -= (-j10 * r0 + j00 * r1) / det;
      }
    Tensor<2, 3> F;
    F[0][0] = stretch[0];
    F[1][1] = F[2][2] = stretch[1];
    return F;
  }

  TEST(FiniteStrainSolver, UniaxialTractionOfANeoHookeanBlockIsExact)
  {
    const double s = 0.3 * E;
    Solid<3>     solid("uniaxial_block", uniaxial_block(s, 4));
    solid.model.set_time(0.);
    solid.elasticity->solve();
    for (unsigned int step = 1; step <= 4; ++step)
      {
        solid.model.set_time(0.25 * step);
        solid.elasticity->solve();
      }
    const fsci::solid::NeoHookeanMaterial<3> law(E, 0.3);
    const Tensor<2, 3> F = uniaxial_deformation_gradient(law, s);
    const double       displacement_error =
      solid.elasticity->max_nodal_displacement_deviation(
        HomogeneousDisplacement<3>(F));
    const double stress_error =
      relative_stress_deviation<3>(*solid.elasticity,
                                   symmetrize(
                                     law.first_piola_kirchhoff_stress(F) *
                                     transpose(F) / determinant(F)));
    if (is_root())
      std::cout << "  [neo-Hookean block, P_xx = 0.3 E] stretches " << F[0][0]
                << ", " << F[1][1] << ": displacement error "
                << displacement_error << " m, relative stress error "
                << stress_error << std::endl;
    EXPECT_LT(displacement_error, 1e-8 * (F[0][0] - 1.));
    EXPECT_LT(stress_error, 1e-8);
  }

  TEST(FiniteStrainSolver, NewtonConvergesQuadratically)
  {
    // One load step to P_xx = 0.3 E: the residual exponent
    // log(r_{k+1}/r_0) / log(r_k/r_0) tends to 2 where round-off
    // (≈ 1e-13 r_0) does not interfere.
    Solid<3> solid("quadratic_block", uniaxial_block(0.3 * E, 1));
    solid.model.set_time(1.);
    solid.elasticity->solve();
    const std::vector<double> &r = solid.newton().last_residual_norms();
    std::vector<double>        exponents;
    for (unsigned int k = 1; k + 1 < r.size(); ++k)
      if (r[k] < 1e-2 * r[0] && r[k + 1] > 1e-12 * r[0])
        exponents.push_back(std::log(r[k + 1] / r[0]) / std::log(r[k] / r[0]));
    if (is_root())
      {
        std::cout << "  [Newton, one step to P_xx = 0.3 E] residuals";
        for (const double norm : r)
          std::cout << " " << norm;
        std::cout << "; exponents";
        for (const double exponent : exponents)
          std::cout << " " << exponent;
        std::cout << std::endl;
      }
    ASSERT_FALSE(exponents.empty());
    for (const double exponent : exponents)
      EXPECT_GT(exponent, 1.8);
    EXPECT_LE(r.size(), 8u);
  }

  TEST(FiniteStrainSolver, SimpleShearOfAStVenantKirchhoffSquareIsExact)
  {
    const double       gamma = 0.5;
    std::ostringstream prm;
    prm << "subsection Mesh\n"
        << "  set Subdivisions = 4, 4\n"
        << "end\n"
        << material("St. Venant-Kirchhoff", E, 0.3)
        << "subsection Boundary conditions\n"
        << "  set Boundaries = x_min, x_max, y_min, y_max\n";
    for (const std::string side : {"x_min", "x_max", "y_min", "y_max"})
      prm << "  subsection " << side << "\n"
          << "    set Mechanical type = displacement\n"
          << "    set Displacement = " << gamma << " * y; 0\n"
          << "  end\n";
    prm << "end\n" << tight_solvers;
    Solid<2> solid("simple_shear", prm.str());
    solid.model.set_time(0.);
    solid.elasticity->solve();

    Tensor<2, 2> F(unit_symmetric_tensor<2>());
    F[0][1] = gamma;
    const fsci::solid::SaintVenantKirchhoffMaterial<2> law(E, 0.3);
    const double                                       displacement_error =
      solid.elasticity->max_nodal_displacement_deviation(
        HomogeneousDisplacement<2>(F));
    const double stress_error = relative_stress_deviation<2>(
      *solid.elasticity,
      symmetrize(law.first_piola_kirchhoff_stress(F) * transpose(F)));
    if (is_root())
      std::cout << "  [St. Venant-Kirchhoff simple shear 0.5] displacement "
                << "error " << displacement_error
                << " m, relative stress error " << stress_error << std::endl;
    EXPECT_LT(displacement_error, 1e-8 * gamma);
    EXPECT_LT(stress_error, 1e-8);
  }

  /**
   * A plane-strain cantilever, ν = 0 (so that it is the Euler–Bernoulli
   * beam of modulus E), clamped at x = 0, a dead vertical load per unit
   * depth `load(t)` on x = L as a uniform traction.
   */
  std::string
  cantilever(const std::string &law,
             const double       length,
             const double       height,
             const unsigned int cells_along,
             const std::string &load,
             const std::string &time)
  {
    std::ostringstream prm;
    prm << "subsection Mesh\n"
        << "  set Upper corner = " << length << ", " << height << "\n"
        << "  set Subdivisions = " << cells_along << ", 1\n"
        << "  set Polynomial degree = 2\n"
        << "end\n"
        << material(law, E, 0.) << "subsection Boundary conditions\n"
        << "  set Boundaries = x_min, x_max\n"
        << "  subsection x_min\n"
        << "    set Mechanical type = displacement\n"
        << "  end\n"
        << "  subsection x_max\n"
        << "    set Mechanical type = traction\n"
        << "    set Traction = 0; (" << load << ") / " << height << "\n"
        << "  end\n"
        << "end\n"
        << time << tight_solvers;
    return prm.str();
  }

  TEST(FiniteStrainSolver, SmallStrainLimitEqualsTheLinearSolver)
  {
    // P L² / (E I) = 1e-6: the tip deflection of the neo-Hookean beam
    // differs from the linear one by the nonlinearity, O(1e-6) at most
    // (measured 1.9e-9).
    const double length = 1., height = 0.05;
    const double load = 1e-6 * E * std::pow(height, 3) / 12.;
    const auto   tip  = [&](const std::string &law) {
      Solid<2> solid(
        "small_strain_" + std::string(law == "neo-Hookean" ? "nh" : "linear"),
        cantilever(law, length, height, 20, "-" + std::to_string(load), ""));
      solid.model.set_time(0.);
      solid.elasticity->solve();
      return solid.elasticity->boundary_mean_displacement(1, 1);
    };
    const double linear              = tip("linear elastic");
    const double neo_hookean         = tip("neo-Hookean");
    const double relative_difference = std::abs(neo_hookean / linear - 1.);
    if (is_root())
      std::cout << "  [cantilever, P L^2/EI = 1e-6] tip deflection linear "
                << linear << " m, neo-Hookean " << neo_hookean
                << ", relative difference " << relative_difference << std::endl;
    EXPECT_LT(relative_difference, 1e-7);
  }

  /**
   * The elastica of an inextensible cantilever under a dead end load with
   * P L² / (E I) = load_parameter: θ'' = −α cos θ on s ∈ [0, 1], θ(0) = 0,
   * θ'(1) = 0, by shooting on θ'(0) (bisection, RK4 with 4000 steps: 1e-12).
   * Returns {δ/L, Δ/L}: tip deflection and horizontal shortening.
   * α = 1 gives 0.30172, 0.05643 (Bisshopp & Drucker 1945, Q. Appl. Math.
   * 3, table: 0.3017, 0.0564).
   */
  std::array<double, 2>
  elastica_tip(const double load_parameter)
  {
    const auto end = [&](const double initial_curvature) {
      std::array<double, 4> y{{0., initial_curvature, 0., 0.}}; // θ, θ', x, y
      const auto            rhs = [&](const std::array<double, 4> &v) {
        return std::array<double, 4>{{v[1],
                                      -load_parameter * std::cos(v[0]),
                                      std::cos(v[0]),
                                      std::sin(v[0])}};
      };
      const unsigned int n = 4000;
      const double       h = 1. / n;
      for (unsigned int i = 0; i < n; ++i)
        {
          std::array<double, 4> k[4], stage = y;
          for (unsigned int r = 0; r < 4; ++r)
            {
              k[r]           = rhs(stage);
              const double c = r < 2 ? h / 2 : h;
              for (unsigned int j = 0; j < 4; ++j)
                stage[j] = y[j] + c * k[r][j];
            }
          for (unsigned int j = 0; j < 4; ++j)
            y[j] += h / 6 * (k[0][j] + 2 * k[1][j] + 2 * k[2][j] + k[3][j]);
        }
      return y;
    };
    double low = 0., high = load_parameter; // θ'(1) < 0 at low, > 0 at high
    for (unsigned int iteration = 0; iteration < 60; ++iteration)
      {
        const double middle                = 0.5 * (low + high);
        (end(middle)[1] > 0. ? high : low) = middle;
      }
    const std::array<double, 4> tip = end(0.5 * (low + high));
    return {{tip[3], 1. - tip[2]}};
  }

  TEST(FiniteStrainSolver, CantileverMatchesTheElastica)
  {
    // L / H = 100 (shear and thickness effects ~ (H/L)² = 1e-4 of the
    // deflection), 50 Q2 cells along, 1 across; P L² / (E I) = 1 in 4
    // load steps.
    const double length = 1., height = 0.01;
    const double load = E * std::pow(height, 3) / 12. / (length * length);
    Solid<2>     solid("elastica",
                   cantilever("St. Venant-Kirchhoff",
                              length,
                              height,
                              50,
                              "-" + std::to_string(load) + " * t",
                              "subsection Time\n"
                                  "  set End time = 1\n"
                                  "  set Time step = 0.25\n"
                                  "end\n"));
    solid.model.set_time(0.);
    solid.elasticity->solve();
    for (unsigned int step = 1; step <= 4; ++step)
      {
        solid.model.set_time(0.25 * step);
        solid.elasticity->solve();
      }
    const double deflection =
      -solid.elasticity->boundary_mean_displacement(1, 1) / length;
    const double shortening =
      -solid.elasticity->boundary_mean_displacement(1, 0) / length;
    const std::array<double, 2> elastica = elastica_tip(1.);
    if (is_root())
      std::cout << "  [elastica, P L^2/EI = 1, L/H = 100, Q2 50x1] delta/L "
                << deflection << " (elastica " << elastica[0] << "), Delta/L "
                << shortening << " (elastica " << elastica[1] << ")"
                << std::endl;
    EXPECT_NEAR(elastica[0], 0.3017, 5e-5);
    EXPECT_NEAR(elastica[1], 0.0564, 5e-5);
    EXPECT_NEAR(deflection, elastica[0], 3e-5);
    EXPECT_NEAR(shortening, elastica[1], 3e-5);
  }

  TEST(FiniteStrainSolver, NewmarkKeepsTheEnergyOfALargeFreeVibration)
  {
    // Released at t = 0 from the static deflection under P L²/EI = 0.5
    // (about 16 % of L): 2 periods (of the small-amplitude beam) of 40
    // steps. The trapezoidal rule conserves the energy of nonlinear
    // elastodynamics only up to O(Δt²), so the drift is compared between
    // Δt and Δt/2 as well as bounded.
    const double length = 1., height = 0.02, density = 1000.;
    const double inertia = std::pow(height, 3) / 12.;
    const double load    = 0.5 * E * inertia / (length * length);
    const double period =
      2. * numbers::PI / (1.8751040687119611 * 1.8751040687119611) *
      std::sqrt(density * height * std::pow(length, 4) / (E * inertia));
    const auto drift = [&](const unsigned int steps_per_period) {
      const double       time_step = period / steps_per_period;
      std::ostringstream time;
      time << "subsection Time\n"
           << "  set Scheme = newmark\n"
           << "  set Time step = " << time_step << "\n"
           << "end\n"
           // The static start is one load step from the reference state.
           << "subsection Nonlinear solver\n"
           << "  set Maximum iterations = 60\n"
           << "end\n";
      Solid<2> solid("newmark_" + std::to_string(steps_per_period),
                     cantilever("neo-Hookean",
                                length,
                                height,
                                20,
                                "if(t <= 0, -" + std::to_string(load) + ", 0)",
                                time.str()));
      solid.model.set_time(0.);
      solid.elasticity->solve();
      double first_energy = 0., largest_drift = 0.;
      for (unsigned int step = 1; step <= 2 * steps_per_period; ++step)
        {
          solid.model.set_time(step * time_step);
          solid.elasticity->advance_newmark(time_step);
          const double energy = solid.elasticity->kinetic_energy() +
                                solid.elasticity->elastic_energy();
          if (step == 1)
            first_energy = energy;
          largest_drift =
            std::max(largest_drift, std::abs(energy / first_energy - 1.));
        }
      return largest_drift;
    };
    const double coarse = drift(40), fine = drift(80);
    if (is_root())
      std::cout << "  [Newmark, neo-Hookean cantilever released from "
                << "P L^2/EI = 0.5] energy drift over 2 periods: 40 steps "
                << coarse << ", 80 steps " << fine << ", observed order "
                << std::log2(coarse / fine) << std::endl;
    // Measured 8.9e-4 and 2.0e-4: the O(Δt²) of the trapezoidal rule
    // (observed order 2.1).
    EXPECT_LT(coarse, 2e-3);
    EXPECT_LT(fine, coarse / 3.);
  }
} // namespace
