#include "coupler/acceleration/weighted_vectors.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace fsci::coupler
{
  WeightedVectors::WeightedVectors(std::vector<double> weights)
      : weights(std::move(weights))
  {
    check_weights(this->weights);
  }

  void
  WeightedVectors::check_weights(const std::vector<double> &weights)
  {
    if (weights.empty())
      throw std::invalid_argument("coupler: no weights (one per interface "
                                  "unknown is needed)");
    for (std::size_t i = 0; i < weights.size(); ++i)
      if (!(weights[i] > 0) || !std::isfinite(weights[i]))
        throw std::invalid_argument("coupler: weight " + std::to_string(i) +
                                    " = " + std::to_string(weights[i]) +
                                    " is not positive and finite");
  }

  std::size_t
  WeightedVectors::size() const
  {
    return weights.size();
  }

  std::vector<double>
  WeightedVectors::residual(const std::vector<double> &input,
                            const std::vector<double> &output) const
  {
    if (input.size() != weights.size() || output.size() != weights.size())
      throw std::invalid_argument(
        "coupler: interface vectors of " + std::to_string(input.size()) +
        " (input) and " + std::to_string(output.size()) +
        " (output) entries for " + std::to_string(weights.size()) + " weights");
    std::vector<double> difference(input.size());
    for (std::size_t i = 0; i < input.size(); ++i)
      difference[i] = output[i] - input[i];
    return difference;
  }

  std::vector<double>
  WeightedVectors::weighted(const std::vector<double> &v) const
  {
    std::vector<double> result(v.size());
    for (std::size_t i = 0; i < v.size(); ++i)
      result[i] = weights[i] * v[i];
    return result;
  }

  double
  WeightedVectors::dot(const std::vector<double> &a,
                       const std::vector<double> &b) const
  {
    double sum = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
      sum += (weights[i] * a[i]) * (weights[i] * b[i]);
    return sum;
  }

  double
  WeightedVectors::norm(const std::vector<double> &v) const
  {
    return std::sqrt(dot(v, v));
  }

  double
  WeightedVectors::plain_dot(const std::vector<double> &a,
                             const std::vector<double> &b)
  {
    double sum = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
      sum += a[i] * b[i];
    return sum;
  }

  double
  WeightedVectors::plain_norm(const std::vector<double> &v)
  {
    return std::sqrt(plain_dot(v, v));
  }
} // namespace fsci::coupler
