// Curved slave surfaces above a flat master: the weighted gap against the
// analytic gap, and its order of convergence under refinement.
//
// The slave is the lower part of a circle (2D), a cylinder (3D,
// quadrilaterals) or a sphere (3D, triangles) of radius R whose lowest point
// is at height g0 above the master plane. The exact gap at a point p of the
// slave is the distance along its outward normal to the plane,
// g(p) = p_z R / w with w = R cos(θ) the depth of p below the centre.
// Two errors are measured:
//   - total: Σ_k g~_k against ∫_Γ g (Σ_k psi_k = 1 on every cell);
//   - nodal: max_k |g~_k / D_kk - g(x_k)|, the gap the semismooth Newton
//     method compares with the normal displacement jump at node k, over the
//     interior nodes and over all nodes.
// The total and the interior nodal errors are O(h^2): the slave is a
// polygonal approximation of Γ, and the gap is measured along the cell
// normals, whose O(h) tilts on either side of an interior node cancel in
// the dual-basis average. At a node on the boundary of the slave surface
// they do not cancel (one side only): there the nodal gap is O(h).
#include "transfer_lib/mortar/gauss_legendre.hpp"
#include "transfer_lib/mortar/tests/mortar_test_meshes.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <iostream>
#include <vector>

namespace fsci::transfer
{
  namespace
  {
    using mortar_test::Faces;
    using mortar_test::Point3;

    constexpr double radius     = 1.0;
    constexpr double lowest_gap = 0.1;
    constexpr double centre     = radius + lowest_gap; // height of the centre
    constexpr double half_angle = 0.6;                 // circle, cylinder
    constexpr double half_width = 0.35;                // sphere patch

    // Exact gap at a point of the circle, cylinder or sphere.
    double
    exact_gap(const Point3 &p, const int dim)
    {
      const double depth = centre - p[dim - 1];
      return p[dim - 1] * radius / depth;
    }

    struct Errors
    {
      double total          = 0.0;
      double nodal_interior = 0.0;
      double nodal_all      = 0.0;
    };

    Errors
    measure(const SurfaceMesh &slave,
            const SurfaceMesh &master,
            const double       exact_total)
    {
      MortarOptions options;
      options.search_distance = 0.4; // the largest gap is 0.33
      const MortarOperator mortar =
        assemble_mortar_operator(slave, master, options);
      EXPECT_EQ(static_cast<Index>(mortar.candidate_nodes.size()),
                slave.n_nodes());
      std::cout << "  (" << slave.n_cells() << " slave x " << master.n_cells()
                << " master cells: " << mortar.statistics.candidates
                << " candidates, " << mortar.statistics.pairs << " pairs, "
                << mortar.statistics.seconds << " s on "
                << mortar.statistics.threads << " threads)\n";
      const std::vector<bool> boundary = mortar_test::boundary_nodes(slave);
      Errors                  errors;
      double                  total = 0.0;
      for (Index k = 0; k < slave.n_nodes(); ++k)
        {
          EXPECT_NEAR(mortar.covered_fraction[k], 1.0, 1e-12);
          total += mortar.weighted_gap[k];
          const double error =
            std::abs(mortar.weighted_gap[k] / mortar.dual_diagonal[k] -
                     exact_gap(mortar_test::node_point(slave, k), slave.dim));
          errors.nodal_all = std::max(errors.nodal_all, error);
          if (!boundary[k])
            errors.nodal_interior = std::max(errors.nodal_interior, error);
        }
      errors.total = std::abs(total - exact_total) / exact_total;
      return errors;
    }

    // Observed orders between successive refinements (h halves), printed
    // for the report; the finest pair must reach 1.8 for the total and the
    // interior nodal error (expected 2) and 0.8 over all nodes (expected 1).
    void
    check_convergence(const char                *name,
                      const std::vector<int>    &resolutions,
                      const std::vector<Errors> &errors)
    {
      auto order = [&](const std::size_t i, double Errors::*error)
        { return std::log2(errors[i - 1].*error / errors[i].*error); };
      std::cout << name << " (error, observed order):\n";
      for (std::size_t i = 0; i < errors.size(); ++i)
        {
          std::cout << "  n = " << resolutions[i] << "  total (relative) "
                    << errors[i].total;
          if (i > 0)
            std::cout << " (" << order(i, &Errors::total) << ")";
          std::cout << "  nodal interior " << errors[i].nodal_interior;
          if (i > 0)
            std::cout << " (" << order(i, &Errors::nodal_interior) << ")";
          std::cout << "  nodal all " << errors[i].nodal_all;
          if (i > 0)
            std::cout << " (" << order(i, &Errors::nodal_all) << ")";
          std::cout << '\n';
          if (i > 0)
            {
              EXPECT_LT(errors[i].total, errors[i - 1].total);
              EXPECT_LT(errors[i].nodal_interior, errors[i - 1].nodal_interior);
              EXPECT_LT(errors[i].nodal_all, errors[i - 1].nodal_all);
            }
        }
      const std::size_t last = errors.size() - 1;
      EXPECT_GE(order(last, &Errors::total), 1.8);
      EXPECT_GE(order(last, &Errors::nodal_interior), 1.8);
      EXPECT_GE(order(last, &Errors::nodal_all), 0.8);
    }

    // ∫_{-α}^{α} g R dθ for the circle: R [(R + g0) 2 ln(sec α + tan α) - 2 R
    // α].
    double
    exact_arc_integral()
    {
      return radius *
             (centre * 2.0 *
                std::log(1.0 / std::cos(half_angle) + std::tan(half_angle)) -
              2.0 * radius * half_angle);
    }

    std::array<double, 2>
    on_circle(const double u)
    {
      const double angle = -half_angle + 2.0 * half_angle * u;
      return {radius * std::sin(angle), centre - radius * std::cos(angle)};
    }

    TEST(MortarCurved, CircleAboveLine)
    {
      const std::vector<int> resolutions{8, 16, 32, 64, 128};
      std::vector<Errors>    errors;
      for (const int n : resolutions)
        {
          const SurfaceMesh slave =
            mortar_test::curve_surface(n, on_circle, false, 0.0, "circle");
          const SurfaceMesh master = mortar_test::curve_surface(
            3 * n + 1,
            [](const double u)
              { return std::array<double, 2>{-2.0 + 4.0 * u, 0.0}; },
            true,
            0.0,
            "line");
          errors.push_back(measure(slave, master, exact_arc_integral()));
        }
      check_convergence("circle above a line (2D segments)",
                        resolutions,
                        errors);
    }

    TEST(MortarCurved, CylinderAbovePlane)
    {
      const std::vector<int> resolutions{8, 16, 32, 64};
      std::vector<Errors>    errors;
      for (const int n : resolutions)
        {
          const SurfaceMesh slave = mortar_test::patch_surface(
            n,
            2,
            Faces::quadrilaterals,
            [](const double u, const double v)
              {
                const std::array<double, 2> p = on_circle(u);
                return Point3{p[0], v, p[1]};
              },
            true,
            0.0,
            true,
            "cylinder");
          const SurfaceMesh master = mortar_test::patch_surface(
            2 * n + 1,
            3,
            Faces::quadrilaterals,
            [](const double u, const double v)
              { return Point3{-1.0 + 2.0 * u, -0.5 + 2.0 * v, 0.0}; },
            false,
            0.0,
            true,
            "plane");
          // Unit length along the axis.
          errors.push_back(measure(slave, master, exact_arc_integral()));
        }
      check_convergence("cylinder above a plane (3D quadrilaterals)",
                        resolutions,
                        errors);
    }

    TEST(MortarCurved, SphereAbovePlane)
    {
      // The slave is the part of the sphere above the square
      // [-a, a]^2: ∫_Γ g dA = ∫∫ (c - w) R / w * R / w dx dy with
      // w = sqrt(R^2 - x^2 - y^2), integrated by 4 x 4 blocks of 20 x 20
      // Gauss points (smooth integrand: converged to round-off).
      const LineQuadrature gauss  = gauss_legendre(20);
      double               exact  = 0.0;
      const int            blocks = 4;
      for (int bx = 0; bx < blocks; ++bx)
        for (int by = 0; by < blocks; ++by)
          for (int i = 0; i < 20; ++i)
            for (int j = 0; j < 20; ++j)
              {
                const double h = 2.0 * half_width / blocks;
                const double x = -half_width + h * (bx + gauss.points[i]);
                const double y = -half_width + h * (by + gauss.points[j]);
                const double w = std::sqrt(radius * radius - x * x - y * y);
                exact += gauss.weights[i] * gauss.weights[j] * h * h *
                         (centre - w) * radius / w * radius / w;
              }

      const std::vector<int> resolutions{4, 8, 16, 32, 64};
      std::vector<Errors>    errors;
      for (const int n : resolutions)
        {
          const SurfaceMesh slave = mortar_test::patch_surface(
            n,
            n,
            Faces::triangles,
            [](const double u, const double v)
              {
                const double x = -half_width + 2.0 * half_width * u;
                const double y = -half_width + 2.0 * half_width * v;
                return Point3{
                  x, y, centre - std::sqrt(radius * radius - x * x - y * y)};
              },
            true,
            0.0,
            true,
            "sphere");
          const SurfaceMesh master = mortar_test::patch_surface(
            n + 3,
            n + 3,
            Faces::triangles,
            [](const double u, const double v)
              { return Point3{-1.0 + 2.0 * u, -1.0 + 2.0 * v, 0.0}; },
            false,
            0.0,
            true,
            "plane");
          errors.push_back(measure(slave, master, exact));
        }
      check_convergence("sphere above a plane (3D triangles)",
                        resolutions,
                        errors);
    }
    // Warped slave quadrilaterals: nodes on the saddle z = g0 + ε x y, whose
    // bilinear interpolation on every quadrilateral is the saddle itself, so
    // the discrete slave surface is exact. Its area comes out of the whole
    // cell rule (Σ D_kk) and out of the clipped pieces in the mean planes
    // with the area ratio |J_s| / det J_plane (overlap area); both approach
    // the exact area ∫∫ sqrt(1 + ε^2 (x^2 + y^2)) dx dy. Neither integrand
    // is a polynomial, so the error is that of the quadrature.
    TEST(MortarCurved, WarpedQuadrilateralsAbovePlane)
    {
      const double         warp       = 0.8;
      const LineQuadrature gauss      = gauss_legendre(20);
      double               exact_area = 0.0;
      for (int i = 0; i < 20; ++i)
        for (int j = 0; j < 20; ++j)
          {
            const double x = -0.5 + gauss.points[i], y = -0.5 + gauss.points[j];
            exact_area += gauss.weights[i] * gauss.weights[j] *
                          std::sqrt(1.0 + warp * warp * (x * x + y * y));
          }
      std::cout << "warped quadrilaterals, exact area " << exact_area << ":\n";
      for (const int n : {2, 4, 8})
        {
          const SurfaceMesh slave = mortar_test::patch_surface(
            n,
            n,
            Faces::quadrilaterals,
            [&](const double u, const double v)
              {
                const double x = u - 0.5, y = v - 0.5;
                return Point3{x, y, lowest_gap + 0.25 * warp + warp * x * y};
              },
            true,
            0.0,
            true,
            "saddle");
          const SurfaceMesh master = mortar_test::patch_surface(
            3,
            3,
            Faces::quadrilaterals,
            [](const double u, const double v)
              { return Point3{-1.0 + 2.0 * u, -1.0 + 2.0 * v, 0.0}; },
            false,
            0.0,
            true,
            "plane");
          const MortarOperator mortar = assemble_mortar_operator(slave, master);
          double               sum_of_diagonal = 0.0;
          for (const double d : mortar.dual_diagonal)
            sum_of_diagonal += d;
          std::cout << "  n = " << n << "  Σ D - area "
                    << sum_of_diagonal - exact_area << "  overlap - area "
                    << mortar.overlap_area - exact_area << '\n';
          EXPECT_NEAR(sum_of_diagonal, exact_area, 1e-8 * exact_area);
          EXPECT_NEAR(mortar.overlap_area, exact_area, 1e-7 * exact_area);
          EXPECT_NEAR(mortar_test::total(mortar.mortar_matrix),
                      mortar.overlap_area,
                      1e-12);
        }
    }
  } // namespace
} // namespace fsci::transfer
