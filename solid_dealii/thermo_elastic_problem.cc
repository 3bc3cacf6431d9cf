#include "solid_dealii/thermo_elastic_problem.h"

#include <cmath>
#include <deal.II/base/utilities.h>
#include <deal.II/dofs/dof_tools.h>

namespace fsci::solid
{
  using namespace dealii;

  template <int dim>
  ThermoElasticProblem<dim>::ThermoElasticProblem(
    const SolidParameters &parameters,
    MPI_Comm               communicator)
      : solid_model(parameters, communicator)
      , heat_solver(solid_model)
      , elasticity_solver(solid_model)
      , writer(solid_model)
      , probes(solid_model)
      , pcout(std::cout, Utilities::MPI::this_mpi_process(communicator) == 0)
  {
  }


  template <int dim>
  void
  ThermoElasticProblem<dim>::write_output(const unsigned int step)
  {
    probes.record(solid_model.time(), elasticity_solver, velocity, heat_solver);
    const unsigned int interval = solid_model.parameters.output.interval;
    if (interval > 0 && step % interval == 0)
      writer.write(
        step, solid_model.time(), elasticity_solver, velocity, heat_solver);
  }


  template <int dim>
  void
  ThermoElasticProblem<dim>::run()
  {
    const SolidParameters &parameters = solid_model.parameters;
    heat_solver.setup();
    elasticity_solver.setup(heat_solver.dof_handler(),
                            heat_solver.temperature());
    pcout << "fsci-solid " << dim
          << "D: " << solid_model.triangulation.n_global_active_cells()
          << " cells, " << elasticity_solver.dof_handler().n_dofs()
          << " displacement and " << heat_solver.dof_handler().n_dofs()
          << " temperature unknowns" << std::endl;

    using VectorType            = typename ElasticitySolver<dim>::VectorType;
    const MPI_Comm communicator = solid_model.communicator;
    IndexSet       relevant_dofs;
    DoFTools::extract_locally_relevant_dofs(elasticity_solver.dof_handler(),
                                            relevant_dofs);
    velocity.reinit(elasticity_solver.locally_owned_dofs(),
                    relevant_dofs,
                    communicator);

    solid_model.set_time(0.);
    elasticity_solver.solve();
    pcout << "step 0, t = 0: elasticity "
          << elasticity_solver.last_iteration_count() << " CG iterations"
          << std::endl;
    write_output(0);

    const bool   dynamic   = parameters.time.scheme == "newmark";
    const double end_time  = parameters.time.end_time;
    const double time_step = parameters.time.time_step;
    VectorType   previous_displacement(
      elasticity_solver.locally_owned_displacement());
    VectorType   owned_velocity(elasticity_solver.locally_owned_dofs(),
                              communicator);
    double       time = 0.;
    unsigned int step = 0;
    // The last step is shortened to end exactly at the end time; 1e-12 Δt
    // absorbs the round-off of summing the steps.
    while (time < end_time - 1e-12 * time_step)
      {
        const double old_time = time;
        time                  = std::min(time + time_step, end_time);
        ++step;
        solid_model.set_time(time);
        if (parameters.heat.enabled)
          heat_solver.advance(old_time, time);
        if (dynamic)
          {
            elasticity_solver.advance_newmark(time - old_time);
            velocity = elasticity_solver.velocity();
          }
        else
          {
            // Quasi-static: the velocity the coupler and the output see is
            // the difference quotient of the equilibria.
            elasticity_solver.solve();
            owned_velocity = elasticity_solver.locally_owned_displacement();
            owned_velocity -= previous_displacement;
            owned_velocity /= (time - old_time);
            velocity = owned_velocity;
            previous_displacement =
              elasticity_solver.locally_owned_displacement();
          }

        pcout << "step " << step << ", t = " << time << ": ";
        if (parameters.heat.enabled)
          pcout << "heat " << heat_solver.last_iteration_count() << ", ";
        pcout << "elasticity " << elasticity_solver.last_iteration_count()
              << " CG iterations" << std::endl;
        write_output(step);
      }
  }


  template class ThermoElasticProblem<2>;
  template class ThermoElasticProblem<3>;
} // namespace fsci::solid
