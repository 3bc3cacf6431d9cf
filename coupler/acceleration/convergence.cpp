#include "coupler/acceleration/convergence.hpp"

#include "coupler/acceleration/weighted_vectors.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace fsci::coupler
{
  namespace
  {
    [[noreturn]] void
    reject(const std::string &key, const double value, const std::string &why)
    {
      std::ostringstream text;
      text << "coupler: convergence option " << key << " = " << value << ": "
           << why;
      throw std::invalid_argument(text.str());
    }
  } // namespace

  void
  validate(const ConvergenceOptions &options)
  {
    if (!(options.relative_tolerance >= 0))
      reject("relative_tolerance",
             options.relative_tolerance,
             "must be 0 or more");
    if (!(options.absolute_tolerance >= 0))
      reject("absolute_tolerance",
             options.absolute_tolerance,
             "must be 0 or more");
    if (options.relative_tolerance == 0 && options.absolute_tolerance == 0)
      reject("relative_tolerance",
             0,
             "and absolute_tolerance are both 0: no iteration would converge");
    if (options.maximum_iterations < 1)
      reject("maximum_iterations",
             options.maximum_iterations,
             "must be 1 or more");
    if (!(options.divergence_factor > 1))
      reject("divergence_factor",
             options.divergence_factor,
             "must be greater than 1");
  }

  std::string
  to_string(const Verdict verdict)
  {
    switch (verdict)
      {
        case Verdict::iterate:
          return "iterate";
        case Verdict::converged:
          return "converged";
        case Verdict::maximum_iterations:
          return "maximum_iterations";
        case Verdict::diverged:
          return "diverged";
      }
    return "unknown";
  }

  ConvergenceMonitor::ConvergenceMonitor(ConvergenceOptions  options,
                                         std::vector<double> weights)
      : settings(std::move(options))
      , weights(std::move(weights))
  {
    validate(settings);
    WeightedVectors::check_weights(this->weights);
  }

  ConvergenceCheck
  ConvergenceMonitor::check(const std::vector<double> &input,
                            const std::vector<double> &output)
  {
    const WeightedVectors algebra(weights);
    const auto            difference = algebra.residual(input, output);

    ConvergenceCheck result;
    result.iteration = ++iteration_of_step;
    for (std::size_t i = 0; i < output.size(); ++i)
      if (!std::isfinite(output[i]))
        {
          result.verdict           = Verdict::diverged;
          result.residual          = std::numeric_limits<double>::quiet_NaN();
          result.relative_residual = result.residual;
          result.reason   = "non-finite value in entry " + std::to_string(i);
          result.stop_run = true;
          return result;
        }

    result.residual          = algebra.norm(difference);
    const double output_norm = algebra.norm(output);
    result.relative_residual =
      output_norm > 0      ? result.residual / output_norm :
      result.residual == 0 ? 0 :
                             std::numeric_limits<double>::infinity();
    if (result.iteration == 1)
      first_residual_of_step = result.residual;

    std::ostringstream reason;
    if (result.residual <= settings.relative_tolerance * output_norm ||
        result.residual <= settings.absolute_tolerance)
      result.verdict = Verdict::converged;
    else if (!std::isfinite(result.residual) ||
             result.residual >
               settings.divergence_factor * first_residual_of_step)
      {
        result.verdict = Verdict::diverged;
        reason << "residual " << result.residual << " at iteration "
               << result.iteration << " exceeds " << settings.divergence_factor
               << " times the step's first residual " << first_residual_of_step;
        result.stop_run = true;
      }
    else if (result.iteration >= settings.maximum_iterations)
      {
        result.verdict = Verdict::maximum_iterations;
        reason << "not converged in " << result.iteration
               << " iterations (relative residual " << result.relative_residual
               << ", tolerance " << settings.relative_tolerance << ")";
        result.stop_run = settings.stop_at_maximum_iterations;
      }
    else
      result.verdict = Verdict::iterate;
    result.reason = reason.str();
    return result;
  }

  void
  ConvergenceMonitor::start_time_step()
  {
    iteration_of_step      = 0;
    first_residual_of_step = 0;
  }

  const ConvergenceOptions &
  ConvergenceMonitor::options() const
  {
    return settings;
  }
} // namespace fsci::coupler
