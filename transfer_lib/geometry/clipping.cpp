#include "transfer_lib/geometry/clipping.hpp"

#include "transfer_lib/mesh/cell_decomposition.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace fsci::transfer::geometry
{
  namespace
  {
    // Relative part of the on-the-plane tolerance, and the multiple of the
    // machine epsilon (times the largest coordinate) that bounds the rounding
    // of a signed distance; see the top of clipping.hpp.
    constexpr double relative_tolerance = 1e-14;
    constexpr double rounding_factor    = 8.0 * DBL_EPSILON;

    // Bounding box of the vertices a polytope is set with, and the tolerance
    // length derived from it.
    template <std::size_t dim>
    class Bounds
    {
    public:
      explicit Bounds(const std::array<double, dim> &first)
          : lower(first)
          , upper(first)
      {
      }

      void
      add(const std::array<double, dim> &x)
      {
        for (std::size_t d = 0; d < dim; ++d)
          {
            lower[d] = std::min(lower[d], x[d]);
            upper[d] = std::max(upper[d], x[d]);
          }
      }

      double
      tolerance_length() const
      {
        double extent = 0.0, magnitude = 0.0;
        for (std::size_t d = 0; d < dim; ++d)
          {
            extent = std::max(extent, upper[d] - lower[d]);
            magnitude =
              std::max({magnitude, std::abs(lower[d]), std::abs(upper[d])});
          }
        return relative_tolerance * extent + rounding_factor * magnitude;
      }

    private:
      std::array<double, dim> lower;
      std::array<double, dim> upper;
    };

    // The links of every vertex of a simple polyhedron, as
    // ClippedPolyhedron::Vertex stores them: neighbours (clockwise seen from
    // outside), back slots and face labels, 3 bytes each. From its faces
    // given as counter-clockwise loops seen from outside (-1 pads a short
    // loop): in a loop (..., p, v, q, ...) the walk arrives at v from p and
    // leaves towards q, so q follows p among the neighbours of v, and the
    // directed edge v -> q lies on that face.
    template <int n_vertices, int n_faces>
    constexpr std::array<std::array<std::uint8_t, 9>, n_vertices>
    links_from_faces(const std::array<std::array<int, 4>, n_faces> &faces)
    {
      std::array<std::array<int, 3>, n_vertices> from{};
      std::array<std::array<int, 3>, n_vertices> to{};
      std::array<std::array<int, 3>, n_vertices> face_of{};
      std::array<int, n_vertices>                found{};
      for (int f = 0; f < n_faces; ++f)
        {
          const int size = faces[f][3] < 0 ? 3 : 4;
          for (int i = 0; i < size; ++i)
            {
              const int v          = faces[f][i];
              from[v][found[v]]    = faces[f][(i + size - 1) % size];
              to[v][found[v]]      = faces[f][(i + 1) % size];
              face_of[v][found[v]] = f;
              found[v] += 1;
            }
        }
      std::array<std::array<std::uint8_t, 9>, n_vertices> links{};
      for (int v = 0; v < n_vertices; ++v)
        {
          int current = from[v][0];
          for (int k = 0; k < 3; ++k)
            {
              links[v][k] = static_cast<std::uint8_t>(current);
              for (int j = 0; j < 3; ++j)
                if (to[v][j] == current)
                  links[v][6 + k] = static_cast<std::uint8_t>(face_of[v][j]);
              for (int j = 0; j < 3; ++j)
                if (from[v][j] == current)
                  {
                    current = to[v][j];
                    break;
                  }
            }
        }
      for (int v = 0; v < n_vertices; ++v)
        for (int k = 0; k < 3; ++k)
          {
            const int u = links[v][k];
            for (int j = 0; j < 3; ++j)
              if (links[u][j] == v)
                links[v][3 + k] = static_cast<std::uint8_t>(j);
          }
      return links;
    }

    // Faces, counter-clockwise seen from outside, of positively oriented
    // standard cells in gmsh/VTK node order (the hexahedron's are the mesh
    // module's).
    constexpr std::array<std::array<int, 4>, 4> tetrahedron_faces{
      {{0, 2, 1, -1}, {0, 1, 3, -1}, {0, 3, 2, -1}, {1, 2, 3, -1}}};
    using internal::hexahedron_faces;
    constexpr std::array<std::array<int, 4>, 5> prism_faces{
      {{0, 2, 1, -1}, {3, 4, 5, -1}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}}};

    constexpr auto tetrahedron_links =
      links_from_faces<4, 4>(tetrahedron_faces);
    constexpr auto hexahedron_links = links_from_faces<8, 6>(hexahedron_faces);
    constexpr auto prism_links      = links_from_faces<6, 5>(prism_faces);

    inline Vector3
    difference(const Vector3 &a, const Vector3 &b)
    {
      return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    }

    // The point where the segment p q crosses the plane, from the signed
    // distances of its end points, interpolated from the lexicographically
    // smaller end point: the same edge cut by the same plane, or by the
    // exactly opposite plane of the neighbouring cell, gives the same point
    // bit for bit, so neighbouring pieces fit without gaps or overlaps. An
    // end point on the plane is the crossing itself, exactly.
    template <std::size_t dim>
    inline std::array<double, dim>
    crossing(const std::array<double, dim> &p,
             double                         distance_p,
             const std::array<double, dim> &q,
             double                         distance_q)
    {
      if (distance_p == 0.0)
        return p;
      if (distance_q == 0.0)
        return q;
      const bool                     from_p = p < q;
      const std::array<double, dim> &a = from_p ? p : q, &b = from_p ? q : p;
      const double                   d_a = from_p ? distance_p : distance_q;
      const double                   d_b = from_p ? distance_q : distance_p;
      const double                   t   = d_a / (d_a - d_b);
      std::array<double, dim>        x;
      for (std::size_t d = 0; d < dim; ++d)
        x[d] = a[d] + t * (b[d] - a[d]);
      return x;
    }
  } // namespace


  // ---------------------------------------------------------------- 2D

  double
  signed_area(const Vector2 &a, const Vector2 &b, const Vector2 &c)
  {
    return 0.5 *
           ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
  }

  void
  ClippedPolygon::set_tolerance()
  {
    Bounds<2> bounds(points[0]);
    for (int i = 1; i < count; ++i)
      bounds.add(points[i]);
    tolerance_length = bounds.tolerance_length();
  }

  void
  ClippedPolygon::set_triangle(const Vector2 &a,
                               const Vector2 &b,
                               const Vector2 &c)
  {
    points[0] = a;
    if (signed_area(a, b, c) >= 0.0)
      {
        points[1] = b;
        points[2] = c;
      }
    else
      {
        points[1] = c;
        points[2] = b;
      }
    count = 3;
    set_tolerance();
  }

  void
  ClippedPolygon::set_polygon(const Vector2 *vertices, int n)
  {
    if (n < 3 || n > max_vertices)
      throw InputError("ClippedPolygon::set_polygon: " + std::to_string(n) +
                       " vertices, expected 3 to " +
                       std::to_string(max_vertices));
    double twice_area = 0.0;
    for (int i = 0; i < n; ++i)
      {
        const Vector2 &p = vertices[i];
        const Vector2 &q = vertices[(i + 1) % n];
        twice_area += p[0] * q[1] - p[1] * q[0];
      }
    for (int i = 0; i < n; ++i)
      points[i] = twice_area >= 0.0 ? vertices[i] : vertices[n - 1 - i];
    count = n;
    set_tolerance();
  }

  bool
  ClippedPolygon::clip(const HalfSpace2 &half_space)
  {
    if (count == 0)
      return false;
    const Vector2 &normal = half_space.normal;
    const double   tolerance =
      tolerance_length *
      std::sqrt(normal[0] * normal[0] + normal[1] * normal[1]);

    std::array<double, max_vertices> distance;
    int                              n_outside = 0, n_inside = 0;
    for (int i = 0; i < count; ++i)
      {
        const double d = normal[0] * points[i][0] + normal[1] * points[i][1] -
                         half_space.offset;
        const bool outside = d > tolerance, inside = d < -tolerance;
        n_outside += outside;
        n_inside += inside;
        distance[i] = outside || inside ? d : 0.0;
      }
    if (n_outside == 0)
      return true;
    if (n_inside == 0)
      {
        count = 0;
        return false;
      }

    // Sutherland–Hodgman on the single convex loop: keep the vertices inside
    // or on the line, and add a crossing point on every edge whose end points
    // lie strictly on opposite sides (an edge from a vertex on the line to
    // one outside adds nothing: the kept vertex is the crossing).
    std::array<Vector2, max_vertices> kept;
    int                               n_kept = 0;
    auto                              push   = [&](const Vector2 &p) {
      if (n_kept == max_vertices)
        throw std::length_error("ClippedPolygon::clip: more than " +
                                std::to_string(max_vertices) + " vertices");
      kept[n_kept++] = p;
    };
    for (int i = 0; i < count; ++i)
      {
        const int    j  = i + 1 == count ? 0 : i + 1;
        const double di = distance[i], dj = distance[j];
        if (di <= 0.0)
          push(points[i]);
        if ((di < 0.0 && dj > 0.0) || (di > 0.0 && dj < 0.0))
          {
            push(crossing(points[i], di, points[j], dj));
          }
      }
    std::copy(kept.begin(), kept.begin() + n_kept, points.begin());
    count = n_kept;
    return true;
  }

  bool
  ClippedPolygon::empty() const
  {
    return count == 0;
  }

  int
  ClippedPolygon::n_vertices() const
  {
    return count;
  }

  const Vector2 &
  ClippedPolygon::vertex(int i) const
  {
    return points[i];
  }

  Moments2
  ClippedPolygon::moments(int order) const
  {
    Moments2 result;
    if (count < 3)
      return result;
    // Fan from the first vertex, in coordinates relative to it: the
    // triangles are (0, a, b) and the shift back is exact algebra, which
    // keeps the round-off relative to the polygon's size, not its position.
    const Vector2         origin     = points[0];
    double                twice_area = 0.0;
    Vector2               first{};
    std::array<double, 3> second{};
    for (int i = 1; i + 1 < count; ++i)
      {
        const double ax  = points[i][0] - origin[0],
                     ay  = points[i][1] - origin[1];
        const double bx  = points[i + 1][0] - origin[0],
                     by  = points[i + 1][1] - origin[1];
        const double det = ax * by - ay * bx;
        twice_area += det;
        if (order >= 1)
          {
            const double sx = ax + bx, sy = ay + by;
            first[0] += det * sx;
            first[1] += det * sy;
            if (order >= 2)
              {
                // ∫ y y^T over the triangle (0, a, b) is
                // area / 12 (a a^T + b b^T + s s^T), s = a + b.
                second[0] += det * (ax * ax + bx * bx + sx * sx);
                second[1] += det * (ay * ay + by * by + sy * sy);
                second[2] += det * (ax * ay + bx * by + sx * sy);
              }
          }
      }
    const double area = 0.5 * twice_area;
    result.measure    = area;
    if (order >= 1)
      {
        // ∫ y = area (a + b) / 3 per triangle.
        const Vector2 relative{first[0] / 6.0, first[1] / 6.0};
        result.first = {area * origin[0] + relative[0],
                        area * origin[1] + relative[1]};
        if (order >= 2)
          {
            const double xx = second[0] / 24.0, yy = second[1] / 24.0,
                         xy = second[2] / 24.0;
            result.second   = {
                area * origin[0] * origin[0] + 2.0 * origin[0] * relative[0] + xx,
                area * origin[1] * origin[1] + 2.0 * origin[1] * relative[1] + yy,
                area * origin[0] * origin[1] + origin[0] * relative[1] +
                  origin[1] * relative[0] + xy};
          }
      }
    return result;
  }

  int
  half_spaces_of_polygon(const Vector2 *vertices,
                         int            n,
                         HalfSpace2    *half_spaces)
  {
    for (int i = 0; i < n; ++i)
      {
        const Vector2 &p = vertices[i];
        const Vector2 &q = vertices[i + 1 == n ? 0 : i + 1];
        // Outward normal of a counter-clockwise edge p -> q.
        const Vector2 normal{q[1] - p[1], p[0] - q[0]};
        half_spaces[i] = {normal, normal[0] * p[0] + normal[1] * p[1]};
      }
    return n;
  }


  // ---------------------------------------------------------------- 3D

  double
  signed_volume(const Vector3 &a,
                const Vector3 &b,
                const Vector3 &c,
                const Vector3 &d)
  {
    return dot(difference(b, a), cross(difference(c, a), difference(d, a))) /
           6.0;
  }

  void
  ClippedPolyhedron::set_tolerance()
  {
    Bounds<3> bounds(vertices[0].position);
    for (int i = 1; i < count; ++i)
      bounds.add(vertices[i].position);
    tolerance_length = bounds.tolerance_length();
  }

  void
  ClippedPolyhedron::set_cell(const Vector3                     *corners,
                              int                                n_corners,
                              const std::array<std::uint8_t, 9> *links,
                              int                                n_faces)
  {
    for (int i = 0; i < n_corners; ++i)
      {
        Vertex &vertex  = vertices[i];
        vertex.position = corners[i];
        for (int k = 0; k < 3; ++k)
          {
            vertex.neighbours[k] = links[i][k];
            vertex.back_slots[k] = links[i][3 + k];
            vertex.faces[k]      = links[i][6 + k];
          }
      }
    count    = n_corners;
    n_labels = n_faces;
    set_tolerance();
  }

  void
  ClippedPolyhedron::set_tetrahedron(const Vector3 &a,
                                     const Vector3 &b,
                                     const Vector3 &c,
                                     const Vector3 &d)
  {
    const bool    positive   = signed_volume(a, b, c, d) >= 0.0;
    const Vector3 corners[4] = {a, b, positive ? c : d, positive ? d : c};
    set_cell(corners, 4, tetrahedron_links.data(), 4);
  }

  void
  ClippedPolyhedron::set_hexahedron(const std::array<Vector3, 8> &corners)
  {
    // A negatively oriented hexahedron becomes positive when its bottom and
    // top faces swap.
    if (signed_volume(corners[0], corners[1], corners[3], corners[4]) >= 0.0)
      set_cell(corners.data(), 8, hexahedron_links.data(), 6);
    else
      {
        std::array<Vector3, 8> swapped;
        for (int i = 0; i < 8; ++i)
          swapped[i] = corners[(i + 4) % 8];
        set_cell(swapped.data(), 8, hexahedron_links.data(), 6);
      }
  }

  void
  ClippedPolyhedron::set_prism(const std::array<Vector3, 6> &corners)
  {
    if (signed_volume(corners[0], corners[1], corners[2], corners[3]) >= 0.0)
      set_cell(corners.data(), 6, prism_links.data(), 5);
    else
      {
        std::array<Vector3, 6> swapped;
        for (int i = 0; i < 6; ++i)
          swapped[i] = corners[(i + 3) % 6];
        set_cell(swapped.data(), 6, prism_links.data(), 5);
      }
  }

  void
  ClippedPolyhedron::compact_labels()
  {
    std::array<std::int16_t, max_labels> new_label;
    new_label.fill(-1);
    int n_used = 0;
    for (int i = 0; i < count; ++i)
      for (std::uint8_t &label : vertices[i].faces)
        {
          if (new_label[label] < 0)
            new_label[label] = static_cast<std::int16_t>(n_used++);
          label = static_cast<std::uint8_t>(new_label[label]);
        }
    n_labels = n_used;
  }

  bool
  ClippedPolyhedron::clip(const HalfSpace3 &half_space)
  {
    if (count == 0)
      return false;
    const Vector3 &normal  = half_space.normal;
    const double tolerance = tolerance_length * std::sqrt(dot(normal, normal));

    std::array<double, max_vertices>       distance;
    std::array<std::uint8_t, max_vertices> outside_vertices;
    int                                    n_outside = 0, n_inside = 0;
    for (int i = 0; i < count; ++i)
      {
        // Listed and counted without branches: the sides of the vertices are
        // random to the branch predictor.
        const double d = dot(normal, vertices[i].position) - half_space.offset;
        const bool   outside = d > tolerance, inside = d < -tolerance;
        outside_vertices[n_outside] = static_cast<std::uint8_t>(i);
        n_outside += outside;
        n_inside += inside;
        distance[i] = outside || inside ? d : 0.0;
      }
    if (n_outside == 0)
      return true;
    if (n_inside == 0)
      {
        // What is left lies in the plane: measure zero.
        count = 0;
        return false;
      }

    // The cut face gets a label of its own (a simple polyhedron with at most
    // max_vertices vertices has fewer than max_labels faces, so compacting
    // always frees one).
    if (n_labels == max_labels)
      compact_labels();
    const auto cut_face = static_cast<std::uint8_t>(n_labels++);

    // A new vertex on every edge from a kept vertex to an outside one. Its
    // first neighbour is the kept vertex, which now points to it instead.
    // Its directed edges lie on the face of the old edge outside -> kept,
    // on the face of the old edge kept -> outside, and on the cut face.
    // New vertices take the slots of the outside vertices already handled
    // (each outside vertex is read completely before its slot is reused),
    // then the end of the array. They get the distance +infinity: like the
    // outside vertices they are not kept, and unlike them they are not holes.
    constexpr double created_mark = std::numeric_limits<double>::infinity();
    std::array<std::uint8_t, max_vertices> free_slots;
    std::array<std::uint8_t, max_vertices> created_slots;
    int                                    n_free = 0, n_created = 0;
    for (int o = 0; o < n_outside; ++o)
      {
        const int    outside          = outside_vertices[o];
        const double outside_distance = distance[outside];
        const Vertex old              = vertices[outside];
        free_slots[n_free++]          = static_cast<std::uint8_t>(outside);
        for (int j = 0; j < 3; ++j)
          {
            const int kept = old.neighbours[j];
            if (distance[kept] > 0.0)
              continue;
            int slot;
            if (n_free > 0)
              slot = free_slots[--n_free];
            else if (count < max_vertices)
              slot = count++;
            else
              throw std::length_error("ClippedPolyhedron::clip: more than " +
                                      std::to_string(max_vertices) +
                                      " vertices");
            const int k           = old.back_slots[j];
            Vertex   &created     = vertices[slot];
            created.position      = crossing(vertices[kept].position,
                                        distance[kept],
                                        old.position,
                                        outside_distance);
            created.neighbours[0] = static_cast<std::uint8_t>(kept);
            created.back_slots[0] = static_cast<std::uint8_t>(k);
            created.faces = {old.faces[j], vertices[kept].faces[k], cut_face};
            vertices[kept].neighbours[k] = static_cast<std::uint8_t>(slot);
            vertices[kept].back_slots[k] = 0;
            distance[slot]               = created_mark;
            created_slots[n_created++]   = static_cast<std::uint8_t>(slot);
          }
      }

    // Link the new vertices around the cut face. A new vertex w on the old
    // edge outside v -> kept u has its directed edge w -> u on the old face F
    // of v -> u. F closes with the edge w' -> w on the plane, where w' is the
    // other new vertex of F, the one on an edge kept -> outside of F: w'
    // arrives at w just before w leaves to u, so w' is neighbours[2] of w
    // and w is neighbours[1] of w'.
    //
    // Usually every cut face has one such w', found by its label. A face
    // whose kept vertices are not contiguous (a face warped by more than the
    // tolerance, or a planar one within round-off of it) has several, and is
    // then linked by walking it from w through kept vertices to the next new
    // vertex, which always finds the right one.
    auto link = [&](int created, int partner) {
      vertices[created].neighbours[2] = static_cast<std::uint8_t>(partner);
      vertices[created].back_slots[2] = 1;
      vertices[partner].neighbours[1] = static_cast<std::uint8_t>(created);
      vertices[partner].back_slots[1] = 2;
    };
    constexpr std::uint8_t               no_vertex = 0xFF;
    std::array<std::uint8_t, max_labels> closing;
    closing.fill(no_vertex);
    bool ambiguous = false;
    for (int c = 0; c < n_created; ++c)
      {
        const int          created = created_slots[c];
        const std::uint8_t label   = vertices[created].faces[1];
        ambiguous |= closing[label] != no_vertex;
        closing[label] = static_cast<std::uint8_t>(created);
      }
    if (!ambiguous)
      for (int c = 0; c < n_created; ++c)
        {
          const int created = created_slots[c];
          link(created, closing[vertices[created].faces[0]]);
        }
    else
      for (int c = 0; c < n_created; ++c)
        {
          const int created      = created_slots[c];
          int       current      = vertices[created].neighbours[0];
          int       arrived_from = vertices[created].back_slots[0];
          while (distance[current] <= 0.0)
            {
              const Vertex &here    = vertices[current];
              const int     leaving = arrived_from == 2 ? 0 : arrived_from + 1;
              arrived_from          = here.back_slots[leaving];
              current               = here.neighbours[leaving];
            }
          link(created, current);
        }

    // Close the holes left by outside vertices that were not reused: move
    // the last vertex into each, and point its neighbours to the new place.
    auto is_hole = [&](int i) {
      return distance[i] > 0.0 && distance[i] != created_mark;
    };
    for (int f = 0; f < n_free; ++f)
      {
        const int hole = free_slots[f];
        while (is_hole(count - 1))
          --count;
        if (hole >= count)
          continue;
        const int last      = count - 1;
        vertices[hole]      = vertices[last];
        distance[hole]      = distance[last];
        const Vertex &moved = vertices[hole];
        for (int k = 0; k < 3; ++k)
          vertices[moved.neighbours[k]].neighbours[moved.back_slots[k]] =
            static_cast<std::uint8_t>(hole);
        --count;
      }
    return true;
  }

  bool
  ClippedPolyhedron::empty() const
  {
    return count == 0;
  }

  int
  ClippedPolyhedron::n_vertices() const
  {
    return count;
  }

  const Vector3 &
  ClippedPolyhedron::vertex(int i) const
  {
    return vertices[i].position;
  }

  Moments3
  ClippedPolyhedron::moments(int order) const
  {
    Moments3 result;
    if (count < 4)
      return result;
    // One signed tetrahedron per directed edge: the cone from vertex 0 over
    // a face F is the sum of the tetrahedra (vertex 0, p_F, a, b) over the
    // directed edges a -> b of F, p_F a vertex of F (its fan triangulation;
    // the edges at p_F give flat tetrahedra). The face labels give p_F
    // without walking the faces, so every edge is handled on its own.
    // In coordinates relative to vertex 0, per tetrahedron (0, p, a, b) with
    // det = p · (a × b) and s = p + a + b:
    //   volume = det / 6,  ∫ y = det s / 24,
    //   ∫ y y^T = det / 120 (p p^T + a a^T + b b^T + s s^T).
    const Vector3                        origin = vertices[0].position;
    std::array<std::uint8_t, max_labels> anchor;
    for (int v = 0; v < count; ++v)
      for (const std::uint8_t label : vertices[v].faces)
        anchor[label] = static_cast<std::uint8_t>(v);

    double                           sum_det = 0.0;
    Vector3                          sum_first{};
    std::array<double, 6>            sum_second{};
    std::array<double, max_vertices> vertex_weight;
    auto                             accumulate = [&](auto order_constant) {
      constexpr int accumulated_order = decltype(order_constant)::value;
      if constexpr (accumulated_order >= 2)
        for (int v = 0; v < count; ++v)
          vertex_weight[v] = 0.0;
      for (int v = 0; v < count; ++v)
        {
          const Vertex &vertex = vertices[v];
          const Vector3 a = difference(vertex.position, origin);
          for (int k = 0; k < 3; ++k)
            {
              const Vector3 p =
                difference(vertices[anchor[vertex.faces[k]]].position, origin);
              const Vector3 b =
                difference(vertices[vertex.neighbours[k]].position, origin);
              const double det = dot(p, cross(a, b));
              sum_det += det;
              if constexpr (accumulated_order >= 1)
                {
                  const Vector3 s{p[0] + a[0] + b[0],
                                  p[1] + a[1] + b[1],
                                  p[2] + a[2] + b[2]};
                  for (int d = 0; d < 3; ++d)
                    sum_first[d] += det * s[d];
                  if constexpr (accumulated_order >= 2)
                    {
                      // The s s^T part per edge; the p p^T + a a^T + b b^T
                      // part, a sum of det times the outer products of
                      // vertices, collects per vertex first.
                      constexpr int row[6] = {0, 1, 2, 0, 0, 1};
                      constexpr int column[6] = {0, 1, 2, 1, 2, 2};
                      for (int m = 0; m < 6; ++m)
                        sum_second[m] += det * s[row[m]] * s[column[m]];
                      vertex_weight[v] += det;
                      vertex_weight[vertex.neighbours[k]] += det;
                      vertex_weight[anchor[vertex.faces[k]]] += det;
                    }
                }
            }
        }
      if constexpr (accumulated_order >= 2)
        for (int v = 0; v < count; ++v)
          {
            const Vector3 a = difference(vertices[v].position, origin);
            constexpr int row[6] = {0, 1, 2, 0, 0, 1};
            constexpr int column[6] = {0, 1, 2, 1, 2, 2};
            for (int m = 0; m < 6; ++m)
              sum_second[m] += vertex_weight[v] * a[row[m]] * a[column[m]];
          }
    };
    if (order <= 0)
      accumulate(std::integral_constant<int, 0>());
    else if (order == 1)
      accumulate(std::integral_constant<int, 1>());
    else
      accumulate(std::integral_constant<int, 2>());

    const double volume = sum_det / 6.0;
    result.measure      = volume;
    if (order >= 1)
      {
        const Vector3 relative{sum_first[0] / 24.0,
                               sum_first[1] / 24.0,
                               sum_first[2] / 24.0};
        for (int d = 0; d < 3; ++d)
          result.first[d] = volume * origin[d] + relative[d];
        if (order >= 2)
          {
            constexpr int row[6]    = {0, 1, 2, 0, 0, 1};
            constexpr int column[6] = {0, 1, 2, 1, 2, 2};
            for (int m = 0; m < 6; ++m)
              {
                const int i = row[m], j = column[m];
                result.second[m] =
                  volume * origin[i] * origin[j] + origin[i] * relative[j] +
                  origin[j] * relative[i] + sum_second[m] / 120.0;
              }
          }
      }
    return result;
  }

  int
  half_spaces_of_polyhedron(const double *points,
                            const Index  *face_offsets,
                            const Index  *face_vertices,
                            const Index  *cell_faces,
                            int           n_faces,
                            HalfSpace3   *half_spaces)
  {
    auto point = [&](Index p) {
      return Vector3{points[3 * p], points[3 * p + 1], points[3 * p + 2]};
    };

    // Strictly inside a convex cell: a convex combination, with positive
    // weights, of all its vertices (repeated ones weigh more, which is fine).
    Vector3 cell_centre{};
    int     n_corners = 0;
    for (int f = 0; f < n_faces; ++f)
      {
        const Index face = cell_faces[f];
        for (Index i = face_offsets[face]; i < face_offsets[face + 1]; ++i)
          {
            const Vector3 x = point(face_vertices[i]);
            for (int d = 0; d < 3; ++d)
              cell_centre[d] += x[d];
            ++n_corners;
          }
      }
    if (n_corners == 0)
      throw InputError("half_spaces_of_polyhedron: cell without vertices");
    for (int d = 0; d < 3; ++d)
      cell_centre[d] /= n_corners;

    for (int f = 0; f < n_faces; ++f)
      {
        const Index face  = cell_faces[f];
        const Index begin = face_offsets[face], end = face_offsets[face + 1];
        const Index size = end - begin;
        if (size < 3)
          throw InputError("half_spaces_of_polyhedron: face " +
                           std::to_string(face) + " has " +
                           std::to_string(size) + " vertices");
        Vector3 face_centre{};
        for (Index i = begin; i < end; ++i)
          {
            const Vector3 x = point(face_vertices[i]);
            for (int d = 0; d < 3; ++d)
              face_centre[d] += x[d];
          }
        for (int d = 0; d < 3; ++d)
          face_centre[d] /= size;

        Vector3 area_vector{};
        double  radius = 0.0;
        for (Index i = begin; i < end; ++i)
          {
            const Vector3 p = difference(point(face_vertices[i]), face_centre);
            const Vector3 q =
              difference(point(face_vertices[i + 1 == end ? begin : i + 1]),
                         face_centre);
            const Vector3 c = cross(p, q);
            for (int d = 0; d < 3; ++d)
              area_vector[d] += c[d];
            radius = std::max(radius, std::sqrt(dot(p, p)));
          }
        const double norm = std::sqrt(dot(area_vector, area_vector));
        if (!(norm > relative_tolerance * radius * radius))
          throw InputError("half_spaces_of_polyhedron: face " +
                           std::to_string(face) + " has zero area");
        Vector3      normal{area_vector[0] / norm,
                       area_vector[1] / norm,
                       area_vector[2] / norm};
        double       offset = dot(normal, face_centre);
        const double side   = dot(normal, cell_centre) - offset;
        if (!(std::abs(side) > relative_tolerance * radius))
          throw InputError("half_spaces_of_polyhedron: the cell centre lies "
                           "on the plane of face " +
                           std::to_string(face) +
                           " (degenerate or non-convex cell)");
        if (side > 0.0)
          {
            normal = {-normal[0], -normal[1], -normal[2]};
            offset = -offset;
          }
        half_spaces[f] = {normal, offset};
      }
    return n_faces;
  }
} // namespace fsci::transfer::geometry
