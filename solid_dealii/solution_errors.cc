#include "solid_dealii/solution_errors.h"

#include "solid_dealii/input_error.h"

#include <cmath>
#include <deal.II/base/exceptions.h>
#include <deal.II/base/function_parser.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/utilities.h>
#include <deal.II/fe/component_mask.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/vector_tools.h>
#include <limits>
#include <sstream>

namespace fsci::solid
{
  using namespace dealii;

  VerificationParameters::VerificationParameters()
      : ParameterAcceptor("Verification")
  {
    add_parameter("Exact displacement",
                  exact_displacement,
                  "The exact displacement, one muparser expression in x, y "
                  "(, z), t per component separated by ';': the L2 and "
                  "H1-seminorm errors at the end time go to the run summary "
                  "(displacement_L2_error, displacement_H1_seminorm_error). "
                  "Empty: not computed.");
    add_parameter("Exact temperature",
                  exact_temperature,
                  "The exact temperature, a muparser expression in x, y (, "
                  "z), t: temperature_L2_error and "
                  "temperature_H1_seminorm_error. Empty: not computed.");
  }


  namespace
  {
    std::string
    variables(const int dim)
    {
      return dim == 2 ? "x,y,t" : "x,y,z,t";
    }

    /**
     * The exact field as a function with n_components components, the
     * expressions followed by zeros for the components not compared. Its
     * gradient (for the H1 seminorm) is the fourth-order central difference
     * of step h: muparser has no symbolic derivatives.
     */
    template <int dim>
    std::unique_ptr<FunctionParser<dim>>
    make_exact_function(const std::vector<std::string> &components,
                        const unsigned int              n_components,
                        const double                    h)
    {
      std::vector<std::string> expressions = components;
      expressions.resize(n_components, "0");
      auto function =
        std::make_unique<FunctionParser<dim>>(n_components, 0., h);
      function->initialize(variables(dim),
                           expressions,
                           {{"pi", numbers::PI}},
                           /*time_dependent=*/true);
      function->set_formula(AutoDerivativeFunction<dim>::FourthOrder);
      return function;
    }

    /**
     * The diagonal of the bounding box of the mesh (all ranks);
     * GridTools::diameter() does not take refined distributed meshes.
     */
    template <int dim>
    double
    domain_size(const Triangulation<dim> &triangulation, MPI_Comm communicator)
    {
      std::vector<double> lower(dim, std::numeric_limits<double>::max());
      std::vector<double> upper(dim, std::numeric_limits<double>::lowest());
      for (const auto &cell : triangulation.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int v : cell->vertex_indices())
            for (unsigned int d = 0; d < dim; ++d)
              {
                lower[d] = std::min(lower[d], cell->vertex(v)[d]);
                upper[d] = std::max(upper[d], cell->vertex(v)[d]);
              }
      Utilities::MPI::min(lower, communicator, lower);
      Utilities::MPI::max(upper, communicator, upper);
      double size = 0.;
      for (unsigned int d = 0; d < dim; ++d)
        size += (upper[d] - lower[d]) * (upper[d] - lower[d]);
      return std::sqrt(size);
    }
  } // namespace


  template <int dim>
  SolutionErrors<dim>::SolutionErrors(const VerificationParameters &parameters,
                                      const std::string            &file_name)
  {
    const auto parse = [&](const std::string &expression,
                           const std::string &name,
                           const unsigned int n_components,
                           const std::string &entry) {
      std::unique_ptr<ExactField> field;
      if (Utilities::trim(expression).empty())
        return field;
      const auto fail = [&](const std::string &why) {
        throw InputError("parameter file '" + file_name + "', entry '" + entry +
                         "' = '" + expression + "': " + why);
      };
      field = std::make_unique<ExactField>(ExactField{
        name, Utilities::split_string_list(expression, ';'), n_components});
      if (field->components.size() != n_components)
        fail("expected " + std::to_string(n_components) +
             " expression(s) separated by ';', found " +
             std::to_string(field->components.size()));
      // deal.II parses lazily: evaluate once to report a bad expression now.
      try
        {
          const auto function =
            make_exact_function<dim>(field->components, n_components, 1e-5);
          Vector<double> values(n_components);
          function->vector_value(Point<dim>(), values);
        }
      catch (const ExceptionBase &exception)
        {
          std::ostringstream info;
          exception.print_info(info);
          fail(Utilities::trim(info.str()));
        }
      return field;
    };
    displacement = parse(parameters.exact_displacement,
                         "displacement",
                         dim,
                         "Verification/Exact displacement");
    temperature  = parse(parameters.exact_temperature,
                        "temperature",
                        1,
                        "Verification/Exact temperature");
  }


  template <int dim>
  void
  SolutionErrors<dim>::record_field(
    const ExactField                    &field,
    const double                         time,
    const DoFHandler<dim>               &dofs,
    const TrilinosWrappers::MPI::Vector &solution,
    RunSummary                          &summary) const
  {
    const FiniteElement<dim> &fe           = dofs.get_fe();
    const unsigned int        n_components = fe.n_components();
    // The difference step relative to the size of the domain, so that
    // round-off (∼ 1e-16 / h) and truncation (∼ h⁴) of the derivative
    // both stay far below the discretisation errors measured.
    const double h =
      1e-4 * domain_size(dofs.get_triangulation(), dofs.get_communicator());
    const auto exact =
      make_exact_function<dim>(field.components, n_components, h);
    exact->set_time(time);
    const ComponentSelectFunction<dim> compared(
      std::make_pair(0u, field.n_compared_components), n_components);
    const QGauss<dim> quadrature(fe.degree + 2);

    const auto global_error = [&](const VectorTools::NormType norm) {
      Vector<double> cell_errors(dofs.get_triangulation().n_active_cells());
      VectorTools::integrate_difference(
        dofs, solution, *exact, cell_errors, quadrature, norm, &compared);
      return VectorTools::compute_global_error(dofs.get_triangulation(),
                                               cell_errors,
                                               norm);
    };
    summary.set_value(field.name + "_L2_error",
                      global_error(VectorTools::L2_norm));
    summary.set_value(field.name + "_H1_seminorm_error",
                      global_error(VectorTools::H1_seminorm));
  }


  template <int dim>
  void
  SolutionErrors<dim>::record(
    const double                         time,
    const DoFHandler<dim>               &displacement_dofs,
    const TrilinosWrappers::MPI::Vector &displacement_solution,
    const DoFHandler<dim>               &temperature_dofs,
    const TrilinosWrappers::MPI::Vector &temperature_solution,
    RunSummary                          &summary) const
  {
    if (displacement)
      record_field(
        *displacement, time, displacement_dofs, displacement_solution, summary);
    if (temperature)
      record_field(
        *temperature, time, temperature_dofs, temperature_solution, summary);
  }


  template class SolutionErrors<2>;
  template class SolutionErrors<3>;
} // namespace fsci::solid
