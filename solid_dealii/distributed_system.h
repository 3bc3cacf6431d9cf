#ifndef FSCI_SOLID_DISTRIBUTED_SYSTEM_H
#define FSCI_SOLID_DISTRIBUTED_SYSTEM_H

#include <deal.II/base/index_set.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <mpi.h>

namespace fsci::solid
{
  /**
   * Distribute the degrees of freedom of `fe` on `dof_handler`, return the
   * locally owned and relevant ones in `owned_dofs` and `relevant_dofs`, and
   * size `system_matrix` for them on `communicator`. The elasticity and heat
   * solvers set up their systems this way. The sparsity pattern is built
   * without constraints: the Dirichlet values may change in time, the
   * couplings do not.
   */
  template <int dim>
  void
  distribute_dofs_and_matrix(
    dealii::DoFHandler<dim>                &dof_handler,
    const dealii::FiniteElement<dim>       &fe,
    const MPI_Comm                          communicator,
    dealii::IndexSet                       &owned_dofs,
    dealii::IndexSet                       &relevant_dofs,
    dealii::TrilinosWrappers::SparseMatrix &system_matrix)
  {
    dof_handler.distribute_dofs(fe);
    owned_dofs = dof_handler.locally_owned_dofs();
    dealii::DoFTools::extract_locally_relevant_dofs(dof_handler, relevant_dofs);

    dealii::DynamicSparsityPattern sparsity(relevant_dofs);
    dealii::DoFTools::make_sparsity_pattern(dof_handler, sparsity);
    dealii::SparsityTools::distribute_sparsity_pattern(sparsity,
                                                       owned_dofs,
                                                       communicator,
                                                       relevant_dofs);
    system_matrix.reinit(owned_dofs, owned_dofs, sparsity, communicator);
  }
} // namespace fsci::solid

#endif
