#ifndef FSCI_SOLID_LINEAR_SOLVER_H
#define FSCI_SOLID_LINEAR_SOLVER_H

#include "solid_dealii/parameters.h"

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <vector>

namespace fsci::solid
{
  /**
   * The near null space of an operator, given to ML so that its coarse
   * spaces can represent the modes the operator hardly sees: for
   * elasticity the rigid-body translations and rotations, for heat the
   * constants. modes[m][i] is mode m at the i-th locally owned row.
   * `equations_per_node` is ML's "PDE equations" (the number of degrees of
   * freedom per support point that it aggregates together).
   */
  struct NearNullSpace
  {
    std::vector<std::vector<double>> modes;
    unsigned int                     equations_per_node = 1;
  };

  /**
   * The rigid-body modes of a vector-valued displacement field (an FESystem
   * of dim equal Lagrange components): dim translations and dim (dim − 1)/2
   * rotations about the origin of the coordinates, evaluated at the support
   * points (deal.II 9.4 has no DoFTools::extract_rigid_body_modes).
   */
  template <int dim>
  NearNullSpace
  rigid_body_modes(const dealii::DoFHandler<dim> &dof_handler);

  /**
   * Solve matrix x = rhs for the free degrees of freedom of `constraints`,
   * then distribute the constraints into x. A zero right-hand side gives
   * x = 0 (and the constrained values) without a solve. Returns the number
   * of iterations (0 for the direct solve).
   *
   * `settings.type` chooses the method:
   * - cg: CG (symmetric = true) or GMRES, preconditioned by Trilinos ML AMG
   *   (Chebyshev smoother, 2 sweeps, the aggregation threshold of the
   *   parameters, `near_null_space`), to the relative tolerance of
   *   `settings` times |rhs|, starting from the incoming x with the
   *   constrained entries set to zero; throws SolverControl::NoConvergence.
   * - direct: a sparse LU factorization, Trilinos Amesos KLU (built into
   *   every Trilinos; Amesos gathers a distributed matrix on rank 0, so it
   *   runs on any number of ranks but does not scale). It is there for the
   *   small problems on which CG + AMG fails: the tangent of the nearly
   *   incompressible neo-Hookean law at κ/μ ~ 5000 is so ill-conditioned
   *   that CG + ML reaches only |r| ~ 3e3 after 2000 iterations on Cook's
   *   membrane (Q2, 16 × 16, 2178 dofs). A non-finite solution (a
   *   numerically singular matrix) throws SolverControl::NoConvergence.
   *
   * This is the one linear solve of the solid: elasticity (linear and
   * Newton) and heat all call it.
   */
  unsigned int
  linear_solve(const dealii::TrilinosWrappers::SparseMatrix &matrix,
               dealii::TrilinosWrappers::MPI::Vector        &solution,
               const dealii::TrilinosWrappers::MPI::Vector  &rhs,
               const dealii::AffineConstraints<double>      &constraints,
               const LinearSolverParameters                 &settings,
               const bool           higher_order_elements,
               const NearNullSpace &near_null_space,
               const bool           symmetric = true);
} // namespace fsci::solid

#endif
