#ifndef FSCI_COUPLER_ACCELERATION_CONVERGENCE_HPP
#define FSCI_COUPLER_ACCELERATION_CONVERGENCE_HPP

// When the Picard loop of a time step stops: converged, out of iterations,
// or diverged (non-finite values, residual growth).

#include <string>
#include <vector>

namespace fsci::coupler
{
  struct ConvergenceOptions
  {
    /** Converged when ||w∘(H(x)-x)|| <= rel * ||w∘H(x)|| ... */
    double relative_tolerance = 1e-6;
    /** ... or when ||w∘(H(x)-x)|| <= abs. */
    double absolute_tolerance = 0;
    int    maximum_iterations = 50;
    /** false: accept the step with a warning (the verdict is
     * maximum_iterations either way; ConvergenceCheck::stop_run tells). */
    bool stop_at_maximum_iterations = true;
    /** residual > factor * first residual of the step → diverged. */
    double divergence_factor = 1e6;
  };

  /** Throws std::invalid_argument naming the offending key and value. */
  void
  validate(const ConvergenceOptions &);

  enum class Verdict
  {
    iterate,
    converged,
    maximum_iterations,
    diverged
  };

  /** "iterate" | "converged" | "maximum_iterations" | "diverged". */
  std::string to_string(Verdict);

  struct ConvergenceCheck
  {
    Verdict verdict;
    /** ||w∘(H(x)-x)|| (NaN if output is not finite). */
    double residual;
    /** residual / ||w∘H(x)|| (0 if both are 0, +inf if only the
     * output's norm is). */
    double relative_residual;
    /** 1 for the first check of a step. */
    int iteration;
    /** One plain line; empty for Verdict::iterate and converged. */
    std::string reason;
    /**
     * The run must end: diverged, or maximum_iterations with
     * stop_at_maximum_iterations. maximum_iterations without it: accept the
     * step and warn with the reason.
     */
    bool stop_run = false;
  };

  class ConvergenceMonitor
  {
  public:
    /** Validates the options and the weights (std::invalid_argument). */
    ConvergenceMonitor(ConvergenceOptions, std::vector<double> weights);

    /**
     * Counts one iteration of the current step. NaN or Inf anywhere in
     * output → diverged with reason "non-finite value in entry i".
     */
    ConvergenceCheck
    check(const std::vector<double> &input, const std::vector<double> &output);

    /** The next check() is iteration 1 of a new step. */
    void
    start_time_step();

    const ConvergenceOptions &
    options() const;

  private:
    ConvergenceOptions  settings;
    std::vector<double> weights;
    int                 iteration_of_step      = 0;
    double              first_residual_of_step = 0;
  };
} // namespace fsci::coupler

#endif
