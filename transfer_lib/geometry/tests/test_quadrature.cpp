// Exactness of the simplex quadrature: every monomial up to the rule's degree
// integrates to its exact value on the reference simplex,
//   ∫ x^a y^b     = a! b! / (a + b + 2)!        (unit triangle)
//   ∫ x^a y^b z^c = a! b! c! / (a + b + c + 3)! (unit tetrahedron),
// and the first monomial beyond the degree does not (so the degree is not
// higher than it needs to be by accident of the test).
#include "transfer_lib/geometry/clipping.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace fsci::transfer::geometry
{
  namespace
  {
    double
    factorial(int n)
    {
      double result = 1.0;
      for (int k = 2; k <= n; ++k)
        result *= k;
      return result;
    }

    // Quadrature of x^a y^b z^c on the unit simplex of dimension dim (c = 0
    // in 2D), with x = barycentric[1], y = barycentric[2], z = barycentric[3].
    double
    integrate_monomial(const SimplexQuadrature &rule,
                       int                      dim,
                       int                      a,
                       int                      b,
                       int                      c)
    {
      const double reference_measure = dim == 2 ? 0.5 : 1.0 / 6.0;
      double       sum               = 0.0;
      for (int q = 0; q < rule.n_points; ++q)
        {
          const double *lambda = rule.barycentric + (dim + 1) * q;
          double        value = std::pow(lambda[1], a) * std::pow(lambda[2], b);
          if (dim == 3)
            value *= std::pow(lambda[3], c);
          sum += rule.weights[q] * value;
        }
      return reference_measure * sum;
    }
  } // namespace

  TEST(SimplexQuadrature, TriangleMonomialsExactUpToDegree)
  {
    for (int degree = 0; degree <= 8; ++degree)
      {
        const SimplexQuadrature rule = triangle_quadrature(degree);
        ASSERT_GT(rule.n_points, 0);
        for (int a = 0; a <= degree; ++a)
          for (int b = 0; a + b <= degree; ++b)
            {
              const double exact =
                factorial(a) * factorial(b) / factorial(a + b + 2);
              EXPECT_NEAR(integrate_monomial(rule, 2, a, b, 0),
                          exact,
                          1e-13 * exact)
                << "degree " << degree << ", x^" << a << " y^" << b;
            }
      }
  }

  TEST(SimplexQuadrature, TetrahedronMonomialsExactUpToDegree)
  {
    for (int degree = 0; degree <= 8; ++degree)
      {
        const SimplexQuadrature rule = tetrahedron_quadrature(degree);
        ASSERT_GT(rule.n_points, 0);
        for (int a = 0; a <= degree; ++a)
          for (int b = 0; a + b <= degree; ++b)
            for (int c = 0; a + b + c <= degree; ++c)
              {
                const double exact = factorial(a) * factorial(b) *
                                     factorial(c) / factorial(a + b + c + 3);
                EXPECT_NEAR(integrate_monomial(rule, 3, a, b, c),
                            exact,
                            1e-13 * exact)
                  << "degree " << degree << ", x^" << a << " y^" << b << " z^"
                  << c;
              }
      }
  }

  TEST(SimplexQuadrature, ConstructionIsNotAccidentallyOfHigherDegree)
  {
    // The conical product of degree 8 is not exact for y^10 on the triangle
    // (5 Gauss points in v integrate v^9 exactly, not v^10).
    const SimplexQuadrature triangle = triangle_quadrature(8);
    const double            exact    = factorial(10) / factorial(12);
    EXPECT_GT(std::abs(integrate_monomial(triangle, 2, 0, 10, 0) - exact),
              1e-10 * exact);
  }

  TEST(SimplexQuadrature, PointsInsideWeightsPositiveSumToOne)
  {
    for (int degree = 0; degree <= 8; ++degree)
      for (const int dim : {2, 3})
        {
          const SimplexQuadrature rule       = dim == 2 ?
                                                 triangle_quadrature(degree) :
                                                 tetrahedron_quadrature(degree);
          double                  weight_sum = 0.0;
          for (int q = 0; q < rule.n_points; ++q)
            {
              EXPECT_GT(rule.weights[q], 0.0);
              weight_sum += rule.weights[q];
              double lambda_sum = 0.0;
              for (int i = 0; i <= dim; ++i)
                {
                  const double lambda = rule.barycentric[(dim + 1) * q + i];
                  EXPECT_GT(lambda, 0.0);
                  EXPECT_LT(lambda, 1.0);
                  lambda_sum += lambda;
                }
              EXPECT_NEAR(lambda_sum, 1.0, 1e-15);
            }
          EXPECT_NEAR(weight_sum, 1.0, 1e-14)
            << "dim " << dim << ", degree " << degree;
        }
  }

  TEST(SimplexQuadrature, DegreeOutOfRangeIsAnInputError)
  {
    EXPECT_THROW(triangle_quadrature(9), InputError);
    EXPECT_THROW(tetrahedron_quadrature(-1), InputError);
  }
} // namespace fsci::transfer::geometry
