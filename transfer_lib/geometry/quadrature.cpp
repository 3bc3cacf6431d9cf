// Simplex quadrature by the conical product (Stroud): the simplex is the image
// of the unit cube under the collapsed coordinates
//   triangle:    x = u, y = (1 - u) v,
//                Jacobian (1 - u);
//   tetrahedron: x = u, y = (1 - u) v, z = (1 - u)(1 - v) w,
//                Jacobian (1 - u)^2 (1 - v).
// A polynomial of total degree k pulls back to a polynomial of degree k in
// each cube coordinate; with the Jacobian, degree k + 2 in u and k + 1 in v for
// the tetrahedron. Gauss–Legendre rules with enough points in each direction
// (n points are exact to degree 2 n - 1) are therefore exact to degree k.
#include "transfer_lib/geometry/clipping.hpp"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace fsci::transfer::geometry
{
  namespace
  {
    constexpr int max_degree = 8;

    struct GaussLegendre
    {
      std::vector<double> nodes;   // on [0, 1]
      std::vector<double> weights; // sum to 1
    };

    // P_n(z) and its derivative, by the three-term recurrence.
    std::pair<double, double>
    legendre(int n, double z)
    {
      double p_previous = 1.0, p = z; // P_0, P_1
      for (int k = 2; k <= n; ++k)
        {
          const double p_next =
            ((2 * k - 1) * z * p - (k - 1) * p_previous) / k;
          p_previous = p;
          p          = p_next;
        }
      return {p, n * (z * p - p_previous) / (z * z - 1.0)};
    }

    // Roots of P_n by Newton's method from the asymptotic guesses
    // cos(pi (i + 3/4) / (n + 1/2)), one per root; weights
    // 2 / ((1 - z^2) P_n'(z)^2) on [-1, 1], mapped to [0, 1].
    GaussLegendre
    gauss_legendre(int n)
    {
      GaussLegendre rule;
      const double  pi = std::acos(-1.0);
      for (int i = 0; i < n; ++i)
        {
          double z = std::cos(pi * (i + 0.75) / (n + 0.5));
          for (int iteration = 0; iteration < 100; ++iteration)
            {
              const auto [p, derivative] = legendre(n, z);
              const double step          = p / derivative;
              z -= step;
              if (std::abs(step) <= 1e-16)
                break;
            }
          const double derivative = legendre(n, z).second;
          rule.nodes.push_back(0.5 * (1.0 + z));
          rule.weights.push_back(1.0 /
                                 ((1.0 - z * z) * derivative * derivative));
        }
      return rule;
    }

    struct Rule
    {
      std::vector<double> barycentric;
      std::vector<double> weights;
    };

    Rule
    make_triangle_rule(int degree)
    {
      const GaussLegendre along_u = gauss_legendre((degree + 3) / 2);
      const GaussLegendre along_v = gauss_legendre((degree + 2) / 2);
      Rule                rule;
      for (std::size_t i = 0; i < along_u.nodes.size(); ++i)
        for (std::size_t j = 0; j < along_v.nodes.size(); ++j)
          {
            const double u = along_u.nodes[i], v = along_v.nodes[j];
            const double x = u, y = (1.0 - u) * v;
            rule.barycentric.insert(rule.barycentric.end(),
                                    {1.0 - x - y, x, y});
            // Reference area 1/2: the normalised weight is twice the
            // Jacobian-weighted product weight.
            rule.weights.push_back(2.0 * along_u.weights[i] *
                                   along_v.weights[j] * (1.0 - u));
          }
      return rule;
    }

    Rule
    make_tetrahedron_rule(int degree)
    {
      const GaussLegendre along_u = gauss_legendre((degree + 4) / 2);
      const GaussLegendre along_v = gauss_legendre((degree + 3) / 2);
      const GaussLegendre along_w = gauss_legendre((degree + 2) / 2);
      Rule                rule;
      for (std::size_t i = 0; i < along_u.nodes.size(); ++i)
        for (std::size_t j = 0; j < along_v.nodes.size(); ++j)
          for (std::size_t k = 0; k < along_w.nodes.size(); ++k)
            {
              const double u = along_u.nodes[i], v = along_v.nodes[j],
                           w = along_w.nodes[k];
              const double x = u, y = (1.0 - u) * v,
                           z = (1.0 - u) * (1.0 - v) * w;
              rule.barycentric.insert(rule.barycentric.end(),
                                      {1.0 - x - y - z, x, y, z});
              // Reference volume 1/6.
              rule.weights.push_back(6.0 * along_u.weights[i] *
                                     along_v.weights[j] * along_w.weights[k] *
                                     (1.0 - u) * (1.0 - u) * (1.0 - v));
            }
      return rule;
    }

    struct Rules
    {
      std::vector<Rule> triangle;
      std::vector<Rule> tetrahedron;

      Rules()
      {
        for (int degree = 0; degree <= max_degree; ++degree)
          {
            triangle.push_back(make_triangle_rule(degree));
            tetrahedron.push_back(make_tetrahedron_rule(degree));
          }
      }
    };

    const Rules &
    rules()
    {
      static const Rules all; // thread-safe initialisation at first use
      return all;
    }

    SimplexQuadrature
    view(const Rule &rule)
    {
      return {static_cast<int>(rule.weights.size()),
              rule.barycentric.data(),
              rule.weights.data()};
    }

    void
    check_degree(int degree, const char *function)
    {
      if (degree < 0 || degree > max_degree)
        throw InputError(std::string(function) + ": degree " +
                         std::to_string(degree) + " outside 0.." +
                         std::to_string(max_degree));
    }
  } // namespace

  SimplexQuadrature
  triangle_quadrature(int degree)
  {
    check_degree(degree, "triangle_quadrature");
    return view(rules().triangle[degree]);
  }

  SimplexQuadrature
  tetrahedron_quadrature(int degree)
  {
    check_degree(degree, "tetrahedron_quadrature");
    return view(rules().tetrahedron[degree]);
  }
} // namespace fsci::transfer::geometry
