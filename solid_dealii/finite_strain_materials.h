#ifndef FSCI_SOLID_FINITE_STRAIN_MATERIALS_H
#define FSCI_SOLID_FINITE_STRAIN_MATERIALS_H

#include <cmath>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>
#include <sstream>
#include <stdexcept>

namespace fsci::solid
{
  /**
   * A deformation gradient with det F ≤ 0: the element is inverted and no
   * hyperelastic law (nor the Newton solve that asked) can continue from it.
   */
  class InvertedDeformationError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /**
   * The Lamé parameters from Young's modulus and Poisson's ratio, with the
   * same formulas as the linear law, so that every law linearises to it.
   */
  struct LameParameters
  {
    LameParameters(const double youngs_modulus, const double poisson_ratio)
        : lambda(youngs_modulus * poisson_ratio /
                 ((1. + poisson_ratio) * (1. - 2. * poisson_ratio)))
        , mu(youngs_modulus / (2. * (1. + poisson_ratio)))
    {
    }

    const double lambda;
    const double mu;
  };

  /**
   * St. Venant–Kirchhoff: S = λ tr(E) I + 2 μ E with the Green–Lagrange
   * strain E = ½ (Fᵀ F − I), P = F S.
   *
   * In 2D the model is plane strain: F_zz = 1 and F_xz = F_zx = ... = 0, so
   * E_zz = 0 and the in-plane part of S is the same formula on 2×2 tensors;
   * S_zz = λ tr(E) only matters for output and is not needed here.
   *
   * Tangents are A_iJkL = ∂P_iJ / ∂F_kL, the index order the total-Lagrangian
   * weak form ∫ ∇δu : A : ∇Δu uses.
   */
  template <int dim>
  class SaintVenantKirchhoffMaterial
  {
  public:
    SaintVenantKirchhoffMaterial(const double youngs_modulus,
                                 const double poisson_ratio)
        : lame(youngs_modulus, poisson_ratio)
    {
    }

    /** Ψ = λ/2 (tr E)² + μ E : E. */
    double
    strain_energy_density(
      const dealii::Tensor<2, dim> &deformation_gradient) const
    {
      const dealii::Tensor<2, dim> strain =
        green_lagrange_strain(deformation_gradient);
      const double trace = dealii::trace(strain);
      return 0.5 * lame.lambda * trace * trace +
             lame.mu * dealii::scalar_product(strain, strain);
    }

    dealii::Tensor<2, dim>
    first_piola_kirchhoff_stress(
      const dealii::Tensor<2, dim> &deformation_gradient) const
    {
      return deformation_gradient *
             second_piola_kirchhoff_stress(deformation_gradient);
    }

    /**
     * A_iJkL = δ_ik S_JL + λ F_iJ F_kL + μ (F_iL F_kJ + (F Fᵀ)_ik δ_JL): the
     * geometric term from ∂F/∂F, then F ∂S/∂F with
     * ∂E_MJ/∂F_kL = ½ (δ_ML F_kJ + F_kM δ_JL).
     */
    dealii::Tensor<4, dim>
    first_piola_kirchhoff_tangent(
      const dealii::Tensor<2, dim> &deformation_gradient) const
    {
      const dealii::Tensor<2, dim> &F = deformation_gradient;
      const dealii::Tensor<2, dim>  S = second_piola_kirchhoff_stress(F);
      const dealii::Tensor<2, dim> left_cauchy_green = F * dealii::transpose(F);

      dealii::Tensor<4, dim> tangent;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int J = 0; J < dim; ++J)
          for (unsigned int k = 0; k < dim; ++k)
            for (unsigned int L = 0; L < dim; ++L)
              {
                double value =
                  lame.lambda * F[i][J] * F[k][L] + lame.mu * F[i][L] * F[k][J];
                if (i == k)
                  value += S[J][L];
                if (J == L)
                  value += lame.mu * left_cauchy_green[i][k];
                tangent[i][J][k][L] = value;
              }
      return tangent;
    }

  private:
    static dealii::Tensor<2, dim>
    green_lagrange_strain(const dealii::Tensor<2, dim> &deformation_gradient)
    {
      return 0.5 *
             (dealii::transpose(deformation_gradient) * deformation_gradient -
              dealii::Tensor<2, dim>(dealii::unit_symmetric_tensor<dim>()));
    }

    dealii::Tensor<2, dim>
    second_piola_kirchhoff_stress(
      const dealii::Tensor<2, dim> &deformation_gradient) const
    {
      const dealii::Tensor<2, dim> strain =
        green_lagrange_strain(deformation_gradient);
      return 2. * lame.mu * strain +
             lame.lambda * dealii::trace(strain) *
               dealii::Tensor<2, dim>(dealii::unit_symmetric_tensor<dim>());
    }

    const LameParameters lame;
  };

  /**
   * Compressible neo-Hookean:
   *   Ψ = μ/2 (I₁ − 3) − μ ln J + λ/2 (ln J)²,
   *   P = μ F + (λ ln J − μ) F⁻ᵀ,
   * with I₁ = tr(Fᵀ F) and J = det F.
   *
   * In 2D (plane strain, F_zz = 1) I₁ gains the out-of-plane 1, which does
   * not change P, and J is the in-plane determinant, so P and its tangent are
   * the same formulas on 2×2 tensors.
   *
   * Throws InvertedDeformationError for J ≤ 0, where ln J does not exist.
   */
  template <int dim>
  class NeoHookeanMaterial
  {
  public:
    NeoHookeanMaterial(const double youngs_modulus, const double poisson_ratio)
        : lame(youngs_modulus, poisson_ratio)
    {
    }

    double
    strain_energy_density(
      const dealii::Tensor<2, dim> &deformation_gradient) const
    {
      const double log_volume_ratio =
        checked_log_volume_ratio(deformation_gradient);
      const double first_invariant =
        dealii::scalar_product(deformation_gradient, deformation_gradient) +
        (3 - dim);
      return 0.5 * lame.mu * (first_invariant - 3.) -
             lame.mu * log_volume_ratio +
             0.5 * lame.lambda * log_volume_ratio * log_volume_ratio;
    }

    dealii::Tensor<2, dim>
    first_piola_kirchhoff_stress(
      const dealii::Tensor<2, dim> &deformation_gradient) const
    {
      const double log_volume_ratio =
        checked_log_volume_ratio(deformation_gradient);
      return lame.mu * deformation_gradient +
             (lame.lambda * log_volume_ratio - lame.mu) *
               dealii::transpose(dealii::invert(deformation_gradient));
    }

    /**
     * A_iJkL = μ δ_ik δ_JL + λ F⁻ᵀ_iJ F⁻ᵀ_kL − (λ ln J − μ) F⁻ᵀ_iL F⁻ᵀ_kJ,
     * from ∂(ln J)/∂F = F⁻ᵀ and ∂F⁻ᵀ_iJ/∂F_kL = −F⁻ᵀ_iL F⁻ᵀ_kJ.
     */
    dealii::Tensor<4, dim>
    first_piola_kirchhoff_tangent(
      const dealii::Tensor<2, dim> &deformation_gradient) const
    {
      const double log_volume_ratio =
        checked_log_volume_ratio(deformation_gradient);
      const dealii::Tensor<2, dim> inverse_transpose =
        dealii::transpose(dealii::invert(deformation_gradient));
      const double volumetric_factor = lame.lambda * log_volume_ratio - lame.mu;

      dealii::Tensor<4, dim> tangent;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int J = 0; J < dim; ++J)
          for (unsigned int k = 0; k < dim; ++k)
            for (unsigned int L = 0; L < dim; ++L)
              {
                double value = lame.lambda * inverse_transpose[i][J] *
                                 inverse_transpose[k][L] -
                               volumetric_factor * inverse_transpose[i][L] *
                                 inverse_transpose[k][J];
                if (i == k && J == L)
                  value += lame.mu;
                tangent[i][J][k][L] = value;
              }
      return tangent;
    }

  private:
    static double
    checked_log_volume_ratio(const dealii::Tensor<2, dim> &deformation_gradient)
    {
      const double volume_ratio = dealii::determinant(deformation_gradient);
      if (!(volume_ratio > 0.))
        {
          std::ostringstream message;
          message << "neo-Hookean material: inverted deformation, det F = "
                  << volume_ratio << " (must be > 0)";
          throw InvertedDeformationError(message.str());
        }
      return std::log(volume_ratio);
    }

    const LameParameters lame;
  };
} // namespace fsci::solid

#endif
