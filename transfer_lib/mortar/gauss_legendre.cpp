#include "transfer_lib/mortar/gauss_legendre.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace fsci::transfer
{
  namespace
  {
    // P_n(x) and P_n'(x) from the three-term recurrence.
    std::pair<double, double>
    legendre_and_derivative(const int n, const double x)
    {
      double p_previous = 1.0;
      double p_current  = x;
      for (int k = 2; k <= n; ++k)
        {
          const double p_next =
            ((2 * k - 1) * x * p_current - (k - 1) * p_previous) / k;
          p_previous = p_current;
          p_current  = p_next;
        }
      return {p_current, n * (x * p_current - p_previous) / (x * x - 1.0)};
    }
  } // namespace

  LineQuadrature
  gauss_legendre(const int n_points)
  {
    if (n_points < 1)
      throw std::invalid_argument("gauss_legendre: at least one point");
    LineQuadrature rule;
    rule.points.resize(n_points);
    rule.weights.resize(n_points);
    const double pi = 3.14159265358979323846;
    // Newton's method from the classical initial guesses; the roots are
    // symmetric about 0, so half of them suffice.
    for (int i = 0; i < (n_points + 1) / 2; ++i)
      {
        double root = std::cos(pi * (i + 0.75) / (n_points + 0.5));
        for (int iteration = 0; iteration < 100; ++iteration)
          {
            const auto [value, derivative] =
              legendre_and_derivative(n_points, root);
            const double step = value / derivative;
            root -= step;
            if (std::abs(step) < 1e-16)
              break;
          }
        const double derivative =
          legendre_and_derivative(n_points, root).second;
        const double weight =
          2.0 / ((1.0 - root * root) * derivative * derivative);
        // From [-1, 1] to [0, 1]: points x -> (1 + x) / 2, weights halved.
        rule.points[i]                 = 0.5 * (1.0 - root);
        rule.points[n_points - 1 - i]  = 0.5 * (1.0 + root);
        rule.weights[i]                = 0.5 * weight;
        rule.weights[n_points - 1 - i] = 0.5 * weight;
      }
    return rule;
  }

  LineQuadrature
  gauss_legendre_for_degree(const int degree)
  {
    return gauss_legendre(degree < 1 ? 1 : degree / 2 + 1);
  }
} // namespace fsci::transfer
