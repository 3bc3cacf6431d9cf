#include "solid_dealii/heat_solver.h"

#include "solid_dealii/distributed_system.h"
#include "solid_dealii/linear_solver.h"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/numerics/vector_tools.h>

namespace fsci::solid
{
  using namespace dealii;

  template <int dim>
  HeatSolver<dim>::HeatSolver(const SolidModel<dim> &model)
      : model(model)
      , fe(model.parameters.mesh.polynomial_degree)
      , temperature_dof_handler(model.triangulation)
  {
  }


  template <int dim>
  void
  HeatSolver<dim>::setup()
  {
    distribute_dofs_and_matrix(temperature_dof_handler,
                               fe,
                               model.communicator,
                               owned_dofs,
                               relevant_dofs,
                               system_matrix);
    system_rhs.reinit(owned_dofs, model.communicator);
    external_heat.reinit(owned_dofs, model.communicator);
    owned_temperature.reinit(owned_dofs, model.communicator);
    ghosted_temperature.reinit(owned_dofs, relevant_dofs, model.communicator);

    VectorTools::interpolate(temperature_dof_handler,
                             *model.initial_temperature,
                             owned_temperature);
    constraints.clear();
    constraints.reinit(relevant_dofs);
    DoFTools::make_hanging_node_constraints(temperature_dof_handler,
                                            constraints);
    constraints.close();
    constraints.distribute(owned_temperature);
    ghosted_temperature = owned_temperature;
  }


  template <int dim>
  void
  HeatSolver<dim>::restore_temperature(const VectorType &temperature)
  {
    owned_temperature   = temperature;
    ghosted_temperature = owned_temperature;
  }


  template <int dim>
  void
  HeatSolver<dim>::set_external_heat(const VectorType &heat)
  {
    external_heat = heat;
  }


  template <int dim>
  void
  HeatSolver<dim>::make_constraints()
  {
    constraints.clear();
    constraints.reinit(relevant_dofs);
    DoFTools::make_hanging_node_constraints(temperature_dof_handler,
                                            constraints);
    for (const Boundary<dim> &boundary : model.boundaries())
      if (boundary.thermal == ThermalCondition::temperature)
        VectorTools::interpolate_boundary_values(temperature_dof_handler,
                                                 boundary.id,
                                                 *boundary.temperature,
                                                 constraints);
    constraints.close();
  }


  template <int dim>
  void
  HeatSolver<dim>::assemble(const double old_time, const double new_time)
  {
    const bool   transient = model.parameters.heat.transient;
    const double theta     = model.parameters.heat.theta;
    const double time_step = new_time - old_time;

    system_matrix = 0.;
    system_rhs    = 0.;

    const QGauss<dim>     quadrature(fe.degree + 1);
    const QGauss<dim - 1> face_quadrature(fe.degree + 1);
    FEValues<dim>         fe_values(fe,
                            quadrature,
                            update_values | update_gradients |
                              update_quadrature_points | update_JxW_values);
    FEFaceValues<dim>     face_values(fe,
                                  face_quadrature,
                                  update_values | update_quadrature_points |
                                    update_JxW_values);

    const unsigned int  dofs_per_cell = fe.n_dofs_per_cell();
    const unsigned int  n_q_points    = quadrature.size();
    FullMatrix<double>  mass(dofs_per_cell, dofs_per_cell);
    FullMatrix<double>  stiffness(dofs_per_cell, dofs_per_cell);
    FullMatrix<double>  cell_matrix(dofs_per_cell, dofs_per_cell);
    Vector<double>      old_load(dofs_per_cell);
    Vector<double>      new_load(dofs_per_cell);
    Vector<double>      old_values(dofs_per_cell);
    Vector<double>      cell_rhs(dofs_per_cell);
    Vector<double>      product(dofs_per_cell);
    std::vector<double> old_source(n_q_points);
    std::vector<double> new_source(n_q_points);
    std::vector<double> old_flux(face_quadrature.size());
    std::vector<double> new_flux(face_quadrature.size());
    std::vector<types::global_dof_index> dof_indices(dofs_per_cell);

    for (const auto &cell : temperature_dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const Body<dim> &body = model.body(cell->material_id());
          const double     heat_capacity =
            body.density * body.specific_heat_capacity;
          fe_values.reinit(cell);
          model.heat_source->set_time(old_time);
          model.heat_source->value_list(fe_values.get_quadrature_points(),
                                        old_source);
          model.heat_source->set_time(new_time);
          model.heat_source->value_list(fe_values.get_quadrature_points(),
                                        new_source);

          mass      = 0.;
          stiffness = 0.;
          old_load  = 0.;
          new_load  = 0.;
          for (unsigned int q = 0; q < n_q_points; ++q)
            {
              const double JxW = fe_values.JxW(q);
              for (unsigned int i = 0; i < dofs_per_cell; ++i)
                {
                  const double phi_i = fe_values.shape_value(i, q);
                  for (unsigned int j = 0; j < dofs_per_cell; ++j)
                    {
                      mass(i, j) += heat_capacity * phi_i *
                                    fe_values.shape_value(j, q) * JxW;
                      stiffness(i, j) += body.thermal_conductivity *
                                         (fe_values.shape_grad(i, q) *
                                          fe_values.shape_grad(j, q)) *
                                         JxW;
                    }
                  old_load(i) += body.density * old_source[q] * phi_i * JxW;
                  new_load(i) += body.density * new_source[q] * phi_i * JxW;
                }
            }

          for (const unsigned int face : cell->face_indices())
            if (cell->face(face)->at_boundary())
              for (const Boundary<dim> &boundary : model.boundaries())
                if (boundary.id == cell->face(face)->boundary_id() &&
                    boundary.thermal == ThermalCondition::heat_flux)
                  {
                    face_values.reinit(cell, face);
                    boundary.heat_flux->set_time(old_time);
                    boundary.heat_flux->value_list(
                      face_values.get_quadrature_points(), old_flux);
                    boundary.heat_flux->set_time(new_time);
                    boundary.heat_flux->value_list(
                      face_values.get_quadrature_points(), new_flux);
                    for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                      for (unsigned int i = 0; i < dofs_per_cell; ++i)
                        {
                          const double phi_JxW =
                            face_values.shape_value(i, q) * face_values.JxW(q);
                          old_load(i) += old_flux[q] * phi_JxW;
                          new_load(i) += new_flux[q] * phi_JxW;
                        }
                  }

          if (transient)
            {
              cell->get_dof_values(ghosted_temperature, old_values);
              cell_matrix = mass;
              cell_matrix.add(theta * time_step, stiffness);
              mass.vmult(cell_rhs, old_values);
              stiffness.vmult(product, old_values);
              cell_rhs.add(-(1. - theta) * time_step,
                           product,
                           theta * time_step,
                           new_load);
              cell_rhs.add((1. - theta) * time_step, old_load);
            }
          else
            {
              cell_matrix = stiffness;
              cell_rhs    = new_load;
            }

          cell->get_dof_indices(dof_indices);
          constraints.distribute_local_to_global(
            cell_matrix, cell_rhs, dof_indices, system_matrix, system_rhs);
        }

    // External heat (W per degree of freedom) is a load like F at the new
    // time; it goes through the constraints like any load.
    const double                         weight = transient ? time_step : 1.;
    Vector<double>                       nodal_heat(1);
    std::vector<types::global_dof_index> nodal_index(1);
    for (const types::global_dof_index index : owned_dofs)
      if (external_heat(index) != 0.)
        {
          nodal_heat(0)  = weight * external_heat(index);
          nodal_index[0] = index;
          constraints.distribute_local_to_global(nodal_heat,
                                                 nodal_index,
                                                 system_rhs);
        }

    system_matrix.compress(VectorOperation::add);
    system_rhs.compress(VectorOperation::add);
  }


  template <int dim>
  void
  HeatSolver<dim>::solve()
  {
    // ML's default near null space, the constants, is the heat operator's.
    iterations          = linear_solve(system_matrix,
                              owned_temperature,
                              system_rhs,
                              constraints,
                              model.parameters.linear_solver,
                              fe.degree > 1,
                              NearNullSpace());
    ghosted_temperature = owned_temperature;
  }


  template <int dim>
  void
  HeatSolver<dim>::advance(const double old_time, const double new_time)
  {
    for (const Boundary<dim> &boundary : model.boundaries())
      boundary.temperature->set_time(new_time);
    make_constraints();
    assemble(old_time, new_time);
    solve();
  }


  template <int dim>
  double
  HeatSolver<dim>::l2_error(const Function<dim> &exact_temperature) const
  {
    Vector<float>     cell_errors(model.triangulation.n_active_cells());
    const QGauss<dim> quadrature(fe.degree + 2);
    VectorTools::integrate_difference(temperature_dof_handler,
                                      ghosted_temperature,
                                      exact_temperature,
                                      cell_errors,
                                      quadrature,
                                      VectorTools::L2_norm);
    return VectorTools::compute_global_error(model.triangulation,
                                             cell_errors,
                                             VectorTools::L2_norm);
  }


  template class HeatSolver<2>;
  template class HeatSolver<3>;
} // namespace fsci::solid
