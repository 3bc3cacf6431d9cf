#ifndef FSCI_SOLID_HEAT_SOLVER_H
#define FSCI_SOLID_HEAT_SOLVER_H

#include "solid_dealii/solid_model.h"

#include <deal.II/base/function.h>
#include <deal.II/base/index_set.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

namespace fsci::solid
{
  /**
   * Heat conduction ρ c ∂T/∂t − ∇·(k ∇T) = ρ q with prescribed temperature
   * or heat flux on boundaries, per body ρ, c and k. In time the θ scheme
   *   (M + θ Δt K) Tⁿ⁺¹ = (M − (1−θ) Δt K) Tⁿ + Δt (θ Fⁿ⁺¹ + (1−θ) Fⁿ)
   * with F the source and flux load (θ = 1/2: Crank–Nicolson), or the
   * steady equation K T = F. Assembled cell by cell every step, so the
   * Dirichlet values of the new time enter through the constraints.
   */
  template <int dim>
  class HeatSolver
  {
  public:
    using VectorType = dealii::TrilinosWrappers::MPI::Vector;

    explicit HeatSolver(const SolidModel<dim> &model);

    /** Distribute the degrees of freedom; T = the initial temperature. */
    void
    setup();

    /**
     * Advance from old_time to new_time (θ scheme), or solve the steady
     * equation at new_time when Heat/Transient is false. Leaves the model's
     * functions at new_time.
     */
    void
    advance(const double old_time, const double new_time);

    /**
     * Heat per degree of freedom in W (the coupler's transposed transfer),
     * added to the load until replaced. Zero after setup().
     */
    void
    set_external_heat(const VectorType &heat);

    const dealii::DoFHandler<dim> &
    dof_handler() const
    {
      return temperature_dof_handler;
    }

    const dealii::IndexSet &
    locally_owned_dofs() const
    {
      return owned_dofs;
    }

    /** Return to a temperature (owned entries), e.g. a step's start. */
    void
    restore_temperature(const VectorType &owned_temperature);

    /** The temperature on the locally owned degrees of freedom only. */
    const VectorType &
    locally_owned_temperature() const
    {
      return owned_temperature;
    }

    /** The temperature with ghost entries. */
    const VectorType &
    temperature() const
    {
      return ghosted_temperature;
    }

    unsigned int
    last_iteration_count() const
    {
      return iterations;
    }

    /** ‖T_h − exact‖ in L2 over the whole mesh (all ranks). */
    double
    l2_error(const dealii::Function<dim> &exact_temperature) const;

  private:
    /** The boundary temperatures of the model's current time. */
    void
    make_constraints();

    /**
     * Cell-wise θ-scheme (or steady) system: every cell reads Tⁿ and
     * evaluates the loads at both times.
     */
    void
    assemble(const double old_time, const double new_time);

    void
    solve();

    const SolidModel<dim>                 &model;
    dealii::FE_Q<dim>                      fe;
    dealii::DoFHandler<dim>                temperature_dof_handler;
    dealii::IndexSet                       owned_dofs;
    dealii::IndexSet                       relevant_dofs;
    dealii::AffineConstraints<double>      constraints;
    dealii::TrilinosWrappers::SparseMatrix system_matrix;
    VectorType                             system_rhs;
    VectorType                             external_heat;
    VectorType                             owned_temperature;
    VectorType                             ghosted_temperature;
    unsigned int                           iterations = 0;
  };
} // namespace fsci::solid

#endif
