#include "solid_dealii/solid_coupling.h"

#include "solid_dealii/elasticity_solver.h"
#include "solid_dealii/field_writer.h"
#include "solid_dealii/heat_solver.h"
#include "solid_dealii/input_error.h"
#include "solid_dealii/nonlinear_elasticity_solver.h"
#include "solid_dealii/parameters.h"
#include "solid_dealii/point_probes.h"
#include "solid_dealii/solid_model.h"

#include <array>
#include <deal.II/dofs/dof_tools.h>
#include <stdexcept>

namespace fsci::solid
{
  using namespace dealii;

  class SolidCoupling::Implementation
  {
  public:
    virtual ~Implementation() = default;

    virtual unsigned int
    dimension() const = 0;

    virtual std::size_t
    n_local_nodes() const = 0;

    virtual const std::vector<double> &
    reference_positions() const = 0;

    virtual double
    time() const = 0;

    virtual double
    time_step() const = 0;

    virtual NodalState
    iterate(const std::vector<double> &nodal_forces,
            const std::vector<double> &nodal_heat) = 0;

    virtual void
    accept_time_step() = 0;
  };


  namespace
  {
    template <int dim>
    class CoupledSolid : public SolidCoupling::Implementation
    {
    public:
      using VectorType = typename ElasticitySolver<dim>::VectorType;

      CoupledSolid(std::unique_ptr<SolidParameters> parameters,
                   MPI_Comm                         communicator)
          : parameters(std::move(parameters))
          , model(*this->parameters, communicator)
          , heat(model)
          , elasticity_solver(create_elasticity_solver(model))
          , elasticity(*elasticity_solver)
          , writer(model)
          , probes(model)
      {
        if (this->parameters->mesh.polynomial_degree != 1)
          throw InputError("parameter file '" + this->parameters->file_name +
                           "', entry 'Mesh/Polynomial degree': the coupling "
                           "exchanges vertex values and needs degree 1");
        if (!(this->parameters->time.time_step > 0.))
          throw InputError("parameter file '" + this->parameters->file_name +
                           "', entry 'Time/Time step': must be > 0");
        heat.setup();
        elasticity.setup(heat.dof_handler(), heat.temperature());
        number_nodes();

        model.set_time(0.);
        elasticity.solve();
        step_start      = elasticity.state();
        step_start_heat = heat.locally_owned_temperature();
        external_forces =
          VectorType(elasticity.locally_owned_dofs(), model.communicator);
        external_heat =
          VectorType(heat.locally_owned_dofs(), model.communicator);
        write_output();
      }

      unsigned int
      dimension() const override
      {
        return dim;
      }

      std::size_t
      n_local_nodes() const override
      {
        return temperature_dofs.size();
      }

      const std::vector<double> &
      reference_positions() const override
      {
        return positions;
      }

      double
      time() const override
      {
        return accepted_time;
      }

      double
      time_step() const override
      {
        return parameters->time.time_step;
      }

      NodalState
      iterate(const std::vector<double> &nodal_forces,
              const std::vector<double> &nodal_heat) override
      {
        if (nodal_forces.size() != dim * n_local_nodes() ||
            nodal_heat.size() != n_local_nodes())
          throw std::invalid_argument(
            "SolidCoupling::iterate: expected " +
            std::to_string(dim * n_local_nodes()) + " force and " +
            std::to_string(n_local_nodes()) + " heat values, got " +
            std::to_string(nodal_forces.size()) + " and " +
            std::to_string(nodal_heat.size()));

        elasticity.restore_state(step_start);
        heat.restore_temperature(step_start_heat);
        for (std::size_t node = 0; node < n_local_nodes(); ++node)
          {
            for (unsigned int d = 0; d < dim; ++d)
              external_forces(displacement_dofs[node][d]) =
                nodal_forces[dim * node + d];
            external_heat(temperature_dofs[node]) = nodal_heat[node];
          }
        external_forces.compress(VectorOperation::insert);
        external_heat.compress(VectorOperation::insert);
        elasticity.set_external_nodal_forces(external_forces);
        heat.set_external_heat(external_heat);

        const double new_time = accepted_time + time_step();
        model.set_time(new_time);
        if (parameters->heat.enabled)
          heat.advance(accepted_time, new_time);
        if (parameters->time.scheme == "newmark")
          elasticity.advance_newmark(time_step());
        else
          {
            elasticity.solve();
            // The difference quotient, as ThermoElasticProblem reports it.
            VectorType velocity = elasticity.locally_owned_displacement();
            velocity -= step_start.displacement;
            velocity /= time_step();
            quasi_static_velocity = velocity;
          }

        const VectorType &displacement =
          elasticity.locally_owned_displacement();
        const VectorType &velocity    = parameters->time.scheme == "newmark" ?
                                          elasticity.state().velocity :
                                          quasi_static_velocity;
        const VectorType &temperature = heat.locally_owned_temperature();
        NodalState        state;
        state.positions.resize(dim * n_local_nodes());
        state.velocities.resize(dim * n_local_nodes());
        state.temperatures.resize(n_local_nodes());
        for (std::size_t node = 0; node < n_local_nodes(); ++node)
          {
            for (unsigned int d = 0; d < dim; ++d)
              {
                const auto index = displacement_dofs[node][d];
                state.positions[dim * node + d] =
                  positions[dim * node + d] + displacement(index);
                state.velocities[dim * node + d] = velocity(index);
              }
            state.temperatures[node] = temperature(temperature_dofs[node]);
          }
        iterated = true;
        return state;
      }

      void
      accept_time_step() override
      {
        if (!iterated)
          throw std::logic_error(
            "SolidCoupling::accept_time_step: no iterate() since the last "
            "accepted step");
        accepted_time += time_step();
        ++step;
        step_start      = elasticity.state();
        step_start_heat = heat.locally_owned_temperature();
        iterated        = false;
        write_output();
      }

    private:
      /**
       * The local nodes: vertices whose degrees of freedom this rank owns
       * (both DoFHandlers give a vertex to the same rank), in the order of
       * first appearance over the locally owned cells.
       */
      void
      number_nodes()
      {
        std::vector<bool> seen(model.triangulation.n_vertices(), false);
        for (const auto &cell :
             elasticity.dof_handler().active_cell_iterators())
          if (cell->is_locally_owned())
            for (const unsigned int v : cell->vertex_indices())
              {
                const auto first_dof = cell->vertex_dof_index(v, 0);
                if (seen[cell->vertex_index(v)] ||
                    !elasticity.locally_owned_dofs().is_element(first_dof))
                  continue;
                seen[cell->vertex_index(v)] = true;
                std::array<types::global_dof_index, dim> dofs;
                for (unsigned int d = 0; d < dim; ++d)
                  dofs[d] = cell->vertex_dof_index(v, d);
                displacement_dofs.push_back(dofs);
                const typename DoFHandler<dim>::active_cell_iterator
                  temperature_cell(&model.triangulation,
                                   cell->level(),
                                   cell->index(),
                                   &heat.dof_handler());
                temperature_dofs.push_back(
                  temperature_cell->vertex_dof_index(v, 0));
                for (unsigned int d = 0; d < dim; ++d)
                  positions.push_back(cell->vertex(v)[d]);
              }
      }

      void
      write_output()
      {
        const unsigned int interval     = parameters->output.interval;
        const bool         write_fields = interval > 0 && step % interval == 0;
        if (!write_fields && probes.empty())
          return;
        IndexSet relevant_dofs;
        DoFTools::extract_locally_relevant_dofs(elasticity.dof_handler(),
                                                relevant_dofs);
        VectorType velocity(elasticity.locally_owned_dofs(),
                            relevant_dofs,
                            model.communicator);
        if (parameters->time.scheme == "newmark" || step == 0)
          velocity = elasticity.velocity();
        else
          velocity = quasi_static_velocity;
        probes.record(accepted_time, elasticity, velocity, heat);
        if (write_fields)
          writer.write(step, accepted_time, elasticity, velocity, heat);
      }

      std::unique_ptr<SolidParameters>       parameters;
      SolidModel<dim>                        model;
      HeatSolver<dim>                        heat;
      std::unique_ptr<ElasticitySolver<dim>> elasticity_solver;
      ElasticitySolver<dim>                 &elasticity;
      FieldWriter<dim>                       writer;
      PointProbes<dim>                       probes;

      std::vector<std::array<types::global_dof_index, dim>> displacement_dofs;
      std::vector<types::global_dof_index>                  temperature_dofs;
      std::vector<double>                                   positions;

      typename ElasticitySolver<dim>::State step_start;
      VectorType                            step_start_heat;
      VectorType                            external_forces;
      VectorType                            external_heat;
      VectorType                            quasi_static_velocity;
      double                                accepted_time = 0.;
      unsigned int                          step          = 0;
      bool                                  iterated      = false;
    };
  } // namespace


  SolidCoupling::SolidCoupling(const std::string &parameter_file,
                               MPI_Comm           communicator)
  {
    auto parameters = read_parameters(parameter_file);
    if (parameters->mesh.dimension == 2)
      implementation =
        std::make_unique<CoupledSolid<2>>(std::move(parameters), communicator);
    else
      implementation =
        std::make_unique<CoupledSolid<3>>(std::move(parameters), communicator);
  }

  SolidCoupling::~SolidCoupling() = default;

  unsigned int
  SolidCoupling::dimension() const
  {
    return implementation->dimension();
  }

  std::size_t
  SolidCoupling::n_local_nodes() const
  {
    return implementation->n_local_nodes();
  }

  const std::vector<double> &
  SolidCoupling::reference_positions() const
  {
    return implementation->reference_positions();
  }

  double
  SolidCoupling::time() const
  {
    return implementation->time();
  }

  double
  SolidCoupling::time_step() const
  {
    return implementation->time_step();
  }

  NodalState
  SolidCoupling::iterate(const std::vector<double> &nodal_forces,
                         const std::vector<double> &nodal_heat)
  {
    return implementation->iterate(nodal_forces, nodal_heat);
  }

  void
  SolidCoupling::accept_time_step()
  {
    implementation->accept_time_step();
  }
} // namespace fsci::solid
