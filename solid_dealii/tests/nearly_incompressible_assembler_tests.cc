// The nearly incompressible neo-Hookean cell assembler on single distorted
// cells, Q1 (P0 dilatation), Q2 (P1 dilatation) and the pointwise
// (pure-displacement) variant, in 2D plane strain and 3D: the tangent
// against central differences of the internal force, the force against
// central differences of the cell energy, a stress-free reference state
// whose tangent is the linear law, objectivity, the closed-form stress of a
// homogeneous deformation, and a finite pressure at ν = 0.4999 for nearly
// isochoric deformations.
#include "solid_dealii/finite_strain_materials.h"
#include "solid_dealii/nearly_incompressible_assembler.h"

#include <cmath>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <gtest/gtest.h>

namespace
{
  using namespace fsci::solid;

  // A leaflet-sized cell (2 mm) with a rubber-like shear modulus, so that
  // the tolerances are tested at the scales of a run.
  constexpr double cell_size                           = 2e-3;
  constexpr double shear_modulus                       = 80.194e6;
  constexpr double nearly_incompressible_poisson_ratio = 0.4999;

  double
  youngs_modulus_for(const double poisson_ratio)
  {
    return 2. * shear_modulus * (1. + poisson_ratio);
  }

  /** One distorted cell with a vector-valued Q_k element and its FEValues. */
  template <int dim>
  struct SingleCell
  {
    explicit SingleCell(const unsigned int degree)
        : fe(dealii::FE_Q<dim>(degree), dim)
        , quadrature(degree + 1)
    {
      dealii::GridGenerator::hyper_cube(triangulation, 0., cell_size);
      // Move every vertex by a different amount: no right angles, no
      // parallel faces, so that the element is tested off its affine case.
      const auto cell = triangulation.begin_active();
      for (unsigned int v = 0; v < cell->n_vertices(); ++v)
        for (unsigned int d = 0; d < dim; ++d)
          cell->vertex(v)[d] +=
            0.12 * cell_size * std::sin(1.7 * v + 2.3 * d + 0.4);
      dof_handler.reinit(triangulation);
      dof_handler.distribute_dofs(fe);
      fe_values = std::make_unique<dealii::FEValues<dim>>(
        fe,
        quadrature,
        dealii::update_values | dealii::update_gradients |
          dealii::update_JxW_values | dealii::update_quadrature_points);
      fe_values->reinit(dof_handler.begin_active());

      // The reference position and component of each local dof.
      const dealii::Quadrature<dim> nodes(fe.get_unit_support_points());
      dealii::FEValues<dim>         node_values(fe,
                                        nodes,
                                        dealii::update_quadrature_points);
      node_values.reinit(dof_handler.begin_active());
      for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
        {
          support_points.push_back(node_values.quadrature_point(i));
          components.push_back(fe.system_to_component_index(i).first);
        }
    }

    /** The nodal interpolant of X ↦ u(X). */
    template <typename Displacement>
    std::vector<double>
    interpolate(const Displacement &displacement) const
    {
      std::vector<double> values(support_points.size());
      for (unsigned int i = 0; i < values.size(); ++i)
        values[i] = displacement(support_points[i])[components[i]];
      return values;
    }

    dealii::Triangulation<dim>             triangulation;
    dealii::FESystem<dim>                  fe;
    dealii::QGauss<dim>                    quadrature;
    dealii::DoFHandler<dim>                dof_handler;
    std::unique_ptr<dealii::FEValues<dim>> fe_values;
    std::vector<dealii::Point<dim>>        support_points;
    std::vector<unsigned int>              components;
  };

  template <int dim>
  dealii::Tensor<2, dim>
  tensor_from(const double (&values)[3][3])
  {
    dealii::Tensor<2, dim> tensor;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        tensor[i][j] = values[i][j];
    return tensor;
  }

  // Stretch, shear and rotation, det F ≈ 1.16 (3D) and 1.08 (2D).
  template <int dim>
  dealii::Tensor<2, dim>
  general_deformation_gradient()
  {
    return tensor_from<dim>(
      {{1.2, 0.1, -0.05}, {0.03, 0.9, 0.2}, {-0.1, 0.15, 1.1}});
  }

  /** A homogeneous deformation F0 plus a smooth non-homogeneous part. */
  template <int dim>
  dealii::Tensor<1, dim>
  general_displacement(const dealii::Point<dim> &X)
  {
    const dealii::Tensor<2, dim> F0 = general_deformation_gradient<dim>();
    dealii::Tensor<1, dim>       u =
      (F0 - dealii::Tensor<2, dim>(dealii::unit_symmetric_tensor<dim>())) * X;
    for (unsigned int d = 0; d < dim; ++d)
      u[d] += 0.04 * cell_size *
              std::sin(3.1 * X[(d + 1) % dim] / cell_size + 0.5 * d) *
              std::cos(2.3 * X[d] / cell_size);
    return u;
  }

  template <int dim>
  std::vector<double>
  internal_force(const NearlyIncompressibleNeoHookeanAssembler<dim> &law,
                 const SingleCell<dim>                              &cell,
                 const std::vector<double>                          &u)
  {
    dealii::FullMatrix<double> tangent;
    dealii::Vector<double>     force;
    law.assemble(*cell.fe_values, u, tangent, force);
    return std::vector<double>(force.begin(), force.end());
  }

  double
  largest_entry(const dealii::FullMatrix<double> &matrix)
  {
    double largest = 0.;
    for (unsigned int i = 0; i < matrix.m(); ++i)
      for (unsigned int j = 0; j < matrix.n(); ++j)
        largest = std::max(largest, std::abs(matrix(i, j)));
    return largest;
  }

  template <int dim>
  double
  force_difference_relative(
    const NearlyIncompressibleNeoHookeanAssembler<dim> &law,
    const SingleCell<dim>                              &cell,
    const std::vector<double>                          &u)
  {
    const auto   force      = internal_force(law, cell, u);
    const double h          = 1e-6 * cell_size;
    double       difference = 0., largest = 0.;
    for (unsigned int j = 0; j < u.size(); ++j)
      {
        std::vector<double> plus = u, minus = u;
        plus[j] += h;
        minus[j] -= h;
        const double derivative = (law.strain_energy(*cell.fe_values, plus) -
                                   law.strain_energy(*cell.fe_values, minus)) /
                                  (2. * h);
        difference = std::max(difference, std::abs(force[j] - derivative));
        largest    = std::max(largest, std::abs(force[j]));
      }
    return difference / largest;
  }

  /** Q1 and Q2, each with the projected and the pointwise dilatation. */
  template <int dim>
  struct Variant
  {
    unsigned int displacement_degree;
    Dilatation   dilatation;
  };

  template <int dim>
  std::vector<Variant<dim>>
  variants()
  {
    return {{1, Dilatation::projected},
            {2, Dilatation::projected},
            {1, Dilatation::pointwise},
            {2, Dilatation::pointwise}};
  }

  template <int dim>
  void
  check_tangent_and_force()
  {
    for (const Variant<dim> &variant : variants<dim>())
      for (const double poisson_ratio :
           {0.3, nearly_incompressible_poisson_ratio})
        {
          const SingleCell<dim> cell(variant.displacement_degree);
          const NearlyIncompressibleNeoHookeanAssembler<dim> law(
            youngs_modulus_for(poisson_ratio),
            poisson_ratio,
            variant.dilatation);
          const auto u = cell.interpolate(general_displacement<dim>);

          dealii::FullMatrix<double> tangent;
          dealii::Vector<double>     force;
          law.assemble(*cell.fe_values, u, tangent, force);
          double       tangent_error = 0.;
          const double h             = 1e-6 * cell_size;
          for (unsigned int j = 0; j < u.size(); ++j)
            {
              std::vector<double> plus = u, minus = u;
              plus[j] += h;
              minus[j] -= h;
              const auto f_plus  = internal_force(law, cell, plus);
              const auto f_minus = internal_force(law, cell, minus);
              for (unsigned int i = 0; i < u.size(); ++i)
                tangent_error =
                  std::max(tangent_error,
                           std::abs(tangent(i, j) -
                                    (f_plus[i] - f_minus[i]) / (2. * h)));
            }
          tangent_error /= largest_entry(tangent);
          const double force_error = force_difference_relative(law, cell, u);

          // Symmetric: the tangent is the Hessian of the cell energy.
          double asymmetry = 0.;
          for (unsigned int i = 0; i < u.size(); ++i)
            for (unsigned int j = 0; j < u.size(); ++j)
              asymmetry =
                std::max(asymmetry, std::abs(tangent(i, j) - tangent(j, i)));
          asymmetry /= largest_entry(tangent);

          const std::string label =
            std::to_string(dim) + "D Q" +
            std::to_string(variant.displacement_degree) +
            (variant.dilatation == Dilatation::projected ?
               "-P" + std::to_string(variant.displacement_degree - 1) :
               std::string(" pointwise")) +
            " nu=" + std::to_string(poisson_ratio);
          std::cout << label << ": tangent vs central difference "
                    << tangent_error << ", force vs energy difference "
                    << force_error << ", asymmetry " << asymmetry << '\n';
          EXPECT_LT(tangent_error, 1e-6) << label;
          EXPECT_LT(force_error, 1e-6) << label;
          EXPECT_LT(asymmetry, 1e-12) << label;
        }
  }

  TEST(NearlyIncompressibleAssembler, TangentAndForceAreDerivatives2D)
  {
    check_tangent_and_force<2>();
  }

  TEST(NearlyIncompressibleAssembler, TangentAndForceAreDerivatives3D)
  {
    check_tangent_and_force<3>();
  }


  // Zero force and stress at u = 0, and there the pointwise tangent is the
  // linear law's stiffness ∫ ∇φ_i : (λ I⊗I + 2μ 𝕊) : ∇φ_j.
  template <int dim>
  void
  check_reference_state()
  {
    for (const Variant<dim> &variant : variants<dim>())
      {
        const SingleCell<dim> cell(variant.displacement_degree);
        const double poisson_ratio = nearly_incompressible_poisson_ratio;
        const NearlyIncompressibleNeoHookeanAssembler<dim> law(
          youngs_modulus_for(poisson_ratio), poisson_ratio, variant.dilatation);
        const std::vector<double>  u(cell.support_points.size(), 0.);
        dealii::FullMatrix<double> tangent;
        dealii::Vector<double>     force;
        law.assemble(*cell.fe_values, u, tangent, force);
        // Force scale: μ times the cell's face measure.
        const double force_scale = shear_modulus * std::pow(cell_size, dim - 1);
        EXPECT_LT(force.linfty_norm(), 1e-9 * force_scale);
        for (const auto &sigma : law.cauchy_stress(*cell.fe_values, u))
          EXPECT_LT(sigma.norm(), 1e-9 * shear_modulus);

        if (variant.dilatation == Dilatation::pointwise)
          {
            const LameParameters lame(youngs_modulus_for(poisson_ratio),
                                      poisson_ratio);
            const dealii::FEValuesExtractors::Vector displacement(0);
            double                                   difference = 0.;
            for (unsigned int i = 0; i < u.size(); ++i)
              for (unsigned int j = 0; j < u.size(); ++j)
                {
                  double linear = 0.;
                  for (unsigned int q = 0; q < cell.quadrature.size(); ++q)
                    {
                      const auto eps_i =
                        (*cell.fe_values)[displacement].symmetric_gradient(i,
                                                                           q);
                      const auto eps_j =
                        (*cell.fe_values)[displacement].symmetric_gradient(j,
                                                                           q);
                      linear += cell.fe_values->JxW(q) *
                                (lame.lambda * dealii::trace(eps_i) *
                                   dealii::trace(eps_j) +
                                 2. * lame.mu * eps_i * eps_j);
                    }
                  difference =
                    std::max(difference, std::abs(tangent(i, j) - linear));
                }
            EXPECT_LT(difference / largest_entry(tangent), 1e-10);
          }
      }
  }

  TEST(NearlyIncompressibleAssembler, ReferenceStateIsStressFree2D)
  {
    check_reference_state<2>();
  }

  TEST(NearlyIncompressibleAssembler, ReferenceStateIsStressFree3D)
  {
    check_reference_state<3>();
  }


  template <int dim>
  dealii::Tensor<2, dim>
  rotation()
  {
    dealii::Tensor<2, dim> R;
    if (dim == 2)
      {
        const double angle = 0.7;
        R[0][0]            = std::cos(angle);
        R[0][1]            = -std::sin(angle);
        R[1][0]            = std::sin(angle);
        R[1][1]            = std::cos(angle);
      }
    else
      {
        // Rodrigues: 1.1 rad about the unit axis (1, 2, 2)/3.
        const double           angle = 1.1;
        const double           n[3]  = {1. / 3., 2. / 3., 2. / 3.};
        dealii::Tensor<2, dim> K;
        K[0][1] = -n[2];
        K[0][2] = n[1];
        K[1][0] = n[2];
        K[1][2] = -n[0];
        K[2][0] = -n[1];
        K[2][1] = n[0];
        R       = dealii::Tensor<2, dim>(dealii::unit_symmetric_tensor<dim>()) +
            std::sin(angle) * K + (1. - std::cos(angle)) * K * K;
      }
    return R;
  }

  // x ↦ R x on the deformed cell: the nodal forces rotate with R, the
  // Cauchy stress to R σ Rᵀ, the energy stays.
  template <int dim>
  void
  check_objectivity()
  {
    const dealii::Tensor<2, dim> R = rotation<dim>();
    for (const Variant<dim> &variant : variants<dim>())
      {
        const SingleCell<dim> cell(variant.displacement_degree);
        const double poisson_ratio = nearly_incompressible_poisson_ratio;
        const NearlyIncompressibleNeoHookeanAssembler<dim> law(
          youngs_modulus_for(poisson_ratio), poisson_ratio, variant.dilatation);
        const auto u = cell.interpolate(general_displacement<dim>);
        const auto u_rotated =
          cell.interpolate([&](const dealii::Point<dim> &X) {
            const dealii::Tensor<1, dim> x = X + general_displacement<dim>(X);
            return dealii::Tensor<1, dim>(R * x - X);
          });
        const auto force         = internal_force(law, cell, u);
        const auto force_rotated = internal_force(law, cell, u_rotated);

        // Group the nodal forces by support point: dofs i with the same
        // point hold the components of one nodal force.
        double difference = 0., largest = 0.;
        for (unsigned int i = 0; i < u.size(); ++i)
          {
            double expected = 0.;
            for (unsigned int k = 0; k < u.size(); ++k)
              if (cell.support_points[k].distance(cell.support_points[i]) <
                  1e-12 * cell_size)
                expected +=
                  R[cell.components[i]][cell.components[k]] * force[k];
            difference =
              std::max(difference, std::abs(force_rotated[i] - expected));
            largest = std::max(largest, std::abs(force[i]));
          }
        EXPECT_LT(difference / largest, 1e-11);

        const auto stress = law.cauchy_stress(*cell.fe_values, u);
        const auto stress_rotated =
          law.cauchy_stress(*cell.fe_values, u_rotated);
        for (unsigned int q = 0; q < stress.size(); ++q)
          {
            const dealii::Tensor<2, dim> expected =
              R * dealii::Tensor<2, dim>(stress[q]) * dealii::transpose(R);
            EXPECT_LT(
              (dealii::Tensor<2, dim>(stress_rotated[q]) - expected).norm(),
              1e-11 * stress[q].norm());
          }
        EXPECT_NEAR(law.strain_energy(*cell.fe_values, u_rotated),
                    law.strain_energy(*cell.fe_values, u),
                    1e-11 * law.strain_energy(*cell.fe_values, u));
      }
  }

  TEST(NearlyIncompressibleAssembler, Objectivity2D)
  {
    check_objectivity<2>();
  }

  TEST(NearlyIncompressibleAssembler, Objectivity3D)
  {
    check_objectivity<3>();
  }


  /**
   * The closed-form neo-Hookean Cauchy stress of a homogeneous F with the
   * 3×3 left Cauchy–Green tensor (b_zz = 1 in plane strain):
   *   σ = μ J^(−5/3) (b − I₁/3 I) + κ/2 (J − 1/J) I.
   * Returns the 3×3 tensor.
   */
  template <int dim>
  dealii::Tensor<2, 3>
  closed_form_cauchy_stress(const dealii::Tensor<2, dim> &F,
                            const double                  mu,
                            const double                  kappa)
  {
    dealii::Tensor<2, 3> F3;
    F3[2][2] = 1.;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        F3[i][j] = F[i][j];
    const double               J = dealii::determinant(F3);
    const dealii::Tensor<2, 3> b = F3 * dealii::transpose(F3);
    const dealii::Tensor<2, 3> I = dealii::unit_symmetric_tensor<3>();
    return mu * std::pow(J, -5. / 3.) * (b - dealii::trace(b) / 3. * I) +
           0.5 * kappa * (J - 1. / J) * I;
  }

  template <int dim>
  void
  check_homogeneous(const dealii::Tensor<2, dim> &F0,
                    const double                  poisson_ratio,
                    const double                  stress_tolerance)
  {
    for (const Variant<dim> &variant : variants<dim>())
      {
        const SingleCell<dim> cell(variant.displacement_degree);
        const NearlyIncompressibleNeoHookeanAssembler<dim> law(
          youngs_modulus_for(poisson_ratio), poisson_ratio, variant.dilatation);
        const auto u = cell.interpolate([&](const dealii::Point<dim> &X) {
          return dealii::Tensor<1, dim>(
            (F0 -
             dealii::Tensor<2, dim>(dealii::unit_symmetric_tensor<dim>())) *
            X);
        });
        const dealii::Tensor<2, 3> expected =
          closed_form_cauchy_stress(F0,
                                    law.shear_modulus(),
                                    law.bulk_modulus());
        const auto stress = law.cauchy_stress(*cell.fe_values, u);
        const auto stress_zz =
          law.out_of_plane_cauchy_stress(*cell.fe_values, u);
        for (unsigned int q = 0; q < stress.size(); ++q)
          {
            for (unsigned int i = 0; i < dim; ++i)
              for (unsigned int j = 0; j < dim; ++j)
                EXPECT_NEAR(stress[q][i][j], expected[i][j], stress_tolerance);
            EXPECT_NEAR(stress_zz[q], expected[2][2], stress_tolerance);
          }

        // The force is ∫ P : ∇φ_i with the closed-form P = J σ F⁻ᵀ.
        dealii::Tensor<2, dim> sigma;
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
            sigma[i][j] = expected[i][j];
        const dealii::Tensor<2, dim> P = dealii::determinant(F0) * sigma *
                                         dealii::transpose(dealii::invert(F0));
        const auto force = internal_force(law, cell, u);
        const dealii::FEValuesExtractors::Vector displacement(0);
        for (unsigned int i = 0; i < u.size(); ++i)
          {
            double expected_force = 0.;
            for (unsigned int q = 0; q < cell.quadrature.size(); ++q)
              expected_force +=
                cell.fe_values->JxW(q) *
                dealii::scalar_product(
                  P, (*cell.fe_values)[displacement].gradient(i, q));
            EXPECT_NEAR(force[i],
                        expected_force,
                        stress_tolerance * std::pow(cell_size, dim - 1));
          }
      }
  }

  TEST(NearlyIncompressibleAssembler, HomogeneousDeformationClosedForm2D)
  {
    // Stresses of order μ and κ (J − 1) ~ 1e10 Pa: 1e-7 relative.
    check_homogeneous<2>(general_deformation_gradient<2>(), 0.3, 1e2);
    check_homogeneous<2>(general_deformation_gradient<2>(),
                         nearly_incompressible_poisson_ratio,
                         1e4);
  }

  TEST(NearlyIncompressibleAssembler, HomogeneousDeformationClosedForm3D)
  {
    check_homogeneous<3>(general_deformation_gradient<3>(), 0.3, 1e2);
    check_homogeneous<3>(general_deformation_gradient<3>(),
                         nearly_incompressible_poisson_ratio,
                         1e4);
  }


  // ν = 0.4999 (κ ≈ 5000 μ): an isochoric F (det F = 1: stretch
  // diag(1.25, 0.8) with shear and a rotation) has zero pressure and the
  // same, finite, stress as at ν = 0.3 with the same μ; a nearly isochoric
  // F (J = 1 + 1e-5) has the finite pressure κ/2 (J − 1/J) ≈ κ · 1e-5.
  template <int dim>
  dealii::Tensor<2, dim>
  isochoric_deformation_gradient(const double volume_change)
  {
    dealii::Tensor<2, dim> stretch_and_shear;
    stretch_and_shear[0][0] = 1.25;
    stretch_and_shear[1][1] = 0.8;
    stretch_and_shear[0][1] = 0.3;
    if (dim == 3)
      stretch_and_shear[2][2] = 1.;
    stretch_and_shear[0][0] *= volume_change;
    return rotation<dim>() * stretch_and_shear;
  }

  template <int dim>
  void
  check_incompressible_limit()
  {
    const dealii::Tensor<2, dim> F_isochoric =
      isochoric_deformation_gradient<dim>(1.);
    const dealii::Tensor<2, dim> F_nearly =
      isochoric_deformation_gradient<dim>(1. + 1e-5);
    for (const Variant<dim> &variant : variants<dim>())
      {
        const SingleCell<dim> cell(variant.displacement_degree);
        const auto homogeneous = [&](const dealii::Tensor<2, dim> &F) {
          return cell.interpolate([&](const dealii::Point<dim> &X) {
            return dealii::Tensor<1, dim>(
              (F -
               dealii::Tensor<2, dim>(dealii::unit_symmetric_tensor<dim>())) *
              X);
          });
        };
        const NearlyIncompressibleNeoHookeanAssembler<dim>
          nearly_incompressible(youngs_modulus_for(
                                  nearly_incompressible_poisson_ratio),
                                nearly_incompressible_poisson_ratio,
                                variant.dilatation);
        const NearlyIncompressibleNeoHookeanAssembler<dim> compressible(
          youngs_modulus_for(0.3), 0.3, variant.dilatation);
        // κ/μ = 2 (1 + ν) / (3 (1 − 2ν)) ≈ 5000.
        const double nu = nearly_incompressible_poisson_ratio;
        ASSERT_NEAR(nearly_incompressible.bulk_modulus() / shear_modulus,
                    2. * (1. + nu) / (3. * (1. - 2. * nu)),
                    1e-6);

        const auto u_isochoric = homogeneous(F_isochoric);
        const auto stress =
          nearly_incompressible.cauchy_stress(*cell.fe_values, u_isochoric);
        const auto stress_compressible =
          compressible.cauchy_stress(*cell.fe_values, u_isochoric);
        for (unsigned int q = 0; q < stress.size(); ++q)
          {
            EXPECT_LT((stress[q] - stress_compressible[q]).norm(),
                      1e-6 * shear_modulus);
            EXPECT_LT(stress[q].norm(), 10. * shear_modulus);
          }
        for (const double p :
             nearly_incompressible.pressure(*cell.fe_values, u_isochoric))
          EXPECT_LT(std::abs(p), 1e-6 * shear_modulus);

        const double J     = dealii::determinant(F_nearly);
        const double kappa = nearly_incompressible.bulk_modulus();
        for (const double p :
             nearly_incompressible.pressure(*cell.fe_values,
                                            homogeneous(F_nearly)))
          EXPECT_NEAR(p, 0.5 * kappa * (J - 1. / J), 1e-6 * shear_modulus);
      }
  }

  TEST(NearlyIncompressibleAssembler, IncompressibleLimitKeepsPressureFinite2D)
  {
    check_incompressible_limit<2>();
  }

  TEST(NearlyIncompressibleAssembler, IncompressibleLimitKeepsPressureFinite3D)
  {
    check_incompressible_limit<3>();
  }


  TEST(NearlyIncompressibleAssembler, InvertedCellAndBadModuliAreRejected)
  {
    const SingleCell<2>                              cell(1);
    const NearlyIncompressibleNeoHookeanAssembler<2> law(
      youngs_modulus_for(0.4999), 0.4999);
    // x = −X: det F = 1 in 2D, so fold only one axis: det F = −1.
    const auto u = cell.interpolate([](const dealii::Point<2> &X) {
      return dealii::Tensor<1, 2>({-2. * X[0], 0.});
    });
    dealii::FullMatrix<double> tangent;
    dealii::Vector<double>     force;
    EXPECT_THROW(law.assemble(*cell.fe_values, u, tangent, force),
                 InvertedDeformationError);
    EXPECT_THROW(NearlyIncompressibleNeoHookeanAssembler<2>(1e6, 0.5),
                 std::invalid_argument);
    EXPECT_THROW(NearlyIncompressibleNeoHookeanAssembler<2>(-1e6, 0.3),
                 std::invalid_argument);
  }
} // namespace
