// Cook's membrane, nearly incompressible (ν = 0.4999), 2D plane strain: the
// vertical displacement of the top-right corner under a uniform shear
// traction on the right edge, on meshes of 2×2 … 16×16 elements, for
//   - Q2 with the P1-projected dilatation (step-44's Q2–DGP1–DGP1 element
//     after static condensation), which must converge to the reference,
//   - Q1 with the P0-projected dilatation (Q1–DGP0–DGP0),
//   - Q1 pure displacement (the same law with the pointwise J), which locks.
//
// Setup (de Souza Neto, Perić, Dutko, Owen 1996; Elguedj, Bazilevs, Calo,
// Hughes 2008): trapezoid (0,0), (48,44), (48,60), (0,44) mm, left edge
// clamped, dead shear traction 6.25 MPa on the right edge (100 N per mm of
// thickness), μ = 80.194 MPa, κ = 400.942 GPa (E = 240.565 MPa, ν = 0.4999),
// here in SI units. Reference: the converged vertical tip displacement
// 6.9083 mm that Elguedj et al. (2008) report (128×128 elements), as used
// by FinEALE's Cook benchmark; F-bar Q1 results of OpenGeoSys approach it
// from below (6.891 mm at 30×30). The finer meshes, run once outside ctest
// (they belong to the cook_membrane study): Q2-P1 6.9198, 6.9271, 6.9307 mm
// on 16, 32, 64 elements per edge (observed order 1.0, Richardson limit
// 6.934 mm, +0.37 % from the reference); Q1-P0 6.8144, 6.8842, 6.9115;
// Q1 pure displacement 2.381, 2.857, 3.903 mm (locked).
//
// The global Newton loop is the test's own (serial, direct solver, load
// increments halved when Newton fails): the cell-level
// element is what is validated here; the fsci-solid application runs the
// same element through its Newton solver in the cook_membrane study.
#include "solid_dealii/finite_strain_materials.h"
#include "solid_dealii/nearly_incompressible_assembler.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <deal.II/base/function.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/vector_tools.h>
#include <fstream>
#include <gtest/gtest.h>
#include <iomanip>
#include <iostream>

namespace
{
  using namespace fsci::solid;

  constexpr double shear_modulus  = 80.194e6;
  constexpr double poisson_ratio  = 0.4999;
  constexpr double youngs_modulus = 2. * shear_modulus * (1. + poisson_ratio);
  /** Dead shear traction on the right edge: 100 N/mm over 16 mm. */
  constexpr double traction = 6.25e6;
  /** Elguedj et al. (2008), converged vertical tip displacement. */
  constexpr double reference_tip_displacement = 6.9083e-3;


  /**
   * The trapezoid as the image of the unit square under the bilinear map
   * (ξ, η) ↦ (48 ξ, 44 ξ + η (44 − 28 ξ)) mm, n × n elements; the edges are
   * straight, so the map is exact. Boundary ids: 0 the clamped left edge, 1
   * the loaded right edge (colorized).
   */
  void
  make_cook_membrane(dealii::Triangulation<2> &triangulation,
                     const unsigned int        elements_per_edge)
  {
    dealii::GridGenerator::subdivided_hyper_rectangle(triangulation,
                                                      {elements_per_edge,
                                                       elements_per_edge},
                                                      dealii::Point<2>(0., 0.),
                                                      dealii::Point<2>(1., 1.),
                                                      /*colorize=*/true);
    dealii::GridTools::transform(
      [](const dealii::Point<2> &p) {
        const double xi = p[0], eta = p[1];
        return dealii::Point<2>(48e-3 * xi,
                                44e-3 * xi + eta * (44e-3 - 28e-3 * xi));
      },
      triangulation);
  }

  struct CookResult
  {
    double       tip_displacement;
    unsigned int n_dofs;
    unsigned int newton_iterations;
    double       wall_seconds;
  };

  /**
   * Quasi-static solve in increments of 1/`load_steps` of the traction,
   * halved when Newton fails (inverted element, or no convergence in 30
   * iterations); Newton converged at ‖R‖ ≤ 1e-8 ‖λ f_ext‖ or at a
   * negligible update. Throws std::runtime_error when the increment falls
   * below 1e-3/`load_steps`.
   */
  CookResult
  solve_cook_membrane(const dealii::Triangulation<2>  &triangulation,
                      const dealii::types::boundary_id clamped_boundary,
                      const dealii::types::boundary_id loaded_boundary,
                      const unsigned int               degree,
                      const Dilatation                 dilatation,
                      const unsigned int               load_steps = 10)
  {
    const auto start = std::chrono::steady_clock::now();
    const NearlyIncompressibleNeoHookeanAssembler<2> law(youngs_modulus,
                                                         poisson_ratio,
                                                         dilatation);

    const dealii::FESystem<2> fe(dealii::FE_Q<2>(degree), 2);
    dealii::DoFHandler<2>     dof_handler(triangulation);
    dof_handler.distribute_dofs(fe);

    dealii::AffineConstraints<double> constraints;
    dealii::VectorTools::interpolate_boundary_values(
      dof_handler,
      clamped_boundary,
      dealii::Functions::ZeroFunction<2>(2),
      constraints);
    constraints.close();

    dealii::DynamicSparsityPattern pattern(dof_handler.n_dofs());
    dealii::DoFTools::make_sparsity_pattern(dof_handler,
                                            pattern,
                                            constraints,
                                            /*keep_constrained_dofs=*/false);
    dealii::SparsityPattern sparsity;
    sparsity.copy_from(pattern);
    dealii::SparseMatrix<double> tangent(sparsity);

    const dealii::QGauss<2> quadrature(degree + 1);
    const dealii::QGauss<1> face_quadrature(degree + 1);
    dealii::FEValues<2>     fe_values(fe,
                                  quadrature,
                                  dealii::update_values |
                                    dealii::update_gradients |
                                    dealii::update_JxW_values |
                                    dealii::update_quadrature_points);
    dealii::FEFaceValues<2> fe_face_values(
      fe, face_quadrature, dealii::update_values | dealii::update_JxW_values);
    const unsigned int dofs_per_cell = fe.n_dofs_per_cell();
    std::vector<dealii::types::global_dof_index> dof_indices(dofs_per_cell);

    // f_ext = ∫_Γ t · φ_i dA, the full load, in the reference configuration.
    dealii::Vector<double> external_force(dof_handler.n_dofs());
    for (const auto &cell : dof_handler.active_cell_iterators())
      for (const auto face : cell->face_indices())
        if (cell->face(face)->at_boundary() &&
            cell->face(face)->boundary_id() == loaded_boundary)
          {
            fe_face_values.reinit(cell, face);
            dealii::Vector<double> cell_force(dofs_per_cell);
            for (unsigned int q = 0; q < face_quadrature.size(); ++q)
              for (unsigned int i = 0; i < dofs_per_cell; ++i)
                if (fe.system_to_component_index(i).first == 1)
                  cell_force[i] += traction * fe_face_values.shape_value(i, q) *
                                   fe_face_values.JxW(q);
            cell->get_dof_indices(dof_indices);
            constraints.distribute_local_to_global(cell_force,
                                                   dof_indices,
                                                   external_force);
          }

    dealii::Vector<double> displacement(dof_handler.n_dofs());
    dealii::Vector<double> residual(dof_handler.n_dofs());

    // R = λ f_ext − f_int(u) and K(u); constrained rows hold R = 0.
    const auto assemble = [&](const dealii::Vector<double> &u,
                              const double                  load_factor,
                              const bool                    with_tangent) {
      if (with_tangent)
        tangent = 0.;
      residual = external_force;
      residual *= load_factor;
      dealii::FullMatrix<double> cell_tangent;
      dealii::Vector<double>     cell_force;
      std::vector<double>        cell_displacement(dofs_per_cell);
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          fe_values.reinit(cell);
          cell->get_dof_indices(dof_indices);
          for (unsigned int i = 0; i < dofs_per_cell; ++i)
            cell_displacement[i] = u[dof_indices[i]];
          law.assemble(fe_values, cell_displacement, cell_tangent, cell_force);
          cell_force *= -1.;
          if (with_tangent)
            constraints.distribute_local_to_global(
              cell_tangent, cell_force, dof_indices, tangent, residual);
          else
            constraints.distribute_local_to_global(cell_force,
                                                   dof_indices,
                                                   residual);
        }
      // Residual entries from the load: zero on constrained rows.
      constraints.set_zero(residual);
      return residual.l2_norm();
    };

    // Newton on one load level from the current displacement; false when
    // it inverts an element or does not converge in 30 iterations.
    unsigned int total_iterations = 0;
    const auto   newton           = [&](const double load_factor) {
      const double tolerance = 1e-8 * load_factor * external_force.l2_norm();
      try
        {
          double residual_norm = assemble(displacement, load_factor, true);
          for (unsigned int iteration = 1; residual_norm > tolerance;
               ++iteration)
            {
              if (iteration > 30)
                return false;
              ++total_iterations;
              dealii::SparseDirectUMFPACK solver;
              solver.initialize(tangent);
              dealii::Vector<double> update(residual);
              solver.solve(update);
              constraints.distribute(update);
              // Full Newton steps: neither ‖R‖ nor Π is a usable merit
              // function here. At ν = 0.4999 the first step of a load
              // increment raises ‖R‖ by orders of magnitude (the κ-scaled
              // second-order dilatation) before Newton converges
              // quadratically, and on coarse Q2-P1 meshes the tangent away
              // from equilibrium is not always positive definite.
              displacement += update;
              residual_norm = assemble(displacement, load_factor, true);
              // At the round-off floor of the κ-dominated residual the
              // update is negligible: converged.
              if (update.l2_norm() <= 1e-12 * displacement.l2_norm())
                break;
            }
          return true;
        }
      catch (const InvertedDeformationError &)
        {
          return false;
        }
    };

    // Load increments of 1/load_steps, halved (from the last converged
    // state) while Newton fails.
    double load_factor = 0., increment = 1. / load_steps;
    while (load_factor < 1.)
      {
        const double target = std::min(1., load_factor + increment);
        const dealii::Vector<double> converged = displacement;
        if (newton(target))
          load_factor = target;
        else
          {
            displacement = converged;
            increment *= 0.5;
            if (increment < 1e-3 / load_steps)
              throw std::runtime_error(
                "Cook's membrane: no convergence at load factor " +
                std::to_string(target));
          }
      }

    dealii::Vector<double> tip(2);
    dealii::VectorTools::point_value(dof_handler,
                                     displacement,
                                     dealii::Point<2>(48e-3, 60e-3),
                                     tip);
    return {tip[1],
            dof_handler.n_dofs(),
            total_iterations,
            std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                          start)
              .count()};
  }

  TEST(CookMembrane, ProjectedDilatationConvergesAndPureDisplacementLocks)
  {
    const std::vector<unsigned int> meshes = {2, 4, 8, 16};
    std::vector<double>             q2_p1, q1_p0, q1_pointwise;
    std::cout << "Cook's membrane, nu = " << poisson_ratio
              << ", vertical tip displacement [mm] (reference "
              << reference_tip_displacement * 1e3 << ")\n"
              << std::setw(6) << "n" << std::setw(14) << "Q2-P1"
              << std::setw(14) << "Q1-P0" << std::setw(16) << "Q1 pointwise"
              << std::setw(10) << "dofs Q2" << std::setw(12) << "Newton Q2"
              << std::setw(10) << "s Q2" << '\n';
    for (const unsigned int n : meshes)
      {
        dealii::Triangulation<2> triangulation;
        make_cook_membrane(triangulation, n);
        const CookResult quadratic =
          solve_cook_membrane(triangulation, 0, 1, 2, Dilatation::projected);
        const CookResult linear =
          solve_cook_membrane(triangulation, 0, 1, 1, Dilatation::projected);
        const CookResult locking =
          solve_cook_membrane(triangulation, 0, 1, 1, Dilatation::pointwise);
        q2_p1.push_back(quadratic.tip_displacement);
        q1_p0.push_back(linear.tip_displacement);
        q1_pointwise.push_back(locking.tip_displacement);
        std::cout << std::setw(6) << n << std::fixed << std::setprecision(5)
                  << std::setw(14) << quadratic.tip_displacement * 1e3
                  << std::setw(14) << linear.tip_displacement * 1e3
                  << std::setw(16) << locking.tip_displacement * 1e3
                  << std::setw(10) << quadratic.n_dofs << std::setw(12)
                  << quadratic.newton_iterations << std::setw(10)
                  << std::setprecision(2) << quadratic.wall_seconds << '\n'
                  << std::defaultfloat;
      }

    // Observed order of the Q2-P1 tip displacement from three meshes.
    const std::size_t last = meshes.size() - 1;
    const double order = std::log(std::abs(q2_p1[last - 2] - q2_p1[last - 1]) /
                                  std::abs(q2_p1[last - 1] - q2_p1[last])) /
                         std::log(2.);
    const double relative_error =
      std::abs(q2_p1[last] - reference_tip_displacement) /
      reference_tip_displacement;
    std::cout << "Q2-P1 16x16: relative difference to the reference "
              << relative_error << ", observed order " << order << '\n';

    // The finest Q2-P1 value within 1 % of the reference (the spread of the
    // converged values quoted in the literature is of that size).
    EXPECT_LT(relative_error, 0.01);
    // Convergence without locking: the changes decrease with refinement.
    for (std::size_t k = 2; k < meshes.size(); ++k)
      EXPECT_LT(std::abs(q2_p1[k] - q2_p1[k - 1]),
                std::abs(q2_p1[k - 1] - q2_p1[k - 2]));
    // Q1-P0 is locking-free as well: within 5 % at 16×16.
    EXPECT_LT(std::abs(q1_p0[last] - reference_tip_displacement),
              0.05 * reference_tip_displacement);
    // Pure-displacement Q1 locks: far too stiff on the coarse meshes and
    // still markedly stiffer than the projected element at 16×16.
    for (std::size_t k = 0; k < meshes.size(); ++k)
      {
        EXPECT_LT(q1_pointwise[k], q2_p1[k]);
        EXPECT_LT(q1_pointwise[k], q1_p0[k]);
      }
    EXPECT_LT(q1_pointwise[1], 0.5 * reference_tip_displacement);
    EXPECT_LT(q1_pointwise[last], 0.8 * reference_tip_displacement);
  }

  // The gmsh mesh the cook_membrane study uses (tests/data/cook_membrane.geo,
  // N = 4, physical curves "clamped" = 2 and "loaded" = 3) is the mesh built
  // above: the same tip displacement to solver tolerance.
  TEST(CookMembrane, GmshMeshEqualsGeneratedMesh)
  {
    const char *data_directory = std::getenv("FSCI_SOLID_TEST_DATA");
    ASSERT_NE(data_directory, nullptr) << "FSCI_SOLID_TEST_DATA is not set";
    dealii::Triangulation<2> from_gmsh;
    dealii::GridIn<2>        grid_in(from_gmsh);
    std::ifstream mesh(std::string(data_directory) + "/cook_membrane_4.msh");
    ASSERT_TRUE(mesh) << "cannot open cook_membrane_4.msh in "
                      << data_directory;
    grid_in.read_msh(mesh);
    ASSERT_EQ(from_gmsh.n_active_cells(), 16u);

    dealii::Triangulation<2> generated;
    make_cook_membrane(generated, 4);
    const double expected =
      solve_cook_membrane(generated, 0, 1, 2, Dilatation::projected)
        .tip_displacement;
    const double tip =
      solve_cook_membrane(from_gmsh, 2, 3, 2, Dilatation::projected)
        .tip_displacement;
    EXPECT_NEAR(tip, expected, 1e-8 * expected);
  }
} // namespace
