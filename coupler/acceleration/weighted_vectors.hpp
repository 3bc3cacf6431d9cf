#ifndef FSCI_COUPLER_ACCELERATION_WEIGHTED_VECTORS_HPP
#define FSCI_COUPLER_ACCELERATION_WEIGHTED_VECTORS_HPP

// The weighted vector algebra of the acceleration and convergence checks:
// every norm and inner product is taken of w∘v, so that blocks of different
// units weigh alike.

#include <cstddef>
#include <vector>

namespace fsci::coupler
{
  class WeightedVectors
  {
  public:
    /** Throws std::invalid_argument unless every weight is positive and
     * finite and there is at least one. */
    explicit WeightedVectors(std::vector<double> weights);

    static void
    check_weights(const std::vector<double> &weights);

    std::size_t
    size() const;

    /** output − input; std::invalid_argument if a length is not size(). */
    std::vector<double>
    residual(const std::vector<double> &input,
             const std::vector<double> &output) const;

    /** w∘v. */
    std::vector<double>
    weighted(const std::vector<double> &v) const;

    /** (w∘a) · (w∘b). */
    double
    dot(const std::vector<double> &a, const std::vector<double> &b) const;

    /** ||w∘v||₂. */
    double
    norm(const std::vector<double> &v) const;

    static double
    plain_dot(const std::vector<double> &a, const std::vector<double> &b);

    static double
    plain_norm(const std::vector<double> &v);

  private:
    std::vector<double> weights;
  };
} // namespace fsci::coupler

#endif
