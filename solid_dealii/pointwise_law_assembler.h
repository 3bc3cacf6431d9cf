#ifndef FSCI_SOLID_POINTWISE_LAW_ASSEMBLER_H
#define FSCI_SOLID_POINTWISE_LAW_ASSEMBLER_H

#include "solid_dealii/finite_strain_cell_assembler.h"
#include "solid_dealii/finite_strain_materials.h"
#include "solid_dealii/thermo_elastic_material.h"

namespace fsci::solid
{
  /**
   * The small-strain law in the form of a finite-strain one, for a linear
   * elastic body in a run that needs Newton for another body:
   * P(F) = σ(ε) with ε = sym(F − I) (geometrically linear), so Newton
   * converges for it in one iteration. No thermal strain.
   */
  template <int dim>
  class SmallStrainLaw
  {
  public:
    SmallStrainLaw(const double youngs_modulus, const double poisson_ratio)
        : lame(youngs_modulus, poisson_ratio)
    {
    }

    double
    strain_energy_density(const dealii::Tensor<2, dim> &F) const
    {
      const dealii::SymmetricTensor<2, dim> strain = small_strain(F);
      return lame.mu * strain * strain +
             0.5 * lame.lambda * dealii::trace(strain) * dealii::trace(strain);
    }

    dealii::Tensor<2, dim>
    first_piola_kirchhoff_stress(const dealii::Tensor<2, dim> &F) const
    {
      const dealii::SymmetricTensor<2, dim> strain = small_strain(F);
      return dealii::Tensor<2, dim>(2. * lame.mu * strain +
                                    lame.lambda * dealii::trace(strain) *
                                      dealii::unit_symmetric_tensor<dim>());
    }

    dealii::Tensor<4, dim>
    first_piola_kirchhoff_tangent(const dealii::Tensor<2, dim> &) const
    {
      dealii::Tensor<4, dim> tangent;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          {
            tangent[i][i][j][j] += lame.lambda;
            tangent[i][j][i][j] += lame.mu;
            tangent[i][j][j][i] += lame.mu;
          }
      return tangent;
    }

  private:
    static dealii::SymmetricTensor<2, dim>
    small_strain(const dealii::Tensor<2, dim> &F)
    {
      return dealii::symmetrize(
        F - dealii::Tensor<2, dim>(dealii::unit_symmetric_tensor<dim>()));
    }

    const LameParameters lame;
  };


  /**
   * FiniteStrainCellAssembler for a law given point by point (P(F) and
   * ∂P/∂F, finite_strain_materials.h):
   *   f_int,i = Σ_q P(F_q) : ∇φ_i JxW,  K_ij = Σ_q ∇φ_i : A(F_q) : ∇φ_j JxW.
   * With `check_orientation`, det F ≤ 0 at a quadrature point throws
   * InvertedDeformationError for every law (St. Venant–Kirchhoff would
   * happily continue through an inverted element).
   */
  template <int dim, typename Law>
  class PointwiseLawAssembler : public FiniteStrainCellAssembler<dim>
  {
  public:
    PointwiseLawAssembler(const Law &law, const bool check_orientation)
        : law(law)
        , check_orientation(check_orientation)
    {
    }

    void
    assemble(const dealii::FEValues<dim> &fe_values,
             const std::vector<double>   &cell_displacement,
             dealii::FullMatrix<double>  &cell_tangent,
             dealii::Vector<double>      &cell_internal_force) const override;

    std::vector<dealii::SymmetricTensor<2, dim>>
    cauchy_stress(const dealii::FEValues<dim> &fe_values,
                  const std::vector<double> &cell_displacement) const override;

    double
    strain_energy(const dealii::FEValues<dim> &fe_values,
                  const std::vector<double> &cell_displacement) const override;

  private:
    /** F = I + ∇u at quadrature point q, checked if check_orientation. */
    dealii::Tensor<2, dim>
    deformation_gradient(const dealii::FEValues<dim> &fe_values,
                         const std::vector<double>   &cell_displacement,
                         const unsigned int           q) const;

    const Law  law;
    const bool check_orientation;
  };
} // namespace fsci::solid

#endif
