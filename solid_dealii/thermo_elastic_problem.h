#ifndef FSCI_SOLID_THERMO_ELASTIC_PROBLEM_H
#define FSCI_SOLID_THERMO_ELASTIC_PROBLEM_H

#include "solid_dealii/elasticity_solver.h"
#include "solid_dealii/field_writer.h"
#include "solid_dealii/heat_solver.h"
#include "solid_dealii/point_probes.h"
#include "solid_dealii/solid_model.h"

#include <deal.II/base/conditional_ostream.h>

namespace fsci::solid
{
  /**
   * One run of the solid: heat and thermo-elasticity (quasi-static or
   * Newmark), staggered (one-way: the temperature of the new time enters
   * the thermal strain of the same step). The equilibrium at t = 0 is step 0;
   * then steps of Time/Time step up to Time/End time.
   */
  template <int dim>
  class ThermoElasticProblem
  {
  public:
    ThermoElasticProblem(const SolidParameters &parameters,
                         MPI_Comm               communicator);

    void
    run();

    const ElasticitySolver<dim> &
    elasticity() const
    {
      return elasticity_solver;
    }

    const HeatSolver<dim> &
    heat() const
    {
      return heat_solver;
    }

    const SolidModel<dim> &
    model() const
    {
      return solid_model;
    }

    const PointProbes<dim> &
    point_probes() const
    {
      return probes;
    }

  private:
    void
    write_output(const unsigned int step);

    SolidModel<dim>            solid_model;
    HeatSolver<dim>            heat_solver;
    ElasticitySolver<dim>      elasticity_solver;
    FieldWriter<dim>           writer;
    PointProbes<dim>           probes;
    dealii::ConditionalOStream pcout;
    /** Newmark's vⁿ⁺¹, or (uⁿ⁺¹ − uⁿ) / Δt when quasi-static; ghosted. */
    typename ElasticitySolver<dim>::VectorType velocity;
  };
} // namespace fsci::solid

#endif
