// Gauss-Legendre quadrature on the unit interval, for the slave segments in
// 2D, the tensor rules on slave quadrilaterals and the tests' reference
// integrals.
#pragma once

#include <vector>

namespace fsci::transfer
{
  struct LineQuadrature
  {
    std::vector<double> points;  // in [0, 1]
    std::vector<double> weights; // sum to 1
  };

  // The n-point rule, exact for polynomials of degree 2n - 1 (n >= 1).
  LineQuadrature
  gauss_legendre(int n_points);

  // The smallest Gauss-Legendre rule exact for polynomials of `degree`.
  LineQuadrature
  gauss_legendre_for_degree(int degree);
} // namespace fsci::transfer
