#ifndef FSCI_COUPLER_ACCELERATION_TESTS_LINEAR_MAPS_HPP
#define FSCI_COUPLER_ACCELERATION_TESTS_LINEAR_MAPS_HPP

// Linear fixed-point maps H(x) = A x + b with a known fixed point x*, whose
// convergence under the accelerations has closed forms.

#include <cmath>
#include <cstddef>
#include <vector>

namespace fsci::coupler::test_support
{
  struct LinearMap
  {
    std::size_t         n;
    std::vector<double> a; // row-major n × n
    std::vector<double> b;
    std::vector<double> solution;

    std::vector<double>
    operator()(const std::vector<double> &x) const
    {
      std::vector<double> y = b;
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j)
          y[i] += a[i * n + j] * x[j];
      return y;
    }

    double
    error(const std::vector<double> &x) const
    {
      double sum = 0;
      for (std::size_t i = 0; i < n; ++i)
        sum += (x[i] - solution[i]) * (x[i] - solution[i]);
      return std::sqrt(sum);
    }
  };

  /**
   * A = Q diag(eigenvalues) Qᵀ with Q a Householder reflection (so that no
   * eigenvector is a unit vector), b such that `solution` is the fixed point.
   */
  inline LinearMap
  symmetric_map(const std::vector<double> &eigenvalues,
                const std::vector<double> &solution)
  {
    const std::size_t   n = eigenvalues.size();
    std::vector<double> v(n);
    double              vv = 0;
    for (std::size_t i = 0; i < n; ++i)
      {
        v[i] = 1.0 + 0.37 * static_cast<double>(i);
        vv += v[i] * v[i];
      }
    std::vector<double> q(n * n);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        q[i * n + j] = (i == j ? 1.0 : 0.0) - 2 * v[i] * v[j] / vv;
    LinearMap map{n, std::vector<double>(n * n, 0.0), {}, solution};
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        for (std::size_t k = 0; k < n; ++k)
          map.a[i * n + j] += q[i * n + k] * eigenvalues[k] * q[j * n + k];
    map.b = solution;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        map.b[i] -= map.a[i * n + j] * solution[j];
    return map;
  }

  /**
   * A non-symmetric A (a lower-triangular part that couples every entry to
   * the ones before it, on a diagonal of the given eigenvalues, which are
   * therefore A's eigenvalues), b such that `solution` is the fixed point.
   */
  inline LinearMap
  nonsymmetric_map(const std::vector<double> &eigenvalues,
                   const std::vector<double> &solution)
  {
    const std::size_t n = eigenvalues.size();
    LinearMap         map{n, std::vector<double>(n * n, 0.0), {}, solution};
    for (std::size_t i = 0; i < n; ++i)
      {
        map.a[i * n + i] = eigenvalues[i];
        for (std::size_t j = 0; j < i; ++j)
          map.a[i * n + j] =
            0.3 * std::sin(1.0 + static_cast<double>(i * n + j));
      }
    map.b = solution;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        map.b[i] -= map.a[i * n + j] * solution[j];
    return map;
  }
} // namespace fsci::coupler::test_support

#endif
