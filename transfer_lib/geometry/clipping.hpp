// Narrow phase of the intersection: convex clipping by half-spaces in double
// precision, and exact integration of polynomials on the clipped polytopes.
//
// The hot path of the transfer: a solid cell (triangle or tetrahedron) is
// clipped by the half-spaces of a convex fluid cell, and the moments of the
// result give the exact integrals of products of linear functions on it.
// CGAL's exact constructions are the test oracle for these routines, not
// their implementation.
#pragma once

#include <array>
#include <cstdint>

namespace fsci::transfer::geometry
{
  using Vector2 = std::array<double, 2>;
  using Vector3 = std::array<double, 3>;

  // { x : normal · x <= offset }. The normal need not be of unit length.
  struct HalfSpace2
  {
    Vector2 normal;
    double  offset;
  };
  struct HalfSpace3
  {
    Vector3 normal;
    double  offset;
  };

  // Integrals of 1, x_i and x_i x_j over a region: the exact integral of any
  // product of two affine functions follows from them.
  // second = {xx, yy, zz, xy, xz, yz} in 3D and {xx, yy, xy} in 2D.
  struct Moments2
  {
    double                measure = 0.0;
    std::array<double, 2> first{};
    std::array<double, 3> second{};
  };
  struct Moments3
  {
    double                measure = 0.0;
    std::array<double, 3> first{};
    std::array<double, 6> second{};
  };

  // A convex polygon that starts as a triangle or a convex polygon and is cut
  // by half-spaces. Fixed capacity, no allocation: a triangle clipped by the
  // half-spaces of a convex polygon with at most max_vertices - 3 sides fits.
  class ClippedPolygon
  {
  public:
    static constexpr int max_vertices = 64;

    void
    set_triangle(const Vector2 &a, const Vector2 &b, const Vector2 &c);
    // Counter-clockwise convex polygon with n <= max_vertices vertices.
    void
    set_polygon(const Vector2 *vertices, int n);

    // Keeps the part inside `half_space`. Returns false once empty.
    // Vertices within `tolerance` (relative to the polygon's size) of the
    // line count as on it, so shared edges produce no slivers.
    bool
    clip(const HalfSpace2 &half_space);

    bool
    empty() const;
    int
    n_vertices() const;
    const Vector2 &
    vertex(int i) const;

    // Moments up to order `order` (0: area only; 1: and first; 2: and second).
    Moments2
    moments(int order = 2) const;

    // Fan triangulation, for quadrature of integrands of higher degree.
    template <typename Callback>
    void
    for_each_triangle(Callback &&callback) const
    {
      for (int i = 1; i + 1 < count; ++i)
        callback(points[0], points[i], points[i + 1]);
    }

  private:
    std::array<Vector2, max_vertices> points{};
    int                               count = 0;
  };

  // A convex polyhedron that starts as a tetrahedron (or a hexahedron or prism
  // with planar faces) and is cut by half-spaces. Stored as a graph in which
  // every vertex has three neighbours (a simple polyhedron), which plane cuts
  // keep simple; fixed capacity, no allocation in clip().
  class ClippedPolyhedron
  {
  public:
    static constexpr int max_vertices = 128;

    void
    set_tetrahedron(const Vector3 &a,
                    const Vector3 &b,
                    const Vector3 &c,
                    const Vector3 &d);
    // gmsh/VTK node ordering; faces must be planar.
    void
    set_hexahedron(const std::array<Vector3, 8> &vertices);
    void
    set_prism(const std::array<Vector3, 6> &vertices);

    // Keeps the part inside `half_space`. Returns false once empty.
    bool
    clip(const HalfSpace3 &half_space);

    bool
    empty() const;
    int
    n_vertices() const;
    const Vector3 &
    vertex(int i) const;

    // Moments up to order `order`, exact up to round-off.
    Moments3
    moments(int order = 2) const;

    // Decomposes the polyhedron into tetrahedra (one per face triangle of a
    // fan, joined to a vertex), for quadrature of integrands of higher degree.
    template <typename Callback>
    void
    for_each_tetrahedron(Callback &&callback) const;

  private:
    struct Vertex
    {
      Vector3                 position;
      std::array<std::int16_t, 3> neighbours; // counter-clockwise seen from outside
    };
    std::array<Vertex, max_vertices> vertices{};
    int                              count = 0;

    // Face loops: calls callback(first, previous, current) for each triangle
    // of a fan over every face, as vertex indices.
    template <typename Callback>
    void
    for_each_face_triangle(Callback &&callback) const;
  };

  // The half-spaces whose intersection is a convex polygon (counter-clockwise
  // vertices) or a convex polyhedron given by its face loops; the orientation
  // of each face is taken from a point strictly inside (the vertex mean).
  // Returns the number written to `half_spaces`.
  int
  half_spaces_of_polygon(const Vector2 *vertices, int n, HalfSpace2 *half_spaces);

  // Quadrature on simplices, exact for polynomials up to `degree` (<= 8).
  // Points in barycentric coordinates; weights sum to 1 (multiply by measure).
  struct SimplexQuadrature
  {
    int                      n_points = 0;
    const double            *barycentric = nullptr; // (dim + 1) * n_points
    const double            *weights     = nullptr;
  };
  SimplexQuadrature
  triangle_quadrature(int degree);
  SimplexQuadrature
  tetrahedron_quadrature(int degree);

  // Signed measures.
  double
  signed_area(const Vector2 &a, const Vector2 &b, const Vector2 &c);
  double
  signed_volume(const Vector3 &a,
                const Vector3 &b,
                const Vector3 &c,
                const Vector3 &d);
} // namespace fsci::transfer::geometry
