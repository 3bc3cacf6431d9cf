#include "solid_dealii/linear_solver.h"

#include <Epetra_MultiVector.h>
#include <Teuchos_ParameterList.hpp>
#include <cmath>
#include <deal.II/base/quadrature.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <memory>

namespace fsci::solid
{
  using namespace dealii;

  template <int dim>
  NearNullSpace
  rigid_body_modes(const DoFHandler<dim> &dof_handler)
  {
    const FiniteElement<dim> &fe          = dof_handler.get_fe();
    const IndexSet           &owned       = dof_handler.locally_owned_dofs();
    const unsigned int        n_rotations = dim * (dim - 1) / 2;
    NearNullSpace             space;
    space.equations_per_node = dim;
    space.modes.assign(dim + n_rotations,
                       std::vector<double>(owned.n_elements(), 0.));

    // The support points of a cell's degrees of freedom are the quadrature
    // points of a "quadrature" at the unit support points.
    FEValues<dim>                        fe_values(fe,
                            Quadrature<dim>(fe.get_unit_support_points()),
                            update_quadrature_points);
    std::vector<types::global_dof_index> dof_indices(fe.n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          cell->get_dof_indices(dof_indices);
          for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
            {
              if (!owned.is_element(dof_indices[i]))
                continue;
              const unsigned int row = owned.index_within_set(dof_indices[i]);
              const unsigned int component =
                fe.system_to_component_index(i).first;
              const Point<dim> &x         = fe_values.quadrature_point(i);
              space.modes[component][row] = 1.;
              // Rotation about axis a: ω_a × x, with the components
              // (2D: about z) (−y, x); (3D: about x, y, z) (0, −z, y),
              // (z, 0, −x), (−y, x, 0).
              if (dim == 2)
                space.modes[2][row] = component == 0 ? -x[1] : x[0];
              else
                for (unsigned int axis = 0; axis < n_rotations; ++axis)
                  {
                    const unsigned int next  = (axis + 1) % 3;
                    const unsigned int after = (axis + 2) % 3;
                    double             value = 0.;
                    if (component == next)
                      value = -x[after];
                    else if (component == after)
                      value = x[next];
                    space.modes[dim + axis][row] = value;
                  }
            }
        }
    return space;
  }


  namespace
  {
    unsigned int
    solve_with_amg(const TrilinosWrappers::SparseMatrix &matrix,
                   TrilinosWrappers::MPI::Vector        &solution,
                   const TrilinosWrappers::MPI::Vector  &rhs,
                   const AffineConstraints<double>      &constraints,
                   const LinearSolverParameters         &settings,
                   const bool                            higher_order_elements,
                   const NearNullSpace                  &near_null_space,
                   const bool                            symmetric)
    {
      TrilinosWrappers::PreconditionAMG::AdditionalData amg_data;
      amg_data.elliptic              = true;
      amg_data.higher_order_elements = higher_order_elements;
      amg_data.smoother_sweeps       = 2;
      amg_data.aggregation_threshold = settings.aggregation_threshold;
      Teuchos::ParameterList              parameter_list;
      std::unique_ptr<Epetra_MultiVector> default_modes;
      amg_data.set_parameters(parameter_list, default_modes, matrix);

      // deal.II 9.4's AdditionalData takes only 0/1 modes (translations);
      // rotations need ML's pre-computed null space, which must outlive
      // initialize().
      std::unique_ptr<Epetra_MultiVector> modes;
      if (!near_null_space.modes.empty())
        {
          const Epetra_Map &rows = matrix.trilinos_matrix().RowMap();
          modes =
            std::make_unique<Epetra_MultiVector>(rows,
                                                 near_null_space.modes.size());
          for (unsigned int m = 0; m < near_null_space.modes.size(); ++m)
            {
              AssertDimension(near_null_space.modes[m].size(),
                              static_cast<std::size_t>(rows.NumMyElements()));
              for (int row = 0; row < rows.NumMyElements(); ++row)
                (*modes)[m][row] = near_null_space.modes[m][row];
            }
          parameter_list.set("null space: type", "pre-computed");
          parameter_list.set("null space: dimension", modes->NumVectors());
          parameter_list.set("null space: vectors", modes->Values());
          parameter_list.set("PDE equations",
                             static_cast<int>(
                               near_null_space.equations_per_node));
        }
      TrilinosWrappers::PreconditionAMG preconditioner;
      preconditioner.initialize(matrix, parameter_list);

      SolverControl control(settings.maximum_iterations,
                            settings.relative_tolerance * rhs.l2_norm());
      constraints.set_zero(solution);
      if (symmetric)
        SolverCG<TrilinosWrappers::MPI::Vector>(control).solve(matrix,
                                                               solution,
                                                               rhs,
                                                               preconditioner);
      else
        SolverGMRES<TrilinosWrappers::MPI::Vector>(control).solve(
          matrix, solution, rhs, preconditioner);
      return control.last_step();
    }


    void
    solve_direct(const TrilinosWrappers::SparseMatrix &matrix,
                 TrilinosWrappers::MPI::Vector        &solution,
                 const TrilinosWrappers::MPI::Vector  &rhs)
    {
      // KLU is the one Amesos solver every Trilinos has (Debian's has no
      // MUMPS or SuperLU_DIST); Amesos gathers the rows of all ranks.
      SolverControl                  control(1, 0.);
      TrilinosWrappers::SolverDirect direct(
        control,
        TrilinosWrappers::SolverDirect::AdditionalData(false, "Amesos_Klu"));
      direct.solve(matrix, solution, rhs);
      // A numerically singular matrix can factorize into inf/NaN without
      // an Amesos error; report it like a failed iterative solve.
      const double norm = solution.l2_norm();
      if (!std::isfinite(norm))
        throw SolverControl::NoConvergence(0, norm);
    }
  } // namespace


  unsigned int
  linear_solve(const TrilinosWrappers::SparseMatrix &matrix,
               TrilinosWrappers::MPI::Vector        &solution,
               const TrilinosWrappers::MPI::Vector  &rhs,
               const AffineConstraints<double>      &constraints,
               const LinearSolverParameters         &settings,
               const bool                            higher_order_elements,
               const NearNullSpace                  &near_null_space,
               const bool                            symmetric)
  {
    unsigned int iterations = 0;
    if (rhs.l2_norm() == 0.)
      // Nothing loads the system: x = 0 on the free degrees of freedom
      // exactly, and a relative tolerance of a zero norm would never be met.
      solution = 0.;
    else if (settings.type == "direct")
      solve_direct(matrix, solution, rhs);
    else
      iterations = solve_with_amg(matrix,
                                  solution,
                                  rhs,
                                  constraints,
                                  settings,
                                  higher_order_elements,
                                  near_null_space,
                                  symmetric);
    constraints.distribute(solution);
    return iterations;
  }


  template NearNullSpace
  rigid_body_modes(const DoFHandler<2> &);
  template NearNullSpace
  rigid_body_modes(const DoFHandler<3> &);
} // namespace fsci::solid
