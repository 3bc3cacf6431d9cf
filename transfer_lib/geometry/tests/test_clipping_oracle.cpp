// The double precision clipping against CGAL's exact constructions: for
// random pairs of cells, the measure of the clipped polytope equals the exact
// measure of the intersection (corefinement of Surface_mesh in 3D, Boolean
// set operations of Polygon_2 in 2D, both with the exact kernel) to 1e-12
// relative to the measure of the clipped cell.
#include "transfer_lib/geometry/clipping.hpp"
#include "transfer_lib/geometry/tests/geometry_test_support.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/convex_hull_3.h>
#include <array>
#include <gtest/gtest.h>
#include <iterator>
#include <random>
#include <vector>

namespace fsci::transfer::geometry
{
  namespace
  {
    using namespace test_support;
    using Kernel  = CGAL::Exact_predicates_exact_constructions_kernel;
    using Mesh    = CGAL::Surface_mesh<Kernel::Point_3>;
    namespace PMP = CGAL::Polygon_mesh_processing;

    constexpr double tolerance = 1e-12; // relative to the clipped cell
    constexpr int    n_pairs   = 200;

    // A closed triangle mesh from counter-clockwise (seen from outside)
    // polygonal faces; quadrilaterals are split along a diagonal.
    Mesh
    mesh_of(const std::vector<Vector3>          &points,
            const std::vector<std::vector<int>> &faces)
    {
      Mesh                            mesh;
      std::vector<Mesh::Vertex_index> handles;
      for (const Vector3 &x : points)
        handles.push_back(mesh.add_vertex(Kernel::Point_3(x[0], x[1], x[2])));
      for (const std::vector<int> &face : faces)
        for (std::size_t i = 1; i + 1 < face.size(); ++i)
          mesh.add_face(handles[face[0]],
                        handles[face[i]],
                        handles[face[i + 1]]);
      return mesh;
    }

    Mesh
    tetrahedron_mesh(std::array<Vector3, 4> t)
    {
      if (signed_volume(t[0], t[1], t[2], t[3]) < 0.0)
        std::swap(t[2], t[3]);
      return mesh_of({t.begin(), t.end()},
                     {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
    }

    Mesh
    hexahedron_mesh(const std::array<Vector3, 8> &corners)
    {
      return mesh_of({corners.begin(), corners.end()},
                     {{0, 3, 2, 1},
                      {4, 5, 6, 7},
                      {0, 1, 5, 4},
                      {1, 2, 6, 5},
                      {2, 3, 7, 6},
                      {3, 0, 4, 7}});
    }

    Mesh
    prism_mesh(const std::array<Vector3, 6> &corners)
    {
      return mesh_of(
        {corners.begin(), corners.end()},
        {{0, 2, 1}, {3, 4, 5}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}});
    }

    double
    exact_intersection_volume(Mesh first, Mesh second)
    {
      Mesh       intersection;
      const bool valid =
        PMP::corefine_and_compute_intersection(first, second, intersection);
      EXPECT_TRUE(valid);
      if (intersection.number_of_faces() == 0)
        return 0.0;
      return CGAL::to_double(PMP::volume(intersection));
    }

    FaceCell
    tetrahedron_cell(const std::array<Vector3, 4> &t)
    {
      FaceCell cell;
      for (const Vector3 &x : t)
        cell.points.insert(cell.points.end(), x.begin(), x.end());
      // Orientation of the loops does not matter to half_spaces_of_polyhedron.
      cell.add_face({0, 1, 2});
      cell.add_face({0, 1, 3});
      cell.add_face({0, 2, 3});
      cell.add_face({1, 2, 3});
      return cell;
    }

    // A box of random size and rotation near the centre of the unit cube.
    std::array<Vector3, 8>
    random_box(std::mt19937_64 &random)
    {
      std::uniform_real_distribution<double> size(0.15, 0.35);
      return box_corners(random_point(random, 0.4, 0.6),
                         {size(random), size(random), size(random)},
                         random_rotation(random));
    }

    template <typename Polytope>
    double
    clipped_volume(Polytope polytope, const std::vector<HalfSpace3> &planes)
    {
      for (const HalfSpace3 &plane : planes)
        if (!polytope.clip(plane))
          return 0.0;
      return polytope.moments(0).measure;
    }

    double
    clipped_tetrahedron_volume(const std::array<Vector3, 4>  &t,
                               const std::vector<HalfSpace3> &planes)
    {
      ClippedPolyhedron polyhedron;
      polyhedron.set_tetrahedron(t[0], t[1], t[2], t[3]);
      return clipped_volume(polyhedron, planes);
    }
  } // namespace

  TEST(ClippingOracle, TetrahedronAgainstTetrahedron)
  {
    std::mt19937_64 random(1);
    int             n_overlapping = 0;
    for (int pair = 0; pair < n_pairs; ++pair)
      {
        const auto   first  = random_tetrahedron(random, 0.0, 1.0);
        const auto   second = random_tetrahedron(random, 0.0, 1.0);
        const double exact =
          exact_intersection_volume(tetrahedron_mesh(first),
                                    tetrahedron_mesh(second));
        const double clipped =
          clipped_tetrahedron_volume(first,
                                     tetrahedron_cell(second).half_spaces());
        const double scale =
          std::abs(signed_volume(first[0], first[1], first[2], first[3]));
        EXPECT_LE(relative_difference(clipped, exact, scale), tolerance)
          << "pair " << pair << ": clipped " << clipped << ", exact " << exact;
        n_overlapping += exact > 0.0;
      }
    // The pairs must exercise real cuts, not only empty overlaps.
    EXPECT_GE(n_overlapping, n_pairs / 2);
  }

  TEST(ClippingOracle, TetrahedronAgainstRotatedHexahedron)
  {
    std::mt19937_64 random(2);
    int             n_overlapping = 0;
    for (int pair = 0; pair < n_pairs; ++pair)
      {
        const auto   tetrahedron = random_tetrahedron(random, 0.1, 0.9);
        const auto   box         = random_box(random);
        const double exact =
          exact_intersection_volume(tetrahedron_mesh(tetrahedron),
                                    hexahedron_mesh(box));
        const double scale = std::abs(signed_volume(
          tetrahedron[0], tetrahedron[1], tetrahedron[2], tetrahedron[3]));

        // The tetrahedron clipped by the box (faces oriented at random) ...
        const double clipped = clipped_tetrahedron_volume(
          tetrahedron, hexahedron_cell(box, &random).half_spaces());
        EXPECT_LE(relative_difference(clipped, exact, scale), tolerance)
          << "pair " << pair << ": clipped " << clipped << ", exact " << exact;

        // ... and the box clipped by the tetrahedron.
        ClippedPolyhedron hexahedron;
        hexahedron.set_hexahedron(box);
        const double reverse =
          clipped_volume(hexahedron,
                         tetrahedron_cell(tetrahedron).half_spaces());
        EXPECT_LE(relative_difference(reverse, exact, scale), tolerance)
          << "pair " << pair << ": clipped box " << reverse << ", exact "
          << exact;
        n_overlapping += exact > 0.0;
      }
    EXPECT_GE(n_overlapping, n_pairs / 2);
  }

  TEST(ClippingOracle, TetrahedronWithVerticesOnTheBoxPlanes)
  {
    // The degenerate cases of a structured fluid mesh: the box
    // [1/4, 3/4]^3 and tetrahedra whose coordinates are often exactly 1/4,
    // 1/2 or 3/4, so that their vertices, edges and faces lie on the box's
    // planes, and some only touch the box.
    std::mt19937_64                        random(8);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const auto                             box =
      box_corners({0.5, 0.5, 0.5}, {0.25, 0.25, 0.25}, identity());
    const auto planes        = box_half_spaces(box);
    int        n_overlapping = 0, n_empty = 0;
    for (int pair = 0; pair < n_pairs; ++pair)
      {
        std::array<Vector3, 4> t;
        do
          for (Vector3 &x : t)
            for (double &c : x)
              c = random() % 3 != 0 ? 0.25 * static_cast<double>(random() % 5) :
                                      unit(random);
        while (std::abs(signed_volume(t[0], t[1], t[2], t[3])) < 1e-3);
        const double exact =
          exact_intersection_volume(tetrahedron_mesh(t), hexahedron_mesh(box));
        const double clipped = clipped_tetrahedron_volume(t, planes);
        const double scale   = std::abs(signed_volume(t[0], t[1], t[2], t[3]));
        EXPECT_LE(relative_difference(clipped, exact, scale), tolerance)
          << "pair " << pair << ": clipped " << clipped << ", exact " << exact;
        // No overlap (disjoint, or touching only) must be no overlap, not a
        // sliver.
        if (exact == 0.0)
          {
            EXPECT_EQ(clipped, 0.0) << "pair " << pair;
            ++n_empty;
          }
        n_overlapping += exact > 0.0;
      }
    EXPECT_GE(n_overlapping, n_pairs / 4);
    EXPECT_GE(n_empty, 1);
  }

  TEST(ClippingOracle, TetrahedronSharingCornersWithRotatedBox)
  {
    // Tetrahedra with some vertices at corners of a rotated box: shared
    // vertices, edges along the box's edges and faces in its face planes,
    // all only up to the rounding of the rotated coordinates.
    std::mt19937_64 random(9);
    int             n_overlapping = 0;
    for (int pair = 0; pair < n_pairs; ++pair)
      {
        const auto box    = random_box(random);
        const auto planes = hexahedron_cell(box, &random).half_spaces();
        std::array<Vector3, 4> t;
        do
          for (Vector3 &x : t)
            x = random() % 2 == 0 ? box[random() % 8] :
                                    random_point(random, 0.0, 1.0);
        while (std::abs(signed_volume(t[0], t[1], t[2], t[3])) < 1e-3);
        const double exact =
          exact_intersection_volume(tetrahedron_mesh(t), hexahedron_mesh(box));
        const double clipped = clipped_tetrahedron_volume(t, planes);
        const double scale   = std::abs(signed_volume(t[0], t[1], t[2], t[3]));
        EXPECT_LE(relative_difference(clipped, exact, scale), tolerance)
          << "pair " << pair << ": clipped " << clipped << ", exact " << exact;
        n_overlapping += exact > 0.0;
      }
    EXPECT_GE(n_overlapping, n_pairs / 2);
  }

  TEST(ClippingOracle, PrismAgainstTetrahedron)
  {
    std::mt19937_64 random(3);
    int             n_overlapping = 0;
    for (int pair = 0; pair < n_pairs; ++pair)
      {
        // A triangle extruded along a random direction.
        std::array<Vector3, 6> prism;
        std::array<Vector3, 3> base;
        while (true)
          {
            for (Vector3 &x : base)
              x = random_point(random, 0.1, 0.7);
            const Vector3 e1 = {base[1][0] - base[0][0],
                                base[1][1] - base[0][1],
                                base[1][2] - base[0][2]};
            const Vector3 e2 = {base[2][0] - base[0][0],
                                base[2][1] - base[0][1],
                                base[2][2] - base[0][2]};
            const Vector3 area{e1[1] * e2[2] - e1[2] * e2[1],
                               e1[2] * e2[0] - e1[0] * e2[2],
                               e1[0] * e2[1] - e1[1] * e2[0]};
            if (std::sqrt(area[0] * area[0] + area[1] * area[1] +
                          area[2] * area[2]) > 0.05)
              break;
          }
        const Vector3 lift = random_point(random, -0.3, 0.3);
        for (int i = 0; i < 3; ++i)
          {
            prism[i] = base[i];
            for (int d = 0; d < 3; ++d)
              prism[i + 3][d] = base[i][d] + lift[d];
          }
        const double height_check =
          std::abs(signed_volume(prism[0], prism[1], prism[2], prism[3]));
        if (height_check < 1e-3)
          {
            --pair;
            continue;
          }
        const auto tetrahedron = random_tetrahedron(random, 0.1, 0.9);

        // prism_mesh wants counter-clockwise loops seen from outside: the
        // gmsh order is positive when the lift points above the base.
        std::array<Vector3, 6> oriented = prism;
        if (signed_volume(prism[0], prism[1], prism[2], prism[3]) < 0.0)
          {
            std::swap(oriented[1], oriented[2]);
            std::swap(oriented[4], oriented[5]);
          }
        const double exact =
          exact_intersection_volume(prism_mesh(oriented),
                                    tetrahedron_mesh(tetrahedron));
        ClippedPolyhedron polyhedron;
        polyhedron.set_prism(prism);
        const double clipped =
          clipped_volume(polyhedron,
                         tetrahedron_cell(tetrahedron).half_spaces());
        const double scale = 6.0 * height_check / 2.0; // prism volume
        EXPECT_LE(relative_difference(clipped, exact, scale), tolerance)
          << "pair " << pair << ": clipped " << clipped << ", exact " << exact;
        n_overlapping += exact > 0.0;
      }
    EXPECT_GE(n_overlapping, n_pairs / 2);
  }

  TEST(ClippingOracle, TetrahedronAgainstConvexHull)
  {
    std::mt19937_64 random(4);
    int             n_overlapping = 0;
    for (int pair = 0; pair < n_pairs; ++pair)
      {
        // The convex hull of 8 to 24 random points: triangular faces of
        // many orientations, up to about 40 half-spaces.
        const int n_points = 8 + static_cast<int>(random() % 17);
        std::vector<Kernel::Point_3> points;
        for (int i = 0; i < n_points; ++i)
          {
            const Vector3 x = random_point(random, 0.2, 0.8);
            points.emplace_back(x[0], x[1], x[2]);
          }
        Mesh hull;
        CGAL::convex_hull_3(points.begin(), points.end(), hull);

        FaceCell cell;
        for (Mesh::Vertex_index v : hull.vertices())
          {
            const Kernel::Point_3 &p = hull.point(v);
            // Hull vertices are input points: their coordinates are doubles.
            cell.points.insert(cell.points.end(),
                               {CGAL::to_double(p.x()),
                                CGAL::to_double(p.y()),
                                CGAL::to_double(p.z())});
          }
        for (Mesh::Face_index f : hull.faces())
          {
            std::vector<Index> loop;
            for (Mesh::Vertex_index v :
                 CGAL::vertices_around_face(hull.halfedge(f), hull))
              loop.push_back(static_cast<Index>(v.idx()));
            cell.add_face(loop);
          }

        const auto   tetrahedron = random_tetrahedron(random, 0.0, 1.0);
        const double exact =
          exact_intersection_volume(tetrahedron_mesh(tetrahedron), hull);
        const double clipped =
          clipped_tetrahedron_volume(tetrahedron, cell.half_spaces());
        const double scale = std::abs(signed_volume(
          tetrahedron[0], tetrahedron[1], tetrahedron[2], tetrahedron[3]));
        EXPECT_LE(relative_difference(clipped, exact, scale), tolerance)
          << "pair " << pair << " (" << n_points << " hull points): clipped "
          << clipped << ", exact " << exact;
        n_overlapping += exact > 0.0;
      }
    EXPECT_GE(n_overlapping, n_pairs / 2);
  }


  // ---------------------------------------------------------------- 2D

  namespace
  {
    using Polygon          = CGAL::Polygon_2<Kernel>;
    using PolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;

    Polygon
    exact_polygon(const std::vector<Vector2> &vertices)
    {
      Polygon polygon;
      for (const Vector2 &x : vertices)
        polygon.push_back(Kernel::Point_2(x[0], x[1]));
      if (polygon.is_clockwise_oriented())
        polygon.reverse_orientation();
      return polygon;
    }

    double
    exact_intersection_area(const std::vector<Vector2> &first,
                            const std::vector<Vector2> &second)
    {
      std::vector<PolygonWithHoles> pieces;
      CGAL::intersection(exact_polygon(first),
                         exact_polygon(second),
                         std::back_inserter(pieces));
      Kernel::FT area = 0;
      for (const PolygonWithHoles &piece : pieces)
        {
          area += piece.outer_boundary().area();
          for (auto hole = piece.holes_begin(); hole != piece.holes_end();
               ++hole)
            area += hole->area(); // holes are clockwise: negative area
        }
      return CGAL::to_double(area);
    }

    std::vector<Vector2>
    random_triangle(std::mt19937_64 &random)
    {
      std::uniform_real_distribution<double> coordinate(0.0, 1.0);
      while (true)
        {
          std::vector<Vector2> t(3);
          for (Vector2 &x : t)
            x = {coordinate(random), coordinate(random)};
          if (std::abs(signed_area(t[0], t[1], t[2])) > 0.02)
            return t;
        }
    }

    // Counter-clockwise convex hull (exact predicates) of random points.
    std::vector<Vector2>
    random_convex_polygon(std::mt19937_64 &random, int n_points)
    {
      std::uniform_real_distribution<double> coordinate(0.1, 0.9);
      std::vector<Kernel::Point_2>           points, hull;
      for (int i = 0; i < n_points; ++i)
        points.emplace_back(coordinate(random), coordinate(random));
      CGAL::convex_hull_2(points.begin(),
                          points.end(),
                          std::back_inserter(hull));
      std::vector<Vector2> polygon;
      for (const Kernel::Point_2 &p : hull)
        polygon.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y())});
      return polygon;
    }

    // A convex quadrilateral: a rotated rectangle with its corners moved a
    // little (kept convex).
    std::vector<Vector2>
    random_quadrilateral(std::mt19937_64 &random)
    {
      std::uniform_real_distribution<double> unit(0.0, 1.0);
      while (true)
        {
          const double angle = 6.283185307179586 * unit(random);
          const double c = std::cos(angle), s = std::sin(angle);
          const double a           = 0.15 + 0.25 * unit(random),
                       b           = 0.15 + 0.25 * unit(random);
          const double signs[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
          std::vector<Vector2> quad(4);
          for (int i = 0; i < 4; ++i)
            {
              const double x = signs[i][0] * a + 0.05 * (unit(random) - 0.5);
              const double y = signs[i][1] * b + 0.05 * (unit(random) - 0.5);
              quad[i]        = {0.5 + c * x - s * y, 0.5 + s * x + c * y};
            }
          bool convex = true;
          for (int i = 0; i < 4; ++i)
            convex =
              convex &&
              signed_area(quad[i], quad[(i + 1) % 4], quad[(i + 2) % 4]) > 0.0;
          if (convex)
            return quad;
        }
    }

    double
    clipped_triangle_area(const std::vector<Vector2> &triangle,
                          const std::vector<Vector2> &convex)
    {
      double twice_area = 0.0;
      for (std::size_t i = 0; i < convex.size(); ++i)
        {
          const Vector2 &p = convex[i], &q = convex[(i + 1) % convex.size()];
          twice_area += p[0] * q[1] - p[1] * q[0];
        }
      std::vector<Vector2> counter_clockwise = convex;
      if (twice_area < 0.0)
        counter_clockwise.assign(convex.rbegin(), convex.rend());
      std::vector<HalfSpace2> planes(counter_clockwise.size());
      half_spaces_of_polygon(counter_clockwise.data(),
                             static_cast<int>(counter_clockwise.size()),
                             planes.data());
      ClippedPolygon polygon;
      polygon.set_triangle(triangle[0], triangle[1], triangle[2]);
      for (const HalfSpace2 &plane : planes)
        if (!polygon.clip(plane))
          return 0.0;
      return polygon.moments(0).measure;
    }

    template <typename MakeOther>
    void
    check_triangles_against(std::mt19937_64 &random, MakeOther &&make_other)
    {
      int n_overlapping = 0;
      for (int pair = 0; pair < n_pairs; ++pair)
        {
          const std::vector<Vector2> triangle = random_triangle(random);
          const std::vector<Vector2> other    = make_other();
          const double exact   = exact_intersection_area(triangle, other);
          const double clipped = clipped_triangle_area(triangle, other);
          const double scale =
            std::abs(signed_area(triangle[0], triangle[1], triangle[2]));
          EXPECT_LE(relative_difference(clipped, exact, scale), tolerance)
            << "pair " << pair << ": clipped " << clipped << ", exact "
            << exact;
          n_overlapping += exact > 0.0;
        }
      EXPECT_GE(n_overlapping, n_pairs / 2);
    }
  } // namespace

  TEST(ClippingOracle, TriangleAgainstTriangle)
  {
    std::mt19937_64 random(5);
    check_triangles_against(random, [&] { return random_triangle(random); });
  }

  TEST(ClippingOracle, TriangleAgainstQuadrilateral)
  {
    std::mt19937_64 random(6);
    check_triangles_against(random,
                            [&] { return random_quadrilateral(random); });
  }

  TEST(ClippingOracle, TriangleAgainstConvexPolygon)
  {
    std::mt19937_64 random(7);
    check_triangles_against(random, [&] {
      return random_convex_polygon(random, 5 + static_cast<int>(random() % 20));
    });
  }
} // namespace fsci::transfer::geometry
