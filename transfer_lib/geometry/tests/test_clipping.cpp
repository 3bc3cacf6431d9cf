// Clipping and moments against analytic values and against quadrature, and
// the degenerate configurations the transfer meets on every mesh: shared
// faces, vertices on cell planes, cells touching along a face, an edge or a
// vertex.
#include "transfer_lib/geometry/clipping.hpp"
#include "transfer_lib/geometry/tests/geometry_test_support.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <gtest/gtest.h>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace fsci::transfer::geometry
{
  namespace
  {
    using namespace test_support;

    Moments3
    tetrahedron_moments(const std::array<Vector3, 4> &t, int order = 2)
    {
      ClippedPolyhedron polyhedron;
      polyhedron.set_tetrahedron(t[0], t[1], t[2], t[3]);
      return polyhedron.moments(order);
    }

    // Clips a copy; returns the moments of what is left (zero if empty).
    Moments3
    clipped_moments(ClippedPolyhedron              polyhedron,
                    const std::vector<HalfSpace3> &planes,
                    int                            order = 2)
    {
      for (const HalfSpace3 &plane : planes)
        if (!polyhedron.clip(plane))
          return {};
      return polyhedron.moments(order);
    }

    ClippedPolyhedron
    tetrahedron(const std::array<Vector3, 4> &t)
    {
      ClippedPolyhedron polyhedron;
      polyhedron.set_tetrahedron(t[0], t[1], t[2], t[3]);
      return polyhedron;
    }

    // Moments of a box centre + R [-h, h]: measure V = 8 h0 h1 h2, first
    // V c, second V (c c^T + R diag(h^2 / 3) R^T).
    Moments3
    box_moments(const Vector3 &centre,
                const Vector3 &half_sizes,
                const Matrix3 &rotation)
    {
      Moments3 m;
      m.measure = 8.0 * half_sizes[0] * half_sizes[1] * half_sizes[2];
      for (int d = 0; d < 3; ++d)
        m.first[d] = m.measure * centre[d];
      constexpr int row[6] = {0, 1, 2, 0, 0, 1}, column[6] = {0, 1, 2, 1, 2, 2};
      for (int s = 0; s < 6; ++s)
        {
          const int p = row[s], q = column[s];
          double    inertia = 0.0;
          for (int k = 0; k < 3; ++k)
            inertia += rotation[p][k] * rotation[q][k] * half_sizes[k] *
                       half_sizes[k] / 3.0;
          m.second[s] = m.measure * (centre[p] * centre[q] + inertia);
        }
      return m;
    }

    // Largest difference of the moments, each relative to its natural scale
    // in the reference b: the measure, sqrt(measure * max ∫x_i^2) for the
    // first moments and max ∫x_i^2 for the second (Cauchy–Schwarz bounds).
    double
    moment_difference(const Moments3 &a, const Moments3 &b)
    {
      const double scale_0 = std::abs(b.measure);
      const double scale_2 = std::max(
        {std::abs(b.second[0]), std::abs(b.second[1]), std::abs(b.second[2])});
      const double scale_1    = std::sqrt(scale_0 * scale_2);
      double       difference = std::abs(a.measure - b.measure) / scale_0;
      for (int d = 0; d < 3; ++d)
        difference =
          std::max(difference, std::abs(a.first[d] - b.first[d]) / scale_1);
      for (int s = 0; s < 6; ++s)
        difference =
          std::max(difference, std::abs(a.second[s] - b.second[s]) / scale_2);
      return difference;
    }

    const std::array<Vector3, 4> unit_tetrahedron{
      {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  } // namespace


  // ------------------------------------------------ analytic moments

  TEST(ClippedPolyhedron, UnitTetrahedronMomentsAreExact)
  {
    // ∫ 1 = 1/6, ∫ x = 1/24, ∫ x^2 = 1/60, ∫ x y = 1/120, either orientation.
    for (const bool reversed : {false, true})
      {
        auto t = unit_tetrahedron;
        if (reversed)
          std::swap(t[1], t[2]);
        const Moments3 m = tetrahedron_moments(t);
        EXPECT_NEAR(m.measure, 1.0 / 6.0, 1e-16);
        for (int d = 0; d < 3; ++d)
          {
            EXPECT_NEAR(m.first[d], 1.0 / 24.0, 1e-16);
            EXPECT_NEAR(m.second[d], 1.0 / 60.0, 1e-16);
            EXPECT_NEAR(m.second[3 + d], 1.0 / 120.0, 1e-16);
          }
      }
  }

  TEST(ClippedPolyhedron, RotatedBoxMomentsAreExact)
  {
    std::mt19937_64 random(11);
    for (int trial = 0; trial < 100; ++trial)
      {
        const Vector3  centre  = random_point(random, -5.0, 5.0);
        const Vector3  half    = random_point(random, 0.1, 2.0);
        const Matrix3  R       = random_rotation(random);
        auto           corners = box_corners(centre, half, R);
        const Moments3 exact   = box_moments(centre, half, R);

        ClippedPolyhedron box;
        box.set_hexahedron(corners);
        EXPECT_LE(moment_difference(box.moments(), exact), 1e-13);

        // A mirrored node order (top and bottom swapped) is the same box.
        std::array<Vector3, 8> mirrored;
        for (int i = 0; i < 8; ++i)
          mirrored[i] = corners[(i + 4) % 8];
        box.set_hexahedron(mirrored);
        EXPECT_LE(moment_difference(box.moments(), exact), 1e-13);
      }
  }

  TEST(ClippedPolyhedron, RightPrismMomentsAreExact)
  {
    // Unit right triangle extruded to height 2, shifted by (3, -1, 5):
    // on the reference (shift 0): V = 1, ∫x = ∫y = 1/3, ∫z = 1,
    // ∫x^2 = 1/6, ∫xy = 1/12, ∫xz = 1/3, ∫z^2 = 4/3.
    const Vector3          shift{3.0, -1.0, 5.0};
    std::array<Vector3, 6> prism{
      {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 2}, {1, 0, 2}, {0, 1, 2}}};
    for (Vector3 &x : prism)
      for (int d = 0; d < 3; ++d)
        x[d] += shift[d];
    ClippedPolyhedron polyhedron;
    polyhedron.set_prism(prism);
    const Moments3 m = polyhedron.moments();

    const double V = 1.0, fx = 1.0 / 3, fy = 1.0 / 3, fz = 1.0;
    const double xx = 1.0 / 6, yy = 1.0 / 6, zz = 4.0 / 3, xy = 1.0 / 12,
                 xz = 1.0 / 3, yz = 1.0 / 3;
    const Vector3 s = shift;
    Moments3      exact;
    exact.measure = V;
    exact.first   = {fx + V * s[0], fy + V * s[1], fz + V * s[2]};
    // ∫ (x + s)(y + t) = ∫ x y + t ∫ x + s ∫ y + s t V.
    exact.second = {xx + 2 * s[0] * fx + s[0] * s[0] * V,
                    yy + 2 * s[1] * fy + s[1] * s[1] * V,
                    zz + 2 * s[2] * fz + s[2] * s[2] * V,
                    xy + s[1] * fx + s[0] * fy + s[0] * s[1] * V,
                    xz + s[2] * fx + s[0] * fz + s[0] * s[2] * V,
                    yz + s[2] * fy + s[1] * fz + s[1] * s[2] * V};
    EXPECT_LE(moment_difference(m, exact), 1e-14);
  }

  TEST(ClippedPolyhedron, BoxClippedByItselfOrBySmallerBoxIsThatBox)
  {
    std::mt19937_64 random(12);
    for (int trial = 0; trial < 100; ++trial)
      {
        const Vector3 centre  = random_point(random, -1.0, 1.0);
        const Vector3 half    = random_point(random, 0.2, 1.0);
        const Matrix3 R       = random_rotation(random);
        const auto    corners = box_corners(centre, half, R);

        // Its own planes: nothing changes, not even the vertex count.
        ClippedPolyhedron box;
        box.set_hexahedron(corners);
        for (const HalfSpace3 &plane : box_half_spaces(corners))
          ASSERT_TRUE(box.clip(plane));
        EXPECT_EQ(box.n_vertices(), 8);
        EXPECT_LE(moment_difference(box.moments(),
                                    box_moments(centre, half, R)),
                  1e-13);

        // A large box around it, clipped by its planes, becomes it.
        ClippedPolyhedron large;
        large.set_hexahedron(box_corners(centre, {3.0, 3.0, 3.0}, identity()));
        EXPECT_LE(moment_difference(clipped_moments(large,
                                                    box_half_spaces(corners)),
                                    box_moments(centre, half, R)),
                  1e-13);
      }
  }

  TEST(ClippedPolyhedron, MomentsMatchQuadratureOnFanTetrahedra)
  {
    // Tetrahedra clipped by rotated boxes: moments of order 2 against the
    // degree 2 quadrature summed over the fan tetrahedra, which must all be
    // positively oriented and add up to the volume.
    std::mt19937_64         random(13);
    const SimplexQuadrature rule  = tetrahedron_quadrature(2);
    int                     n_cut = 0;
    for (int trial = 0; trial < 300; ++trial)
      {
        const auto        t   = random_tetrahedron(random, 0.0, 1.0);
        const auto        box = box_corners(random_point(random, 0.3, 0.7),
                                     random_point(random, 0.1, 0.4),
                                     random_rotation(random));
        ClippedPolyhedron polyhedron = tetrahedron(t);
        bool              non_empty  = true;
        for (const HalfSpace3 &plane : box_half_spaces(box))
          non_empty = non_empty && polyhedron.clip(plane);
        if (!non_empty)
          continue;
        ++n_cut;
        const Moments3 m = polyhedron.moments(2);

        Moments3 quadrature;
        double   smallest_volume = 0.0;
        polyhedron.for_each_tetrahedron([&](const Vector3 &a,
                                            const Vector3 &b,
                                            const Vector3 &c,
                                            const Vector3 &d) {
          const double volume = signed_volume(a, b, c, d);
          smallest_volume     = std::min(smallest_volume, volume);
          for (int q = 0; q < rule.n_points; ++q)
            {
              const double *lambda = rule.barycentric + 4 * q;
              Vector3       x{};
              for (int k = 0; k < 3; ++k)
                x[k] = lambda[0] * a[k] + lambda[1] * b[k] + lambda[2] * c[k] +
                       lambda[3] * d[k];
              const double w = volume * rule.weights[q];
              quadrature.measure += w;
              for (int k = 0; k < 3; ++k)
                quadrature.first[k] += w * x[k];
              const double products[6] = {x[0] * x[0],
                                          x[1] * x[1],
                                          x[2] * x[2],
                                          x[0] * x[1],
                                          x[0] * x[2],
                                          x[1] * x[2]};
              for (int s = 0; s < 6; ++s)
                quadrature.second[s] += w * products[s];
            }
        });
        EXPECT_GE(smallest_volume, -1e-15 * m.measure);
        EXPECT_LE(moment_difference(m, quadrature), 1e-13);

        // Lower orders give the same leading moments.
        EXPECT_EQ(polyhedron.moments(0).measure, m.measure);
        const Moments3 first_order = polyhedron.moments(1);
        for (int d = 0; d < 3; ++d)
          EXPECT_EQ(first_order.first[d], m.first[d]);
      }
    EXPECT_GT(n_cut, 100);
  }


  // ------------------------------------------------ degenerate cases

  TEST(ClippedPolyhedron, TetrahedronClippedByItsOwnFacePlanesIsUnchanged)
  {
    std::mt19937_64 random(14);
    for (int trial = 0; trial < 200; ++trial)
      {
        const auto t = random_tetrahedron(random, -2.0, 3.0);
        FaceCell   cell;
        for (const Vector3 &x : t)
          cell.points.insert(cell.points.end(), x.begin(), x.end());
        cell.add_face({0, 1, 2});
        cell.add_face({0, 3, 1});
        cell.add_face({1, 3, 2});
        cell.add_face({2, 3, 0});
        ClippedPolyhedron polyhedron = tetrahedron(t);
        const double      volume     = polyhedron.moments(0).measure;
        for (const HalfSpace3 &plane : cell.half_spaces())
          ASSERT_TRUE(polyhedron.clip(plane));
        EXPECT_EQ(polyhedron.n_vertices(), 4);
        EXPECT_NEAR(polyhedron.moments(0).measure, volume, 1e-14 * volume);
      }
  }

  TEST(ClippedPolyhedron, PlaneThroughAFaceKeepsAllOrNothing)
  {
    std::mt19937_64 random(15);
    for (int trial = 0; trial < 200; ++trial)
      {
        const auto t = random_tetrahedron(random, 0.0, 1.0);
        // Plane through the face (t0, t1, t2), normal pointing away from t3.
        const Vector3 e1{t[1][0] - t[0][0],
                         t[1][1] - t[0][1],
                         t[1][2] - t[0][2]};
        const Vector3 e2{t[2][0] - t[0][0],
                         t[2][1] - t[0][1],
                         t[2][2] - t[0][2]};
        Vector3       n{e1[1] * e2[2] - e1[2] * e2[1],
                  e1[2] * e2[0] - e1[0] * e2[2],
                  e1[0] * e2[1] - e1[1] * e2[0]};
        double        offset = n[0] * t[0][0] + n[1] * t[0][1] + n[2] * t[0][2];
        if (n[0] * t[3][0] + n[1] * t[3][1] + n[2] * t[3][2] > offset)
          {
            n      = {-n[0], -n[1], -n[2]};
            offset = -offset;
          }
        const double volume = tetrahedron_moments(t, 0).measure;

        ClippedPolyhedron keep = tetrahedron(t);
        EXPECT_TRUE(keep.clip({n, offset}));
        EXPECT_EQ(keep.n_vertices(), 4);
        EXPECT_NEAR(keep.moments(0).measure, volume, 1e-14 * volume);

        ClippedPolyhedron drop = tetrahedron(t);
        EXPECT_FALSE(drop.clip({{-n[0], -n[1], -n[2]}, -offset}));
        EXPECT_TRUE(drop.empty());
        EXPECT_EQ(drop.moments().measure, 0.0);
      }
  }

  namespace
  {
    // A 2 x 2 x 2 block of hexahedra over a 3 x 3 x 3 grid of shared points
    // (the unit cube in octants, then rotated and moved when asked), each
    // cell given the OpenFOAM way: its faces over the shared points, loops
    // oriented at random.
    struct OctantGrid
    {
      std::vector<Vector3>  points;
      std::vector<FaceCell> cells;

      static int
      index(int i, int j, int k)
      {
        return i + 3 * j + 9 * k;
      }

      OctantGrid(const Matrix3   &rotation,
                 const Vector3   &shift,
                 std::mt19937_64 &random)
      {
        for (int k = 0; k < 3; ++k)
          for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 3; ++i)
              {
                const Vector3 x = apply(rotation, {0.5 * i, 0.5 * j, 0.5 * k});
                points.push_back(
                  {x[0] + shift[0], x[1] + shift[1], x[2] + shift[2]});
              }
        for (int k = 0; k < 2; ++k)
          for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 2; ++i)
              {
                const std::array<int, 8> nodes{index(i, j, k),
                                               index(i + 1, j, k),
                                               index(i + 1, j + 1, k),
                                               index(i, j + 1, k),
                                               index(i, j, k + 1),
                                               index(i + 1, j, k + 1),
                                               index(i + 1, j + 1, k + 1),
                                               index(i, j + 1, k + 1)};
                std::array<Vector3, 8>   corners;
                for (int n = 0; n < 8; ++n)
                  corners[n] = points[nodes[n]];
                cells.push_back(hexahedron_cell(corners, &random));
              }
      }

      // A point of the cube given in its own coordinates ([0, 1]^3).
      Vector3
      at(const Matrix3 &rotation,
         const Vector3 &shift,
         const Vector3 &local) const
      {
        const Vector3 x = apply(rotation, local);
        return {x[0] + shift[0], x[1] + shift[1], x[2] + shift[2]};
      }
    };

    void
    check_partition(const OctantGrid             &grid,
                    const std::array<Vector3, 4> &t,
                    const std::string            &what)
    {
      const Moments3 whole = tetrahedron_moments(t, 1);
      Moments3       sum;
      for (const FaceCell &cell : grid.cells)
        {
          const Moments3 part =
            clipped_moments(tetrahedron(t), cell.half_spaces(), 1);
          EXPECT_GE(part.measure, 0.0);
          sum.measure += part.measure;
          for (int d = 0; d < 3; ++d)
            sum.first[d] += part.first[d];
        }
      EXPECT_NEAR(sum.measure, whole.measure, 1e-13 * whole.measure) << what;
      double first_scale = 0.0;
      for (double x : whole.first)
        first_scale = std::max(first_scale, std::abs(x));
      for (int d = 0; d < 3; ++d)
        EXPECT_NEAR(sum.first[d], whole.first[d], 1e-13 * first_scale) << what;
    }
  } // namespace

  TEST(ClippedPolyhedron, OctantsPartitionATetrahedronExactly)
  {
    std::mt19937_64 random(16);
    for (const bool turned : {false, true})
      {
        const Matrix3    R     = turned ? random_rotation(random) : identity();
        const Vector3    shift = turned ? Vector3{10.0, -3.0, 7.0} : Vector3{};
        const OctantGrid grid(R, shift, random);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        for (int trial = 0; trial < 200; ++trial)
          {
            // Random vertices in the cube; in every other trial some of
            // their coordinates lie exactly on the octant planes 0, 1/2, 1
            // (in the rotated grid, some vertices are grid points).
            std::array<Vector3, 4> t;
            do
              {
                for (Vector3 &x : t)
                  {
                    Vector3 local{unit(random), unit(random), unit(random)};
                    if (trial % 2 == 1)
                      for (double &c : local)
                        if (random() % 2 == 0)
                          c = 0.5 * static_cast<double>(random() % 3);
                    x = grid.at(R, shift, local);
                    if (turned && trial % 2 == 1 && random() % 2 == 0)
                      x = grid.points[random() % grid.points.size()];
                  }
              }
            // At least 1 % of the cube: the 1e-13 relative bound then lies
            // well above the rounding of coordinates of size 10.
            while (std::abs(signed_volume(t[0], t[1], t[2], t[3])) < 1e-2);
            check_partition(grid,
                            t,
                            (turned ? "rotated grid, trial " : "trial ") +
                              std::to_string(trial));
          }
      }
  }

  TEST(ClippedPolyhedron, CellsTouchingAlongFaceEdgeOrVertexDoNotOverlap)
  {
    std::mt19937_64 random(17);
    for (const bool turned : {false, true})
      {
        const Matrix3    R     = turned ? random_rotation(random) : identity();
        const Vector3    shift = turned ? Vector3{-4.0, 2.0, 9.0} : Vector3{};
        const OctantGrid grid(R, shift, random);
        // Cell 0 is the octant [0, 1/2]^3. Its neighbours across a face
        // (cell 1), an edge (cell 3) and a vertex (cell 7) hold tetrahedra
        // that touch it only there; the tetrahedra use the shared grid
        // points and random points inside the neighbour.
        const std::vector<HalfSpace3> planes = grid.cells[0].half_spaces();
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        for (int trial = 0; trial < 100; ++trial)
          {
            auto inside = [&](int i, int j, int k) {
              return grid.at(R,
                             shift,
                             {0.5 * (i + unit(random)),
                              0.5 * (j + unit(random)),
                              0.5 * (k + unit(random))});
            };
            const std::array<Vector3, 4> across_face{
              grid.points[OctantGrid::index(1, 0, 0)],
              grid.points[OctantGrid::index(1, 1, 0)],
              grid.points[OctantGrid::index(1, 0, 1)],
              inside(1, 0, 0)};
            const std::array<Vector3, 4> across_edge{
              grid.points[OctantGrid::index(1, 1, 0)],
              grid.points[OctantGrid::index(1, 1, 1)],
              inside(1, 1, 0),
              inside(1, 1, 0)};
            const std::array<Vector3, 4> across_vertex{
              grid.points[OctantGrid::index(1, 1, 1)],
              inside(1, 1, 1),
              inside(1, 1, 1),
              inside(1, 1, 1)};
            for (const auto &t : {across_face, across_edge, across_vertex})
              {
                if (std::abs(signed_volume(t[0], t[1], t[2], t[3])) < 1e-6)
                  continue;
                EXPECT_EQ(clipped_moments(tetrahedron(t), planes).measure, 0.0);
              }
          }
      }

    // An edge contact that no single face plane of the cube separates: the
    // tetrahedron wraps around the edge x = y = 1 of the unit cube from the
    // outside (its cross-section is the triangle (1, 1), (1.5, 0.9),
    // (0.9, 1.5), which meets the square only at its corner).
    const auto cube = box_half_spaces(
      box_corners({0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}, identity()));
    const std::array<Vector3, 4> wrapping{
      {{1.0, 1.0, 0.0}, {1.0, 1.0, 1.0}, {1.5, 0.9, 0.5}, {0.9, 1.5, 0.5}}};
    EXPECT_EQ(clipped_moments(tetrahedron(wrapping), cube).measure, 0.0);
    // The same around the corner (1, 1, 1).
    const std::array<Vector3, 4> corner{
      {{1.0, 1.0, 1.0}, {1.6, 0.9, 1.2}, {0.9, 1.6, 1.2}, {1.2, 1.2, 0.95}}};
    ASSERT_GT(std::abs(
                signed_volume(corner[0], corner[1], corner[2], corner[3])),
              1e-3);
    EXPECT_EQ(clipped_moments(tetrahedron(corner), cube).measure, 0.0);
  }

  TEST(ClippedPolyhedron, MatchingMeshesOverlapOnlyTheirOwnCell)
  {
    // A solid mesh that matches the fluid cells: the six Kuhn tetrahedra of
    // every cell of a rotated and moved 2 x 2 x 2 block. Each overlaps its
    // own cell by its whole volume and every other cell by exactly zero.
    std::mt19937_64                      random(23);
    const Matrix3                        R = random_rotation(random);
    const OctantGrid                     grid(R, {3.0, -1.0, 2.0}, random);
    std::vector<std::vector<HalfSpace3>> cells;
    for (const FaceCell &cell : grid.cells)
      cells.push_back(cell.half_spaces());
    const int axis_orders[6][3] = {
      {0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    int n_checked = 0;
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i)
          for (const auto &order : axis_orders)
            {
              // The path from corner (i, j, k) to the opposite corner, one
              // axis at a time.
              std::array<int, 3>     corner{i, j, k};
              std::array<Vector3, 4> t;
              t[0] = grid.points[OctantGrid::index(i, j, k)];
              for (int step = 0; step < 3; ++step)
                {
                  corner[order[step]] += 1;
                  t[step + 1] = grid.points[OctantGrid::index(
                    corner[0], corner[1], corner[2])];
                }
              const double volume = tetrahedron_moments(t, 0).measure;
              ASSERT_NEAR(volume, 0.125 / 6.0, 1e-15);
              const int own = i + 2 * j + 4 * k;
              for (int c = 0; c < 8; ++c)
                {
                  const double overlap =
                    clipped_moments(tetrahedron(t), cells[c], 0).measure;
                  if (c == own)
                    EXPECT_NEAR(overlap, volume, 1e-14 * volume);
                  else
                    EXPECT_EQ(overlap, 0.0) << "cell " << c << ", own " << own;
                  ++n_checked;
                }
            }
    EXPECT_EQ(n_checked, 8 * 6 * 8);
  }

  TEST(ClippedPolyhedron, FaceWarpedWithinRoundOffIsCutConsistently)
  {
    // The top face of the unit cube warped into a saddle of height 3e-14,
    // a little more than the tolerance: the plane z = 1 leaves its corners
    // 4 and 6 outside and 5 and 7 inside, so the kept corners of that face
    // are not contiguous and the cut must link two separate pieces of it.
    // The two sides of z = 1 are then the cube and an empty sliver.
    const double warp = 3e-14;
    auto corners = box_corners({0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}, identity());
    corners[4][2] += warp;
    corners[5][2] -= warp;
    corners[6][2] += warp;
    corners[7][2] -= warp;
    ClippedPolyhedron cube;
    cube.set_hexahedron(corners);
    const double whole = cube.moments(0).measure;

    ClippedPolyhedron below = cube, above = cube;
    ASSERT_TRUE(below.clip({{0.0, 0.0, 1.0}, 1.0}));
    ASSERT_TRUE(above.clip({{0.0, 0.0, -1.0}, -1.0}));
    const double volume_below = below.moments(0).measure;
    const double volume_above = above.moments(0).measure;
    EXPECT_NEAR(volume_below, 1.0, 1e-13);
    EXPECT_GE(volume_above, 0.0);
    EXPECT_LE(volume_above, 1e-13);
    EXPECT_NEAR(volume_below + volume_above, whole, 1e-14);

    // What is left below is a sound polyhedron: cut into halves by x = 1/2,
    // it gives two halves of the same volume.
    ClippedPolyhedron left = below, right = below;
    ASSERT_TRUE(left.clip({{1.0, 0.0, 0.0}, 0.5}));
    ASSERT_TRUE(right.clip({{-1.0, 0.0, 0.0}, -0.5}));
    EXPECT_NEAR(left.moments(0).measure, 0.5, 1e-13);
    EXPECT_NEAR(right.moments(0).measure, 0.5, 1e-13);
  }

  TEST(ClippedPolyhedron, ManyCutsRecycleFaceLabels)
  {
    // 400 cuts x <= 1 - k / 1000, each removing the face of the previous
    // one: more cut faces than there are labels, so labels get recycled.
    // What is left is the unit tetrahedron without the corner x > 0.6, a
    // tetrahedron of side 0.4: volume (1 - 0.4^3) / 6, and ∫ x over it is
    // 1/24 - ∫ over the corner, which is 0.4^3 / 6 (0.6 + 0.4 / 4).
    ClippedPolyhedron polyhedron = tetrahedron(unit_tetrahedron);
    for (int k = 1; k <= 400; ++k)
      ASSERT_TRUE(polyhedron.clip({{1.0, 0.0, 0.0}, 1.0 - 0.001 * k}));
    EXPECT_LE(polyhedron.n_vertices(), 6);
    const Moments3 m      = polyhedron.moments(1);
    const double   corner = 0.4 * 0.4 * 0.4 / 6.0;
    EXPECT_NEAR(m.measure, 1.0 / 6.0 - corner, 1e-15);
    EXPECT_NEAR(m.first[0], 1.0 / 24.0 - corner * (0.6 + 0.1), 1e-15);
  }

  TEST(ClippedPolyhedron, TooManyVerticesIsALengthError)
  {
    // Planes tangent to the insphere of a tetrahedron in many directions
    // cut off ever more corners; a simple polyhedron with F faces has
    // 2 F - 4 vertices, so 80 planes need more than 128.
    const double      r = 1.0 / (3.0 + std::sqrt(3.0)); // insphere radius
    const Vector3     centre{r, r, r};
    ClippedPolyhedron polyhedron = tetrahedron(unit_tetrahedron);
    std::mt19937_64   random(18);
    auto              tangent = [&] {
      std::normal_distribution<double> normal;
      Vector3      n{normal(random), normal(random), normal(random)};
      const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (double &c : n)
        c /= length;
      return HalfSpace3{n,
                        n[0] * centre[0] + n[1] * centre[1] + n[2] * centre[2] +
                          r};
    };
    for (int i = 0; i < 30; ++i)
      ASSERT_TRUE(polyhedron.clip(tangent()));
    // Still a polytope between the ball and the tetrahedron.
    const double volume = polyhedron.moments(0).measure;
    EXPECT_GT(volume, 4.0 / 3.0 * std::acos(-1.0) * r * r * r);
    EXPECT_LT(volume, 1.0 / 6.0);
    EXPECT_THROW(
      {
        for (int i = 0; i < 200; ++i)
          polyhedron.clip(tangent());
      },
      std::length_error);
  }


  // ------------------------------------------------ half-spaces of cells

  TEST(HalfSpacesOfPolyhedron, OrientationFromTheCellNotFromTheLoops)
  {
    std::mt19937_64 random(19);
    for (int trial = 0; trial < 50; ++trial)
      {
        const auto corners   = box_corners(random_point(random, -1.0, 1.0),
                                         random_point(random, 0.1, 1.0),
                                         random_rotation(random));
        const auto reference = box_half_spaces(corners);
        const auto shuffled  = hexahedron_cell(corners, &random).half_spaces();
        ASSERT_EQ(shuffled.size(), 6u);
        for (int f = 0; f < 6; ++f)
          {
            const double length =
              std::sqrt(shuffled[f].normal[0] * shuffled[f].normal[0] +
                        shuffled[f].normal[1] * shuffled[f].normal[1] +
                        shuffled[f].normal[2] * shuffled[f].normal[2]);
            EXPECT_NEAR(length, 1.0, 1e-15);
            for (int d = 0; d < 3; ++d)
              EXPECT_NEAR(shuffled[f].normal[d], reference[f].normal[d], 1e-15);
            EXPECT_NEAR(shuffled[f].offset, reference[f].offset, 1e-14);
            // Outward: the corners are on or inside, the centre inside.
            for (const Vector3 &x : corners)
              EXPECT_LE(shuffled[f].normal[0] * x[0] +
                          shuffled[f].normal[1] * x[1] +
                          shuffled[f].normal[2] * x[2] - shuffled[f].offset,
                        1e-14);
          }
      }
  }

  TEST(HalfSpacesOfPolyhedron, SharedFaceGivesExactlyOppositeHalfSpaces)
  {
    // Two unit cubes side by side over 12 shared points (rotated, moved),
    // the OpenFOAM way: the shared face x = 1 is one loop, 1 2 8 7, listed
    // by both cells. Its two half-spaces are exact negatives, bit for bit;
    // with the loop reversed in one cell they agree to round-off.
    std::mt19937_64 random(20);
    const Matrix3   R = random_rotation(random);
    FaceCell        left, right;
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 3; ++i)
          {
            // Point index i + 3 (j + 2 k) at (i, j, k).
            const Vector3 x = apply(R,
                                    {static_cast<double>(i),
                                     static_cast<double>(j),
                                     static_cast<double>(k)});
            for (FaceCell *cell : {&left, &right})
              cell->points.insert(cell->points.end(),
                                  {x[0] + 1.0, x[1] - 2.0, x[2] + 3.0});
          }
    const std::vector<Index> shared{1, 4, 10, 7};
    left.add_face({0, 3, 4, 1});  // z = 0
    left.add_face({6, 7, 10, 9}); // z = 1
    left.add_face({0, 1, 7, 6});  // y = 0
    left.add_face({3, 9, 10, 4}); // y = 1
    left.add_face({0, 6, 9, 3});  // x = 0
    left.add_face(shared);        // x = 1
    right.add_face(shared);
    right.add_face({1, 4, 5, 2});
    right.add_face({7, 8, 11, 10});
    right.add_face({1, 2, 8, 7});
    right.add_face({4, 10, 11, 5});
    right.add_face({2, 5, 11, 8});

    const auto from_left = left.half_spaces(), from_right = right.half_spaces();
    for (int d = 0; d < 3; ++d)
      EXPECT_EQ(from_left[5].normal[d], -from_right[0].normal[d]);
    EXPECT_EQ(from_left[5].offset, -from_right[0].offset);

    FaceCell reversed = right;
    std::reverse(reversed.face_vertices.begin(),
                 reversed.face_vertices.begin() + 4);
    const auto from_reversed = reversed.half_spaces();
    for (int d = 0; d < 3; ++d)
      EXPECT_NEAR(from_reversed[0].normal[d], from_right[0].normal[d], 1e-15);
    EXPECT_NEAR(from_reversed[0].offset, from_right[0].offset, 1e-14);

    // Both cells are unit cubes: every vertex is inside or on every plane
    // of its cell, and the centre is half a unit inside.
    for (const auto *cell : {&left, &right})
      for (const HalfSpace3 &plane : cell->half_spaces())
        {
          double inside_most = 0.0;
          for (const Index v : cell->face_vertices)
            {
              const double *x        = &cell->points[3 * v];
              const double  distance = plane.normal[0] * x[0] +
                                      plane.normal[1] * x[1] +
                                      plane.normal[2] * x[2] - plane.offset;
              EXPECT_LE(distance, 1e-14);
              inside_most = std::min(inside_most, distance);
            }
          EXPECT_NEAR(inside_most, -1.0, 1e-14);
        }
  }

  TEST(HalfSpacesOfPolyhedron, WarpedFacesAndBadFaces)
  {
    // A unit cube whose top face is warped by 1e-6: every vertex stays
    // within 1e-6 of its face planes, normals are unit, the centre inside.
    auto corners = box_corners({0.5, 0.5, 0.5}, {0.5, 0.5, 0.5}, identity());
    corners[6][2] += 1e-6;
    const auto                              planes = box_half_spaces(corners);
    const std::array<std::array<int, 4>, 6> loops{{{0, 3, 2, 1},
                                                   {4, 5, 6, 7},
                                                   {0, 1, 5, 4},
                                                   {1, 2, 6, 5},
                                                   {2, 3, 7, 6},
                                                   {3, 0, 4, 7}}};
    for (int f = 0; f < 6; ++f)
      {
        for (int v : loops[f])
          {
            const Vector3 &x = corners[v];
            EXPECT_LE(std::abs(planes[f].normal[0] * x[0] +
                               planes[f].normal[1] * x[1] +
                               planes[f].normal[2] * x[2] - planes[f].offset),
                      1e-6);
          }
        EXPECT_LT(0.5 * (planes[f].normal[0] + planes[f].normal[1] +
                         planes[f].normal[2]) -
                    planes[f].offset,
                  -0.49);
      }

    FaceCell two_vertices     = hexahedron_cell(corners);
    two_vertices.face_offsets = {0, 2, 6, 10, 14, 18, 22};
    two_vertices.face_vertices.resize(22);
    EXPECT_THROW(two_vertices.half_spaces(), InputError);

    FaceCell collapsed = hexahedron_cell(corners);
    for (int d = 0; d < 3; ++d)
      for (int v : {1, 2, 3})
        collapsed.points[3 * v + d] =
          collapsed.points[d]; // bottom face -> one point
    EXPECT_THROW(collapsed.half_spaces(), InputError);

    FaceCell flat = hexahedron_cell(
      box_corners({0.5, 0.5, 0.5}, {0.5, 0.5, 0.0}, identity()));
    EXPECT_THROW(flat.half_spaces(), InputError);
  }


  // ------------------------------------------------ polygons

  namespace
  {
    std::vector<HalfSpace2>
    polygon_half_spaces(const std::vector<Vector2> &counter_clockwise)
    {
      std::vector<HalfSpace2> planes(counter_clockwise.size());
      half_spaces_of_polygon(counter_clockwise.data(),
                             static_cast<int>(counter_clockwise.size()),
                             planes.data());
      return planes;
    }

    Moments2
    clipped_triangle(const std::array<Vector2, 3>  &t,
                     const std::vector<HalfSpace2> &planes)
    {
      ClippedPolygon polygon;
      polygon.set_triangle(t[0], t[1], t[2]);
      for (const HalfSpace2 &plane : planes)
        if (!polygon.clip(plane))
          return {};
      return polygon.moments();
    }
  } // namespace

  TEST(ClippedPolygon, UnitTriangleAndSquareMomentsAreExact)
  {
    // Unit triangle: ∫1 = 1/2, ∫x = 1/6, ∫x^2 = 1/12, ∫xy = 1/24; clockwise
    // input is the same triangle.
    for (const bool reversed : {false, true})
      {
        ClippedPolygon polygon;
        if (reversed)
          polygon.set_triangle({0, 0}, {0, 1}, {1, 0});
        else
          polygon.set_triangle({0, 0}, {1, 0}, {0, 1});
        const Moments2 m = polygon.moments();
        EXPECT_NEAR(m.measure, 0.5, 1e-16);
        EXPECT_NEAR(m.first[0], 1.0 / 6.0, 1e-16);
        EXPECT_NEAR(m.first[1], 1.0 / 6.0, 1e-16);
        EXPECT_NEAR(m.second[0], 1.0 / 12.0, 1e-16);
        EXPECT_NEAR(m.second[1], 1.0 / 12.0, 1e-16);
        EXPECT_NEAR(m.second[2], 1.0 / 24.0, 1e-16);
      }
    // Square [2, 5] x [-1, 1] (clockwise input): area 6, ∫x = 21, ∫y = 0,
    // ∫x^2 = 78, ∫y^2 = 2, ∫xy = 0.
    const std::vector<Vector2> square{{2, -1}, {2, 1}, {5, 1}, {5, -1}};
    ClippedPolygon             polygon;
    polygon.set_polygon(square.data(), 4);
    const Moments2 m = polygon.moments();
    EXPECT_NEAR(m.measure, 6.0, 1e-14);
    EXPECT_NEAR(m.first[0], 21.0, 1e-13);
    EXPECT_NEAR(m.first[1], 0.0, 1e-14);
    EXPECT_NEAR(m.second[0], 78.0, 1e-13);
    EXPECT_NEAR(m.second[1], 2.0, 1e-14);
    EXPECT_NEAR(m.second[2], 0.0, 1e-13);
  }

  TEST(ClippedPolygon, MomentsMatchQuadratureOnFanTriangles)
  {
    std::mt19937_64                        random(21);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const SimplexQuadrature                rule = triangle_quadrature(2);
    for (int trial = 0; trial < 200; ++trial)
      {
        std::array<Vector2, 3> t;
        for (Vector2 &x : t)
          x = {3.0 * unit(random), 3.0 * unit(random)};
        if (std::abs(signed_area(t[0], t[1], t[2])) < 0.1)
          continue;
        // A rotated square in the middle.
        const double         angle = unit(random);
        std::vector<Vector2> square;
        for (int i = 0; i < 4; ++i)
          {
            const double phi = angle + 1.5707963267948966 * i;
            square.push_back({1.5 + std::cos(phi), 1.5 + std::sin(phi)});
          }
        ClippedPolygon polygon;
        polygon.set_triangle(t[0], t[1], t[2]);
        bool non_empty = true;
        for (const HalfSpace2 &plane : polygon_half_spaces(square))
          non_empty = non_empty && polygon.clip(plane);
        if (!non_empty)
          continue;
        const Moments2 m = polygon.moments();
        Moments2       quadrature;
        polygon.for_each_triangle(
          [&](const Vector2 &a, const Vector2 &b, const Vector2 &c) {
            const double area = signed_area(a, b, c);
            EXPECT_GE(area, -1e-15);
            for (int q = 0; q < rule.n_points; ++q)
              {
                const double *l = rule.barycentric + 3 * q;
                const double  x = l[0] * a[0] + l[1] * b[0] + l[2] * c[0];
                const double  y = l[0] * a[1] + l[1] * b[1] + l[2] * c[1];
                const double  w = area * rule.weights[q];
                quadrature.measure += w;
                quadrature.first[0] += w * x;
                quadrature.first[1] += w * y;
                quadrature.second[0] += w * x * x;
                quadrature.second[1] += w * y * y;
                quadrature.second[2] += w * x * y;
              }
          });
        EXPECT_NEAR(m.measure, quadrature.measure, 1e-14 * m.measure);
        for (int d = 0; d < 2; ++d)
          EXPECT_NEAR(m.first[d], quadrature.first[d], 1e-14 * 3.0 * m.measure);
        for (int s = 0; s < 3; ++s)
          EXPECT_NEAR(m.second[s],
                      quadrature.second[s],
                      1e-14 * 9.0 * m.measure);
      }
  }

  TEST(ClippedPolygon, QuadrantsPartitionATriangleExactly)
  {
    // The unit square in four quadrants; triangles with vertices inside,
    // some exactly on the lines x = 1/2, y = 1/2 or on the border.
    const std::vector<std::vector<Vector2>> quadrants{
      {{0, 0}, {0.5, 0}, {0.5, 0.5}, {0, 0.5}},
      {{0.5, 0}, {1, 0}, {1, 0.5}, {0.5, 0.5}},
      {{0, 0.5}, {0.5, 0.5}, {0.5, 1}, {0, 1}},
      {{0.5, 0.5}, {1, 0.5}, {1, 1}, {0.5, 1}}};
    std::mt19937_64                        random(22);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int trial = 0; trial < 300; ++trial)
      {
        std::array<Vector2, 3> t;
        for (Vector2 &x : t)
          for (double &c : x)
            c = trial % 2 == 1 && random() % 2 == 0 ?
                  0.5 * static_cast<double>(random() % 3) :
                  unit(random);
        const double area = std::abs(signed_area(t[0], t[1], t[2]));
        if (area < 1e-3)
          continue;
        double sum = 0.0, sum_x = 0.0;
        for (const auto &quadrant : quadrants)
          {
            const Moments2 part =
              clipped_triangle(t, polygon_half_spaces(quadrant));
            EXPECT_GE(part.measure, 0.0);
            sum += part.measure;
            sum_x += part.first[0];
          }
        ClippedPolygon whole;
        whole.set_triangle(t[0], t[1], t[2]);
        EXPECT_NEAR(sum, area, 1e-13 * area) << "trial " << trial;
        EXPECT_NEAR(sum_x, whole.moments(1).first[0], 1e-13 * area);
      }
  }

  TEST(ClippedPolygon, TouchingAlongEdgeOrVertexAndOwnEdgesAreExact)
  {
    const std::vector<Vector2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    const auto                 planes = polygon_half_spaces(square);
    // Along the edge x = 1, at the corner (1, 1), and wrapping the corner.
    EXPECT_EQ(
      clipped_triangle({{{1, 0.2}, {1, 0.9}, {1.7, 0.5}}}, planes).measure,
      0.0);
    EXPECT_EQ(
      clipped_triangle({{{1, 1}, {1.5, 1.2}, {1.2, 1.5}}}, planes).measure,
      0.0);
    EXPECT_EQ(
      clipped_triangle({{{1, 1}, {1.5, 0.9}, {0.9, 1.5}}}, planes).measure,
      0.0);
    // A triangle clipped by its own edges is unchanged.
    const std::array<Vector2, 3> t{{{0.1, 0.2}, {0.9, 0.3}, {0.4, 0.8}}};
    const std::vector<Vector2>   loop{t[0], t[1], t[2]};
    ClippedPolygon               polygon;
    polygon.set_triangle(t[0], t[1], t[2]);
    for (const HalfSpace2 &plane : polygon_half_spaces(loop))
      ASSERT_TRUE(polygon.clip(plane));
    EXPECT_EQ(polygon.n_vertices(), 3);
    EXPECT_NEAR(polygon.moments(0).measure,
                signed_area(t[0], t[1], t[2]),
                1e-16);
  }

  TEST(ClippedPolygon, MatchingMeshesOverlapOnlyTheirOwnCell)
  {
    // A rotated 3 x 3 grid of squares, each split into two triangles: every
    // triangle overlaps its own square by its whole area, the others by
    // exactly zero.
    const double angle = 0.7, c = std::cos(angle), s = std::sin(angle);
    auto         point = [&](int i, int j) {
      const double x = 0.25 * i, y = 0.25 * j;
      return Vector2{5.0 + c * x - s * y, -2.0 + s * x + c * y};
    };
    std::vector<std::vector<HalfSpace2>> squares;
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
        squares.push_back(polygon_half_spaces({point(i, j),
                                               point(i + 1, j),
                                               point(i + 1, j + 1),
                                               point(i, j + 1)}));
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
        for (const std::array<Vector2, 3> &t :
             {std::array<Vector2, 3>{point(i, j),
                                     point(i + 1, j),
                                     point(i + 1, j + 1)},
              std::array<Vector2, 3>{point(i, j),
                                     point(i + 1, j + 1),
                                     point(i, j + 1)}})
          {
            const double area = signed_area(t[0], t[1], t[2]);
            for (int q = 0; q < 9; ++q)
              {
                const double overlap = clipped_triangle(t, squares[q]).measure;
                if (q == i + 3 * j)
                  EXPECT_NEAR(overlap, area, 1e-14 * area);
                else
                  EXPECT_EQ(overlap, 0.0);
              }
          }
  }

  TEST(ClippedPolygon, BadPolygonIsAnInputError)
  {
    const std::vector<Vector2> segment{{0, 0}, {1, 0}};
    ClippedPolygon             polygon;
    EXPECT_THROW(polygon.set_polygon(segment.data(), 2), InputError);
    std::vector<Vector2> too_many(ClippedPolygon::max_vertices + 1,
                                  Vector2{0, 0});
    EXPECT_THROW(polygon.set_polygon(too_many.data(),
                                     static_cast<int>(too_many.size())),
                 InputError);
  }
} // namespace fsci::transfer::geometry
