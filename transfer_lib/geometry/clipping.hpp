// Narrow phase of the intersection: convex clipping by half-spaces in double
// precision, and exact integration of polynomials on the clipped polytopes.
//
// The hot path of the transfer: a solid cell (triangle or tetrahedron) is
// clipped by the half-spaces of a convex fluid cell, and the moments of the
// result give the exact integrals of products of linear functions on it.
// CGAL's exact constructions are the test oracle for these routines, not
// their implementation.
//
// Tolerance. A vertex whose signed distance to a clipping plane is within
//   1e-14 * extent + 8 * machine epsilon * magnitude
// (extent: largest side of the bounding box of the polytope as it was set;
// magnitude: largest absolute coordinate of it; the second term covers the
// rounding of the distance itself) counts as lying on the plane, and a vertex
// on the plane is kept. Hence a polytope clipped by a plane through one of
// its faces is unchanged on one side and empty on the other, and polytopes
// that only touch along a face, an edge or a vertex have an intersection of
// measure exactly zero: no slivers, no gaps, no double counting.
#pragma once

#include "transfer_lib/mesh/mesh.hpp"

#include <array>
#include <cstdint>

namespace fsci::transfer::geometry
{
  using Vector2 = std::array<double, 2>;
  using Vector3 = std::array<double, 3>;

  // The vector algebra that the clipping, the cell maps of the projection and
  // the surface geometry of the mortar share.
  inline double
  dot(const Vector3 &a, const Vector3 &b)
  {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  }
  inline Vector3
  cross(const Vector3 &a, const Vector3 &b)
  {
    return {a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0]};
  }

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
  // by half-spaces (Sutherland–Hodgman on one convex loop). Fixed capacity, no
  // allocation: a triangle clipped by the half-spaces of a convex polygon with
  // at most max_vertices - 3 sides fits.
  class ClippedPolygon
  {
  public:
    static constexpr int max_vertices = 64;

    // Either orientation; stored counter-clockwise.
    void
    set_triangle(const Vector2 &a, const Vector2 &b, const Vector2 &c);
    // Convex polygon with 3 <= n <= max_vertices vertices (throws InputError
    // otherwise), either orientation; stored counter-clockwise.
    void
    set_polygon(const Vector2 *vertices, int n);

    // Keeps the part inside `half_space`. Returns false once empty.
    // Vertices within the tolerance (see the top of this file) of the line
    // count as on it and are kept, so shared edges produce no slivers.
    // Throws std::length_error if the result would exceed max_vertices.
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

    // Fan triangulation (counter-clockwise triangles), for quadrature of
    // integrands of higher degree.
    template <typename Callback>
    void
    for_each_triangle(Callback &&callback) const
    {
      for (int i = 1; i + 1 < count; ++i)
        callback(points[0], points[i], points[i + 1]);
    }

  private:
    std::array<Vector2, max_vertices> points{};
    int                               count            = 0;
    double                            tolerance_length = 0.0;

    void
    set_tolerance();
  };

  // A convex polyhedron that starts as a tetrahedron (or a hexahedron or prism
  // with planar faces) and is cut by half-spaces. Stored as a graph in which
  // every vertex has three neighbours (a simple polyhedron), which plane cuts
  // keep simple; fixed capacity, no allocation in clip().
  //
  // A cut drops the vertices outside, puts a new vertex on every edge from a
  // kept vertex to a dropped one, and links the new vertices around the new
  // face. A kept vertex on the plane gets new vertices at its own position:
  // edges of length zero, which carry no measure and keep every vertex at
  // three neighbours.
  class ClippedPolyhedron
  {
  public:
    static constexpr int max_vertices = 128;

    // Either orientation.
    void
    set_tetrahedron(const Vector3 &a,
                    const Vector3 &b,
                    const Vector3 &c,
                    const Vector3 &d);
    // gmsh/VTK node ordering, either orientation. Faces must be planar: the
    // moments treat every face as a fan from one of its vertices, which is
    // only well defined for a planar face (warping at round-off is harmless).
    // Non-planar cells are meant to be split into tetrahedra first.
    void
    set_hexahedron(const std::array<Vector3, 8> &vertices);
    void
    set_prism(const std::array<Vector3, 6> &vertices);

    // Keeps the part inside `half_space`. Returns false once empty.
    // Throws std::length_error if the vertices (kept, and new ones before the
    // outside ones are dropped) would exceed max_vertices. A simple
    // polyhedron with F faces has 2 F - 4 vertices: a tetrahedron cut by the
    // planes of a hexahedron has at most 16, plus the zero-length edges of
    // vertices on the planes. After the exception the polyhedron must be set
    // again.
    bool
    clip(const HalfSpace3 &half_space);

    bool
    empty() const;
    int
    n_vertices() const;
    const Vector3 &
    vertex(int i) const;

    // Moments up to order `order` (0: volume only; 1: and first; 2: and
    // second), exact up to round-off: a sum of exact tetrahedron moments over
    // the cones from vertex 0 to the fan-triangulated faces.
    Moments3
    moments(int order = 2) const;

    // Decomposes the polyhedron into positively oriented tetrahedra: vertex 0
    // joined to the fan triangles of every face that does not contain it.
    // Calls callback(apex, a, b, c) with the four positions.
    template <typename Callback>
    void
    for_each_tetrahedron(Callback &&callback) const
    {
      for_each_face_triangle([&](int first, int previous, int current) {
        callback(vertices[0].position,
                 vertices[first].position,
                 vertices[previous].position,
                 vertices[current].position);
      });
    }

  private:
    // The neighbours are ordered clockwise seen from outside: walking a face
    // counter-clockwise (seen from outside), one arrives at a vertex from
    // neighbours[j] and leaves it towards neighbours[(j + 1) % 3].
    // back_slots[k] is the slot of this vertex among the neighbours of
    // neighbours[k], so that walks never search; faces[k] is the label of
    // the face that holds the directed edge to neighbours[k]. Indices and
    // labels fit in a byte.
    struct Vertex
    {
      Vector3                     position;
      std::array<std::uint8_t, 3> neighbours;
      std::array<std::uint8_t, 3> back_slots;
      std::array<std::uint8_t, 3> faces;
    };
    static_assert(max_vertices <= 256, "vertex indices are stored as bytes");
    std::array<Vertex, max_vertices> vertices{};
    int                              count            = 0;
    double                           tolerance_length = 0.0;

    // Face labels handed out so far; labels no face uses any more are
    // recycled when all 256 are taken.
    static constexpr int max_labels = 256;
    int                  n_labels   = 0;

    // Sets a standard cell from its corners and the neighbours, back slots
    // and face labels of each corner (9 bytes).
    void
    set_cell(const Vector3                     *corners,
             int                                n_corners,
             const std::array<std::uint8_t, 9> *links,
             int                                n_faces);
    void
    set_tolerance();
    // Renumbers the face labels in use from 0.
    void
    compact_labels();

    // Calls callback(first, previous, current), as vertex indices, for each
    // triangle of the fan (from its first vertex) over every face that does
    // not contain vertex 0; each triangle is counter-clockwise seen from
    // outside. The faces through vertex 0 are exactly those whose walk starts
    // at vertex 0, because vertex 0 is visited first.
    template <typename Callback>
    void
    for_each_face_triangle(Callback &&callback) const
    {
      // Bit k of visited[v]: the directed edge from v to neighbours[k] has
      // been walked (every directed edge lies on exactly one face).
      std::array<std::uint8_t, max_vertices> visited;
      for (int v = 0; v < count; ++v)
        visited[v] = 0;
      for (int start = 0; start < count; ++start)
        for (int k = 0; k < 3; ++k)
          {
            if (visited[start] & (1u << k))
              continue;
            visited[start] |= static_cast<std::uint8_t>(1u << k);
            int current      = vertices[start].neighbours[k];
            int arrived_from = vertices[start].back_slots[k];
            int fan_previous = -1;
            while (current != start)
              {
                const Vertex &here = vertices[current];
                const int leaving  = arrived_from == 2 ? 0 : arrived_from + 1;
                visited[current] |= static_cast<std::uint8_t>(1u << leaving);
                if (start != 0 && fan_previous >= 0)
                  callback(start, fan_previous, current);
                fan_previous = current;
                arrived_from = here.back_slots[leaving];
                current      = here.neighbours[leaving];
              }
          }
    }
  };

  // The half-spaces whose intersection is a convex polygon (counter-clockwise
  // vertices). Returns the number written to `half_spaces` (n).
  int
  half_spaces_of_polygon(const Vector2 *vertices,
                         int            n,
                         HalfSpace2    *half_spaces);

  // The half-spaces whose intersection is a convex polyhedral cell given the
  // OpenFOAM way: the cell is the list of faces
  //   cell_faces[0 .. n_faces),
  // face f has the vertex loop
  //   face_vertices[face_offsets[f] .. face_offsets[f + 1]),
  // and point p has the coordinates points[3 p .. 3 p + 3). Faces may be
  // oriented either way and slightly warped: each plane goes through the
  // face centre (mean of its vertices) with the normal of the face area
  // vector (sum of the cross products of the triangle fan around the centre),
  // of unit length, oriented so that the mean of the cell's face vertices is
  // inside. The same face seen from its two cells (the same vertex loop,
  // as OpenFOAM stores it once) gives two exactly opposite half-spaces. Writes
  // n_faces half-spaces and returns n_faces; throws InputError for a face with
  // fewer than three vertices or zero area, or a cell whose centre lies on one
  // of its face planes.
  int
  half_spaces_of_polyhedron(const double *points,
                            const Index  *face_offsets,
                            const Index  *face_vertices,
                            const Index  *cell_faces,
                            int           n_faces,
                            HalfSpace3   *half_spaces);

  // Quadrature on simplices, exact for polynomials up to `degree` (0 <= degree
  // <= 8, InputError otherwise): the conical product of Gauss–Legendre rules
  // (collapsed coordinates), whose nodes are computed once at first use.
  // Points in barycentric coordinates; weights sum to 1 (multiply by measure).
  struct SimplexQuadrature
  {
    int           n_points    = 0;
    const double *barycentric = nullptr; // (dim + 1) * n_points
    const double *weights     = nullptr;
  };
  SimplexQuadrature
  triangle_quadrature(int degree);
  SimplexQuadrature
  tetrahedron_quadrature(int degree);

  // Signed measures: positive for a counter-clockwise triangle and for a
  // tetrahedron with (b - a) · ((c - a) × (d - a)) > 0.
  double
  signed_area(const Vector2 &a, const Vector2 &b, const Vector2 &c);
  double
  signed_volume(const Vector3 &a,
                const Vector3 &b,
                const Vector3 &c,
                const Vector3 &d);
} // namespace fsci::transfer::geometry
