// The finite-strain laws at a single material point (no mesh): the tangent
// against central differences of P, P against central differences of Ψ,
// a stress-free reference state, objectivity, and the small-strain limit
// equal to the linear law, for St. Venant–Kirchhoff and neo-Hookean in 2D
// (plane strain) and 3D.
#include "solid_dealii/finite_strain_materials.h"
#include "solid_dealii/thermo_elastic_material.h"

#include <cmath>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>
#include <gtest/gtest.h>

namespace
{
  using namespace fsci::solid;

  // Steel-like moduli, so that the tolerances are tested at the magnitudes a
  // run sees (stresses of order 1e10 Pa), not at unit moduli.
  constexpr double youngs_modulus = 2.1e11;
  constexpr double poisson_ratio  = 0.3;

  // The upper-left dim × dim block of a 3 × 3 matrix.
  template <int dim>
  dealii::Tensor<2, dim>
  leading_block(const double (&values)[3][3])
  {
    dealii::Tensor<2, dim> F;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        F[i][j] = values[i][j];
    return F;
  }

  // A general deformation gradient: stretch, shear and a rotation part,
  // det F ≈ 1.16 in 3D and ≈ 1.08 in 2D (its upper-left block).
  template <int dim>
  dealii::Tensor<2, dim>
  general_deformation_gradient()
  {
    const double values[3][3] = {{1.2, 0.1, -0.05},
                                 {0.03, 0.9, 0.2},
                                 {-0.1, 0.15, 1.1}};
    return leading_block<dim>(values);
  }

  // A compressed, sheared state (det F < 1), where ln J < 0 changes the sign
  // of the neo-Hookean volumetric factor.
  template <int dim>
  dealii::Tensor<2, dim>
  compressed_deformation_gradient()
  {
    const double values[3][3] = {{0.8, -0.2, 0.0},
                                 {0.1, 0.85, 0.05},
                                 {0.0, 0.1, 0.9}};
    return leading_block<dim>(values);
  }

  template <int dim>
  dealii::Tensor<2, dim>
  unit_tensor()
  {
    return dealii::Tensor<2, dim>(dealii::unit_symmetric_tensor<dim>());
  }

  template <int dim>
  dealii::Tensor<2, dim>
  basis_tensor(const unsigned int k, const unsigned int l)
  {
    dealii::Tensor<2, dim> basis;
    basis[k][l] = 1.;
    return basis;
  }

  // (f(F + h e_kL) − f(F − h e_kL)) / (2h): the central difference of f
  // with respect to F_kL.
  template <int dim, typename Function>
  auto
  central_difference(const Function               &f,
                     const dealii::Tensor<2, dim> &F,
                     const unsigned int            k,
                     const unsigned int            L,
                     const double                  h)
  {
    const dealii::Tensor<2, dim> perturbation = h * basis_tensor<dim>(k, L);
    return (f(F + perturbation) - f(F - perturbation)) / (2. * h);
  }

  // Largest |A_iJkL − (P(F + h e_kL) − P(F − h e_kL))_iJ / (2h)| over all
  // entries, relative to the largest |A_iJkL|. h = 1e-5 against F entries
  // of order 1: truncation ~1e-10, round-off ~1e-16 / 1e-5.
  template <typename Material, int dim>
  double
  tangent_difference_relative(const Material               &material,
                              const dealii::Tensor<2, dim> &F)
  {
    const double                 h = 1e-5;
    const dealii::Tensor<4, dim> tangent =
      material.first_piola_kirchhoff_tangent(F);
    double largest_entry = 0., largest_difference = 0.;
    for (unsigned int k = 0; k < dim; ++k)
      for (unsigned int L = 0; L < dim; ++L)
        {
          const dealii::Tensor<2, dim> difference = central_difference(
            [&](const dealii::Tensor<2, dim> &G) {
              return material.first_piola_kirchhoff_stress(G);
            },
            F,
            k,
            L,
            h);
          for (unsigned int i = 0; i < dim; ++i)
            for (unsigned int J = 0; J < dim; ++J)
              {
                largest_entry =
                  std::max(largest_entry, std::abs(tangent[i][J][k][L]));
                largest_difference =
                  std::max(largest_difference,
                           std::abs(tangent[i][J][k][L] - difference[i][J]));
              }
        }
    return largest_difference / largest_entry;
  }

  // Largest |P_kL − ∂Ψ/∂F_kL| by central differences, relative to max |P|:
  // checks that P is the derivative of the stated energy.
  template <typename Material, int dim>
  double
  stress_difference_relative(const Material               &material,
                             const dealii::Tensor<2, dim> &F)
  {
    const double                 h = 1e-6;
    const dealii::Tensor<2, dim> stress =
      material.first_piola_kirchhoff_stress(F);
    double largest_entry = 0., largest_difference = 0.;
    for (unsigned int k = 0; k < dim; ++k)
      for (unsigned int L = 0; L < dim; ++L)
        {
          const double difference = central_difference(
            [&](const dealii::Tensor<2, dim> &G) {
              return material.strain_energy_density(G);
            },
            F,
            k,
            L,
            h);
          largest_entry = std::max(largest_entry, std::abs(stress[k][L]));
          largest_difference =
            std::max(largest_difference, std::abs(stress[k][L] - difference));
        }
    return largest_difference / largest_entry;
  }

  // A rotation about an axis that is not a coordinate axis in 3D, about z
  // in 2D.
  template <int dim>
  dealii::Tensor<2, dim>
  rotation()
  {
    const double           angle = 0.7;
    dealii::Tensor<2, dim> Q;
    if (dim == 2)
      {
        Q[0][0] = std::cos(angle);
        Q[0][1] = -std::sin(angle);
        Q[1][0] = std::sin(angle);
        Q[1][1] = std::cos(angle);
      }
    else
      {
        // Rodrigues' formula for the unit axis (1, 2, 2) / 3.
        const double axis[3] = {1. / 3., 2. / 3., 2. / 3.};
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
            Q[i][j] = (1. - std::cos(angle)) * axis[i] * axis[j] +
                      (i == j ? std::cos(angle) : 0.);
        Q[0][1] -= std::sin(angle) * axis[2];
        Q[1][0] += std::sin(angle) * axis[2];
        Q[0][2] += std::sin(angle) * axis[1];
        Q[2][0] -= std::sin(angle) * axis[1];
        Q[1][2] -= std::sin(angle) * axis[0];
        Q[2][1] += std::sin(angle) * axis[0];
      }
    return Q;
  }

  template <typename Material, int dim>
  void
  check_law(const Material &material)
  {
    for (const dealii::Tensor<2, dim> &F :
         {general_deformation_gradient<dim>(),
          compressed_deformation_gradient<dim>()})
      {
        EXPECT_LT(tangent_difference_relative(material, F), 1e-6);
        EXPECT_LT(stress_difference_relative(material, F), 1e-6);

        // Objectivity: P(Q F) = Q P(F) for a rotation Q.
        const dealii::Tensor<2, dim> Q = rotation<dim>();
        const dealii::Tensor<2, dim> stress =
          material.first_piola_kirchhoff_stress(F);
        EXPECT_LT(
          (material.first_piola_kirchhoff_stress(Q * F) - Q * stress).norm() /
            stress.norm(),
          1e-12);
      }

    // The reference state is stress free: exactly zero for an exact I.
    const dealii::Tensor<2, dim> reference_stress =
      material.first_piola_kirchhoff_stress(unit_tensor<dim>());
    EXPECT_EQ(reference_stress.norm(), 0.);
    EXPECT_EQ(material.strain_energy_density(unit_tensor<dim>()), 0.);

    // Small-strain limit: the tangent at F = I is the linear law's
    // stiffness, A_iJkL = λ δ_iJ δ_kL + μ (δ_ik δ_JL + δ_iL δ_kJ), so for
    // each unit displacement gradient H, A(I) : H = σ(sym H) (to 1e-12 of
    // the stiffness); and P(I + s H) / s → σ(sym H) with an O(s) error
    // (s = 1e-7, so 1e-6 relative).
    const ThermoElasticMaterial<dim> linear(youngs_modulus,
                                            poisson_ratio,
                                            0.,
                                            0.);
    const dealii::Tensor<4, dim>     reference_tangent =
      material.first_piola_kirchhoff_tangent(unit_tensor<dim>());
    const double stiffness_scale =
      2. * linear.shear_modulus() + linear.lame_lambda();
    const double scale = 1e-7;
    for (unsigned int k = 0; k < dim; ++k)
      for (unsigned int l = 0; l < dim; ++l)
        {
          const dealii::Tensor<2, dim> displacement_gradient =
            basis_tensor<dim>(k, l);
          const dealii::Tensor<2, dim> linear_stress(
            linear.stress(dealii::symmetrize(displacement_gradient), 0.));
          const dealii::Tensor<2, dim> tangent_stress =
            dealii::double_contract<2, 0, 3, 1>(reference_tangent,
                                                displacement_gradient);
          EXPECT_LT((tangent_stress - linear_stress).norm() / stiffness_scale,
                    1e-12)
            << "H = e_" << k << l;

          const dealii::Tensor<2, dim> small_strain_stress =
            material.first_piola_kirchhoff_stress(
              unit_tensor<dim>() + scale * displacement_gradient) /
            scale;
          EXPECT_LT((small_strain_stress - linear_stress).norm() /
                      linear_stress.norm(),
                    1e-6)
            << "H = e_" << k << l;
        }
  }

  TEST(FiniteStrainMaterials, SaintVenantKirchhoffPlaneStrain)
  {
    check_law<SaintVenantKirchhoffMaterial<2>, 2>(
      SaintVenantKirchhoffMaterial<2>(youngs_modulus, poisson_ratio));
  }

  TEST(FiniteStrainMaterials, SaintVenantKirchhoff3D)
  {
    check_law<SaintVenantKirchhoffMaterial<3>, 3>(
      SaintVenantKirchhoffMaterial<3>(youngs_modulus, poisson_ratio));
  }

  TEST(FiniteStrainMaterials, NeoHookeanPlaneStrain)
  {
    check_law<NeoHookeanMaterial<2>, 2>(
      NeoHookeanMaterial<2>(youngs_modulus, poisson_ratio));
  }

  TEST(FiniteStrainMaterials, NeoHookean3D)
  {
    check_law<NeoHookeanMaterial<3>, 3>(
      NeoHookeanMaterial<3>(youngs_modulus, poisson_ratio));
  }

  // Uniaxial stretch F = diag(s, 1, 1) in closed form: the laws differ at
  // finite strain, which the generic checks above cannot tell apart from a
  // wrong but self-consistent law.
  TEST(FiniteStrainMaterials, UniaxialStretchClosedForm)
  {
    const LameParameters lame(youngs_modulus, poisson_ratio);
    const double         stretch = 1.3;
    dealii::Tensor<2, 3> F       = unit_tensor<3>();
    F[0][0]                      = stretch;
    const double green_strain    = 0.5 * (stretch * stretch - 1.);

    // SVK: S_xx = (λ + 2μ) E_xx, P_xx = s S_xx, P_yy = P_zz = λ E_xx.
    const dealii::Tensor<2, 3> svk =
      SaintVenantKirchhoffMaterial<3>(youngs_modulus, poisson_ratio)
        .first_piola_kirchhoff_stress(F);
    EXPECT_NEAR(svk[0][0] /
                  (stretch * (lame.lambda + 2. * lame.mu) * green_strain),
                1.,
                1e-14);
    EXPECT_NEAR(svk[1][1] / (lame.lambda * green_strain), 1., 1e-14);
    EXPECT_NEAR(svk[2][2] / (lame.lambda * green_strain), 1., 1e-14);

    // Neo-Hookean: P_xx = μ (s − 1/s) + λ ln s / s, P_yy = P_zz = λ ln s.
    const dealii::Tensor<2, 3> neo_hookean =
      NeoHookeanMaterial<3>(youngs_modulus, poisson_ratio)
        .first_piola_kirchhoff_stress(F);
    EXPECT_NEAR(neo_hookean[0][0] / (lame.mu * (stretch - 1. / stretch) +
                                     lame.lambda * std::log(stretch) / stretch),
                1.,
                1e-14);
    EXPECT_NEAR(neo_hookean[1][1] / (lame.lambda * std::log(stretch)),
                1.,
                1e-14);
    EXPECT_NEAR(neo_hookean[2][2] / (lame.lambda * std::log(stretch)),
                1.,
                1e-14);
    EXPECT_EQ(neo_hookean[0][1], 0.);
  }

  TEST(FiniteStrainMaterials, NeoHookeanRejectsInvertedDeformation)
  {
    const NeoHookeanMaterial<2> material(youngs_modulus, poisson_ratio);
    dealii::Tensor<2, 2>        inverted = unit_tensor<2>();
    inverted[0][0]                       = -0.5;
    try
      {
        material.first_piola_kirchhoff_stress(inverted);
        FAIL() << "no exception for det F = -0.5";
      }
    catch (const InvertedDeformationError &error)
      {
        EXPECT_NE(std::string(error.what()).find("det F = -0.5"),
                  std::string::npos)
          << error.what();
      }
  }
} // namespace
