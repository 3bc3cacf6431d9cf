#include "solid_dealii/nearly_incompressible_assembler.h"

#include "solid_dealii/finite_strain_materials.h"

#include <array>
#include <cmath>
#include <deal.II/base/tensor.h>
#include <deal.II/fe/fe_values_extractors.h>
#include <sstream>
#include <stdexcept>

namespace fsci::solid
{
  namespace
  {
    /**
     * U(J̃) = κ/4 (J̃² − 1 − 2 ln J̃) and its first two derivatives, as
     * functions of the volume change δ = J̃ − 1: written in δ they keep
     * their relative accuracy near J̃ = 1 (U′ = κ/2 δ (2 + δ)/(1 + δ)),
     * where κ ~ 1e11 Pa would amplify the round-off of J̃ − 1.
     */
    double
    volumetric_energy(const double kappa, const double delta)
    {
      return 0.25 * kappa * (delta * (2. + delta) - 2. * std::log1p(delta));
    }

    double
    volumetric_energy_derivative(const double kappa, const double delta)
    {
      return 0.5 * kappa * delta * (2. + delta) / (1. + delta);
    }

    double
    volumetric_energy_second_derivative(const double kappa, const double delta)
    {
      return 0.5 * kappa * (1. + 1. / ((1. + delta) * (1. + delta)));
    }

    /** κ = λ + 2μ/3, the 3D bulk modulus (also in plane strain). */
    double
    bulk_modulus_of(const LameParameters &lame)
    {
      return lame.lambda + 2. / 3. * lame.mu;
    }

    /** The exponents of the monomials of total degree ≤ k in dim variables. */
    template <int dim>
    std::vector<std::array<unsigned int, dim>>
    monomial_exponents(const unsigned int degree)
    {
      std::vector<std::array<unsigned int, dim>> exponents;
      std::array<unsigned int, dim>              current{};
      // Count through all exponent tuples in [0, degree]^dim and keep those
      // of total degree ≤ degree; dim and degree are small.
      while (true)
        {
          unsigned int total = 0;
          for (const unsigned int e : current)
            total += e;
          if (total <= degree)
            exponents.push_back(current);
          unsigned int d = 0;
          while (d < dim && current[d] == degree)
            current[d++] = 0;
          if (d == dim)
            break;
          ++current[d];
        }
      return exponents;
    }

    void
    throw_inverted(const char *what, const double value)
    {
      std::ostringstream message;
      message << "nearly incompressible neo-Hookean: inverted deformation, "
              << what << " = " << value << " (must be > 0)";
      throw InvertedDeformationError(message.str());
    }
  } // namespace


  template <int dim>
  struct NearlyIncompressibleNeoHookeanAssembler<dim>::CellState
  {
    std::vector<dealii::Tensor<2, dim>> deformation_gradient;
    std::vector<dealii::Tensor<2, dim>> inverse_deformation_gradient;
    std::vector<double>                 volume_ratio;
    /** I₁ = tr(Fᵀ F), with the out-of-plane 1 in plane strain. */
    std::vector<double> first_invariant;
    /**
     * J̃ − 1 = Π (J − 1) (projecting the change keeps the reference state
     * exactly stress-free) and p̃ = Π U′(J̃) at the quadrature points.
     */
    std::vector<double> projected_volume_change;
    std::vector<double> pressure;
    /** N_qa: the dilatation basis at the quadrature points. */
    dealii::FullMatrix<double> basis;
    /** M⁻¹ with M_ab = ∫ N_a N_b dX. */
    dealii::FullMatrix<double> inverse_mass;
  };


  template <int dim>
  NearlyIncompressibleNeoHookeanAssembler<
    dim>::NearlyIncompressibleNeoHookeanAssembler(const double youngs_modulus,
                                                  const double poisson_ratio,
                                                  const Dilatation dilatation)
      : mu(LameParameters(youngs_modulus, poisson_ratio).mu)
      , kappa(bulk_modulus_of(LameParameters(youngs_modulus, poisson_ratio)))
      , dilatation(dilatation)
  {
    if (!(youngs_modulus > 0.))
      {
        std::ostringstream message;
        message << "nearly incompressible neo-Hookean: Young's modulus "
                << youngs_modulus << " must be > 0";
        throw std::invalid_argument(message.str());
      }
    if (!(poisson_ratio > -1. && poisson_ratio < 0.5))
      {
        std::ostringstream message;
        message << "nearly incompressible neo-Hookean: Poisson's ratio "
                << poisson_ratio << " must be in (-1, 0.5)";
        throw std::invalid_argument(message.str());
      }
  }


  template <int dim>
  double
  NearlyIncompressibleNeoHookeanAssembler<dim>::shear_modulus() const
  {
    return mu;
  }


  template <int dim>
  double
  NearlyIncompressibleNeoHookeanAssembler<dim>::bulk_modulus() const
  {
    return kappa;
  }


  template <int dim>
  typename NearlyIncompressibleNeoHookeanAssembler<dim>::CellState
  NearlyIncompressibleNeoHookeanAssembler<dim>::cell_state(
    const dealii::FEValues<dim> &fe_values,
    const std::vector<double>   &cell_displacement) const
  {
    const unsigned int n_q    = fe_values.n_quadrature_points;
    const unsigned int n_dofs = fe_values.dofs_per_cell;
    if (cell_displacement.size() != n_dofs)
      throw std::invalid_argument(
        "nearly incompressible neo-Hookean: cell displacement has " +
        std::to_string(cell_displacement.size()) + " entries, the cell " +
        std::to_string(n_dofs) + " degrees of freedom");
    const dealii::FEValuesExtractors::Vector displacement(0);

    CellState state;
    state.deformation_gradient.resize(n_q);
    state.inverse_deformation_gradient.resize(n_q);
    state.volume_ratio.resize(n_q);
    state.first_invariant.resize(n_q);
    for (unsigned int q = 0; q < n_q; ++q)
      {
        dealii::Tensor<2, dim> F(dealii::unit_symmetric_tensor<dim>());
        for (unsigned int i = 0; i < n_dofs; ++i)
          F += cell_displacement[i] * fe_values[displacement].gradient(i, q);
        const double J = dealii::determinant(F);
        if (!(J > 0.))
          throw_inverted("det F", J);
        state.deformation_gradient[q]         = F;
        state.inverse_deformation_gradient[q] = dealii::invert(F);
        state.volume_ratio[q]                 = J;
        state.first_invariant[q] = dealii::scalar_product(F, F) + (3 - dim);
      }

    // The dilatation basis: monomials of the reference coordinates (shifted
    // to the cell centre for conditioning), as FE_DGP; or, for the pointwise
    // law, one independent value per quadrature point (N = I).
    if (dilatation == Dilatation::projected)
      {
        const unsigned int displacement_degree = fe_values.get_fe().degree;
        if (displacement_degree < 1)
          throw std::invalid_argument(
            "nearly incompressible neo-Hookean: the displacement element "
            "must have degree >= 1");
        const auto exponents = monomial_exponents<dim>(displacement_degree - 1);
        state.basis.reinit(n_q, exponents.size());
        for (unsigned int q = 0; q < n_q; ++q)
          {
            const dealii::Point<dim> &xi = fe_values.get_quadrature().point(q);
            for (unsigned int a = 0; a < exponents.size(); ++a)
              {
                double value = 1.;
                for (unsigned int d = 0; d < dim; ++d)
                  value *= std::pow(xi[d] - 0.5, exponents[a][d]);
                state.basis(q, a) = value;
              }
          }
      }
    else
      {
        state.basis.reinit(n_q, n_q);
        for (unsigned int q = 0; q < n_q; ++q)
          state.basis(q, q) = 1.;
      }

    const unsigned int         n_basis = state.basis.n();
    dealii::FullMatrix<double> mass(n_basis, n_basis);
    for (unsigned int q = 0; q < n_q; ++q)
      for (unsigned int a = 0; a < n_basis; ++a)
        for (unsigned int b = 0; b < n_basis; ++b)
          mass(a, b) +=
            fe_values.JxW(q) * state.basis(q, a) * state.basis(q, b);
    state.inverse_mass.reinit(n_basis, n_basis);
    state.inverse_mass.invert(mass);

    // Π f at the quadrature points: N M⁻¹ ∫ N f.
    const auto project = [&](const std::vector<double> &values) {
      dealii::Vector<double> moments(n_basis), coefficients(n_basis);
      for (unsigned int q = 0; q < n_q; ++q)
        for (unsigned int a = 0; a < n_basis; ++a)
          moments[a] += fe_values.JxW(q) * state.basis(q, a) * values[q];
      state.inverse_mass.vmult(coefficients, moments);
      std::vector<double> projected(n_q, 0.);
      for (unsigned int q = 0; q < n_q; ++q)
        for (unsigned int a = 0; a < n_basis; ++a)
          projected[q] += state.basis(q, a) * coefficients[a];
      return projected;
    };

    std::vector<double> volume_change(n_q);
    for (unsigned int q = 0; q < n_q; ++q)
      volume_change[q] = state.volume_ratio[q] - 1.;
    state.projected_volume_change = project(volume_change);
    std::vector<double> volumetric_stress(n_q);
    for (unsigned int q = 0; q < n_q; ++q)
      {
        const double delta = state.projected_volume_change[q];
        if (!(delta > -1.))
          throw_inverted("projected dilatation", 1. + delta);
        volumetric_stress[q] = volumetric_energy_derivative(kappa, delta);
      }
    state.pressure = project(volumetric_stress);
    return state;
  }


  template <int dim>
  void
  NearlyIncompressibleNeoHookeanAssembler<dim>::assemble(
    const dealii::FEValues<dim> &fe_values,
    const std::vector<double>   &cell_displacement,
    dealii::FullMatrix<double>  &cell_tangent,
    dealii::Vector<double>      &cell_internal_force) const
  {
    const CellState    state   = cell_state(fe_values, cell_displacement);
    const unsigned int n_q     = fe_values.n_quadrature_points;
    const unsigned int n_dofs  = fe_values.dofs_per_cell;
    const unsigned int n_basis = state.basis.n();
    const dealii::FEValuesExtractors::Vector displacement(0);

    cell_tangent.reinit(n_dofs, n_dofs);
    cell_internal_force.reinit(n_dofs);

    // B_ai = ∫ N_a J F⁻ᵀ : ∇φ_i and D_ab = ∫ N_a U″(J̃) N_b, for the
    // derivative of the projected dilatation.
    dealii::FullMatrix<double> B(n_basis, n_dofs);
    dealii::FullMatrix<double> D(n_basis, n_basis);

    std::vector<dealii::Tensor<2, dim>> gradient(n_dofs);
    std::vector<dealii::Tensor<2, dim>> inverse_times_gradient(n_dofs);
    std::vector<double>                 F_dot_gradient(n_dofs);
    std::vector<double>                 inverse_transpose_dot_gradient(n_dofs);

    for (unsigned int q = 0; q < n_q; ++q)
      {
        const dealii::Tensor<2, dim> &F = state.deformation_gradient[q];
        const dealii::Tensor<2, dim> &F_inv =
          state.inverse_deformation_gradient[q];
        const double J                = state.volume_ratio[q];
        const double I1               = state.first_invariant[q];
        const double p                = state.pressure[q];
        const double JxW              = fe_values.JxW(q);
        const double isochoric_factor = mu * std::pow(J, -2. / 3.);
        const dealii::Tensor<2, dim> P_isochoric =
          isochoric_factor * (F - I1 / 3. * dealii::transpose(F_inv));

        const double U2 =
          volumetric_energy_second_derivative(kappa,
                                              state.projected_volume_change[q]);
        for (unsigned int a = 0; a < n_basis; ++a)
          for (unsigned int b = 0; b < n_basis; ++b)
            D(a, b) += JxW * state.basis(q, a) * U2 * state.basis(q, b);

        for (unsigned int i = 0; i < n_dofs; ++i)
          {
            gradient[i]               = fe_values[displacement].gradient(i, q);
            inverse_times_gradient[i] = F_inv * gradient[i];
            F_dot_gradient[i]         = dealii::scalar_product(F, gradient[i]);
            // F⁻ᵀ : G = tr(F⁻¹ G)
            inverse_transpose_dot_gradient[i] =
              dealii::trace(inverse_times_gradient[i]);

            cell_internal_force[i] +=
              JxW * (dealii::scalar_product(P_isochoric, gradient[i]) +
                     p * J * inverse_transpose_dot_gradient[i]);
            for (unsigned int a = 0; a < n_basis; ++a)
              B(a, i) +=
                JxW * state.basis(q, a) * J * inverse_transpose_dot_gradient[i];
          }

        // ∇φ_i : A_iso : ∇φ_j with
        // A_iso = μ J^(−2/3) [δ_ik δ_JL − ⅔ F_iJ F⁻ᵀ_kL − ⅔ F⁻ᵀ_iJ F_kL
        //                     + (2/9) I₁ F⁻ᵀ_iJ F⁻ᵀ_kL + ⅓ I₁ F⁻ᵀ_iL F⁻ᵀ_kJ],
        // and the geometric part of the volumetric term,
        // p̃ ∂(J F⁻ᵀ)/∂F = p̃ J [F⁻ᵀ_iJ F⁻ᵀ_kL − F⁻ᵀ_iL F⁻ᵀ_kJ].
        for (unsigned int i = 0; i < n_dofs; ++i)
          for (unsigned int j = 0; j < n_dofs; ++j)
            {
              const double cross =
                dealii::scalar_product(inverse_times_gradient[i],
                                       dealii::transpose(
                                         inverse_times_gradient[j]));
              const double Ti = inverse_transpose_dot_gradient[i];
              const double Tj = inverse_transpose_dot_gradient[j];
              const double isochoric =
                isochoric_factor *
                (dealii::scalar_product(gradient[i], gradient[j]) -
                 2. / 3. * (F_dot_gradient[i] * Tj + Ti * F_dot_gradient[j]) +
                 2. / 9. * I1 * Ti * Tj + I1 / 3. * cross);
              const double volumetric_geometric = p * J * (Ti * Tj - cross);
              cell_tangent(i, j) += JxW * (isochoric + volumetric_geometric);
            }
      }

    // + Bᵀ M⁻¹ D M⁻¹ B: the change of p̃ = Π U′(Π J) with the displacement.
    dealii::FullMatrix<double> DM(n_basis, n_basis), H(n_basis, n_basis);
    D.mmult(DM, state.inverse_mass);
    state.inverse_mass.mmult(H, DM);
    dealii::FullMatrix<double> HB(n_basis, n_dofs);
    H.mmult(HB, B);
    B.Tmmult(cell_tangent, HB, true);
  }


  template <int dim>
  std::vector<dealii::SymmetricTensor<2, dim>>
  NearlyIncompressibleNeoHookeanAssembler<dim>::cauchy_stress(
    const dealii::FEValues<dim> &fe_values,
    const std::vector<double>   &cell_displacement) const
  {
    const CellState state = cell_state(fe_values, cell_displacement);
    std::vector<dealii::SymmetricTensor<2, dim>> stress(
      fe_values.n_quadrature_points);
    for (unsigned int q = 0; q < stress.size(); ++q)
      {
        const dealii::Tensor<2, dim> &F = state.deformation_gradient[q];
        const double                  J = state.volume_ratio[q];
        // σ = J⁻¹ P Fᵀ = μ J^(−5/3) (F Fᵀ − I₁/3 I) + p̃ I
        const dealii::Tensor<2, dim> b = F * dealii::transpose(F);
        stress[q] =
          mu * std::pow(J, -5. / 3.) *
            (dealii::symmetrize(b) - state.first_invariant[q] / 3. *
                                       dealii::unit_symmetric_tensor<dim>()) +
          state.pressure[q] * dealii::unit_symmetric_tensor<dim>();
      }
    return stress;
  }


  template <int dim>
  std::vector<double>
  NearlyIncompressibleNeoHookeanAssembler<dim>::out_of_plane_cauchy_stress(
    const dealii::FEValues<dim> &fe_values,
    const std::vector<double>   &cell_displacement) const
  {
    const CellState     state = cell_state(fe_values, cell_displacement);
    std::vector<double> stress(fe_values.n_quadrature_points);
    for (unsigned int q = 0; q < stress.size(); ++q)
      {
        const double J = state.volume_ratio[q];
        // b_zz = 1 in plane strain; in 3D the 33 component of b.
        double b_zz = 1.;
        if (dim == 3)
          {
            const dealii::Tensor<2, dim> &F = state.deformation_gradient[q];
            b_zz                            = 0.;
            for (unsigned int k = 0; k < dim; ++k)
              b_zz += F[dim - 1][k] * F[dim - 1][k];
          }
        stress[q] =
          mu * std::pow(J, -5. / 3.) * (b_zz - state.first_invariant[q] / 3.) +
          state.pressure[q];
      }
    return stress;
  }


  template <int dim>
  double
  NearlyIncompressibleNeoHookeanAssembler<dim>::strain_energy(
    const dealii::FEValues<dim> &fe_values,
    const std::vector<double>   &cell_displacement) const
  {
    const CellState state  = cell_state(fe_values, cell_displacement);
    double          energy = 0.;
    for (unsigned int q = 0; q < fe_values.n_quadrature_points; ++q)
      energy += fe_values.JxW(q) *
                (0.5 * mu *
                   (std::pow(state.volume_ratio[q], -2. / 3.) *
                      state.first_invariant[q] -
                    3.) +
                 volumetric_energy(kappa, state.projected_volume_change[q]));
    return energy;
  }


  template <int dim>
  std::vector<double>
  NearlyIncompressibleNeoHookeanAssembler<dim>::pressure(
    const dealii::FEValues<dim> &fe_values,
    const std::vector<double>   &cell_displacement) const
  {
    return cell_state(fe_values, cell_displacement).pressure;
  }


  template class NearlyIncompressibleNeoHookeanAssembler<2>;
  template class NearlyIncompressibleNeoHookeanAssembler<3>;
} // namespace fsci::solid
