#ifndef FSCI_SOLID_SOLUTION_ERRORS_H
#define FSCI_SOLID_SOLUTION_ERRORS_H

#include "solid_dealii/run_summary.h"

#include <deal.II/base/parameter_acceptor.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>
#include <memory>
#include <string>
#include <vector>

namespace fsci::solid
{
  /**
   * The exact solution of a verification run (a manufactured solution, an
   * analytic benchmark), muparser expressions in x, y (, z) and t: the
   * displacement with one component per space dimension separated by ';',
   * the temperature a scalar. Empty: no error of that field is computed.
   */
  class VerificationParameters : public dealii::ParameterAcceptor
  {
  public:
    VerificationParameters();

    std::string exact_displacement;
    std::string exact_temperature;
  };


  /**
   * L2 and H1-seminorm errors of the computed displacement and temperature
   * against the exact solution of VerificationParameters at the end of a
   * run, for the study that measures convergence orders. The expressions are
   * parsed in the constructor, so that a bad one stops the run before any
   * assembly with an InputError naming the entry.
   */
  template <int dim>
  class SolutionErrors
  {
  public:
    SolutionErrors(const VerificationParameters &parameters,
                   const std::string            &file_name);

    /**
     * Integrate the errors at `time` (a collective call) and set the values
     * displacement_L2_error, displacement_H1_seminorm_error,
     * temperature_L2_error and temperature_H1_seminorm_error of the fields
     * that have an exact solution. The vectors have ghost entries. Only the
     * first dim components of the displacement element are compared, so an
     * element with a pressure field after the displacement works too.
     */
    void
    record(const double                                 time,
           const dealii::DoFHandler<dim>               &displacement_dofs,
           const dealii::TrilinosWrappers::MPI::Vector &displacement,
           const dealii::DoFHandler<dim>               &temperature_dofs,
           const dealii::TrilinosWrappers::MPI::Vector &temperature,
           RunSummary                                  &summary) const;

  private:
    /** What both fields share: parsed expression and its field's name. */
    struct ExactField
    {
      std::string              name;
      std::vector<std::string> components;
      unsigned int             n_compared_components;
    };

    void
    record_field(const ExactField                            &field,
                 const double                                 time,
                 const dealii::DoFHandler<dim>               &dofs,
                 const dealii::TrilinosWrappers::MPI::Vector &solution,
                 RunSummary                                  &summary) const;

    std::unique_ptr<ExactField> displacement;
    std::unique_ptr<ExactField> temperature;
  };
} // namespace fsci::solid

#endif
