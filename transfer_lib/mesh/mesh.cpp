#include "transfer_lib/mesh/mesh.hpp"

#include "transfer_lib/mesh/cell_decomposition.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace fsci::transfer
{
  int
  nodes_per_cell(CellType type)
  {
    switch (type)
      {
        case CellType::triangle:
          return 3;
        case CellType::quadrilateral:
          return 4;
        case CellType::tetrahedron:
          return 4;
        case CellType::hexahedron:
          return 8;
        case CellType::prism:
          return 6;
      }
    throw std::logic_error("unknown cell type");
  }

  int
  dimension_of(CellType type)
  {
    return type == CellType::triangle || type == CellType::quadrilateral ? 2 :
                                                                           3;
  }

  const char *
  name_of(CellType type)
  {
    switch (type)
      {
        case CellType::triangle:
          return "triangle";
        case CellType::quadrilateral:
          return "quadrilateral";
        case CellType::tetrahedron:
          return "tetrahedron";
        case CellType::hexahedron:
          return "hexahedron";
        case CellType::prism:
          return "prism";
      }
    throw std::logic_error("unknown cell type");
  }

  void
  FiniteElementMesh::add_cell(CellType type, const std::vector<Index> &nodes)
  {
    if (static_cast<int>(nodes.size()) != nodes_per_cell(type))
      {
        std::ostringstream message;
        message << name << ": cell " << n_cells() << " is a " << name_of(type)
                << " but has " << nodes.size() << " nodes instead of "
                << nodes_per_cell(type);
        throw InputError(message.str());
      }
    if (cell_offsets.empty())
      cell_offsets.push_back(0);
    cell_types.push_back(type);
    cell_nodes.insert(cell_nodes.end(), nodes.begin(), nodes.end());
    cell_offsets.push_back(static_cast<Index>(cell_nodes.size()));
  }

  namespace
  {
    using Point = std::array<double, 3>;

    // Coordinates of point `index`, with z = 0 in 2D.
    Point
    point_of(const std::vector<double> &points, int dim, Index index)
    {
      Point p{0.0, 0.0, 0.0};
      for (int d = 0; d < dim; ++d)
        p[d] = points[static_cast<std::size_t>(index) * dim + d];
      return p;
    }

    Point
    difference(const Point &a, const Point &b)
    {
      return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    }

    Point
    cross(const Point &a, const Point &b)
    {
      return {a[1] * b[2] - a[2] * b[1],
              a[2] * b[0] - a[0] * b[2],
              a[0] * b[1] - a[1] * b[0]};
    }

    double
    dot(const Point &a, const Point &b)
    {
      return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    }

    double
    norm(const Point &a)
    {
      return std::sqrt(dot(a, a));
    }

    double
    triangle_area(const Point &a, const Point &b, const Point &c)
    {
      return 0.5 * cross(difference(b, a), difference(c, a))[2];
    }

    double
    tetrahedron_volume(const Point &a,
                       const Point &b,
                       const Point &c,
                       const Point &d)
    {
      return dot(difference(b, a), cross(difference(c, a), difference(d, a))) /
             6.0;
    }

    const char *
    measure_word(int dim)
    {
      return dim == 2 ? "area" : "volume";
    }

    const char *
    measure_unit(int dim)
    {
      return dim == 2 ? "m^2" : "m^3";
    }

    [[noreturn]] void
    fail(const std::string &mesh_name, const std::string &what)
    {
      throw InputError(mesh_name + ": " + what);
    }

    [[noreturn]] void
    fail_cell(const std::string &mesh_name, Index cell, const std::string &what)
    {
      std::ostringstream message;
      message << "cell " << cell << " " << what;
      fail(mesh_name, message.str());
    }

    void
    check_dimension_and_points(const std::string         &mesh_name,
                               int                        dim,
                               const std::vector<double> &points)
    {
      if (dim != 2 && dim != 3)
        fail(mesh_name, "dimension " + std::to_string(dim) + " is not 2 or 3");
      if (points.size() % dim != 0)
        fail(mesh_name,
             "the point array has " + std::to_string(points.size()) +
               " coordinates, not a multiple of the dimension " +
               std::to_string(dim));
      for (std::size_t i = 0; i < points.size(); ++i)
        if (!std::isfinite(points[i]))
          {
            std::ostringstream message;
            message << "point " << i / dim << " has the coordinate "
                    << points[i];
            fail(mesh_name, message.str());
          }
    }

    // Diagonal of the bounding box of the given points: the size against
    // which "degenerate" is judged.
    double
    diameter(const Point *corners, std::size_t n)
    {
      Point lower = corners[0], upper = corners[0];
      for (std::size_t i = 1; i < n; ++i)
        for (int d = 0; d < 3; ++d)
          {
            lower[d] = std::min(lower[d], corners[i][d]);
            upper[d] = std::max(upper[d], corners[i][d]);
          }
      return norm(difference(upper, lower));
    }

    double
    diameter(const std::vector<Point> &corners)
    {
      return diameter(corners.data(), corners.size());
    }

    // Runs check(cell) for every cell on `threads` threads and rethrows the
    // InputError of the smallest failing cell, so that the message does not
    // depend on the number of threads.
    template <typename Check>
    void
    check_cells(Index n_cells, int threads, const Check &check)
    {
      Index       first_failure = n_cells;
      std::string message;

#pragma omp parallel for num_threads(std::max(1, threads)) \
  schedule(dynamic, 1024)
      for (Index cell = 0; cell < n_cells; ++cell)
        {
          try
            {
              check(cell);
            }
          catch (const InputError &error)
            {
#pragma omp critical(fsci_transfer_validate)
              if (cell < first_failure)
                {
                  first_failure = cell;
                  message       = error.what();
                }
            }
        }
      if (first_failure < n_cells)
        throw InputError(message);
    }

    // The nodes of a finite element cell (at most 8; the rest are unused).
    std::array<Point, 8>
    corners_of(const FiniteElementMesh &mesh, Index cell)
    {
      std::array<Point, 8> corners{};
      for (Index k = mesh.cell_offsets[cell]; k < mesh.cell_offsets[cell + 1];
           ++k)
        corners[k - mesh.cell_offsets[cell]] =
          point_of(mesh.points, mesh.dim, mesh.cell_nodes[k]);
      return corners;
    }

    double
    cell_size(const FiniteElementMesh &mesh, Index cell)
    {
      return diameter(corners_of(mesh, cell).data(),
                      mesh.cell_offsets[cell + 1] - mesh.cell_offsets[cell]);
    }

    double
    finite_element_cell_measure(const FiniteElementMesh &mesh, Index cell)
    {
      const Index *nodes   = mesh.cell_nodes.data() + mesh.cell_offsets[cell];
      const auto   corners = corners_of(mesh, cell);
      const auto   type    = mesh.cell_types[cell];
      const auto   split   = internal::decompose(type, nodes, corners.data());
      const Point  centre  = internal::centre_of(type, corners.data());
      auto         vertex  = [&](int local) {
        return local == internal::cell_centre ? centre : corners[local];
      };
      double measure = 0.0;
      for (int s = 0; s < split.n_simplices; ++s)
        {
          const auto &simplex = split.simplices[s];
          if (split.nodes_per_simplex == 3)
            measure += triangle_area(vertex(simplex[0]),
                                     vertex(simplex[1]),
                                     vertex(simplex[2]));
          else
            measure += tetrahedron_volume(vertex(simplex[0]),
                                          vertex(simplex[1]),
                                          vertex(simplex[2]),
                                          vertex(simplex[3]));
        }
      return measure;
    }

    // Signed measure of the corner simplex of the cell map at each node of a
    // quadrilateral, hexahedron or prism (a positive multiple of the Jacobian
    // determinant there); the smallest of them. A cell can have a positive
    // total measure and still fold over at a corner.
    double
    smallest_corner_jacobian(const FiniteElementMesh &mesh,
                             Index                    cell,
                             int                     &corner)
    {
      static const std::array<std::array<int, 3>, 4> quadrilateral{
        {{1, 3, -1}, {2, 0, -1}, {3, 1, -1}, {0, 2, -1}}};
      // Right-handed edges from each corner on the reference cells.
      static const std::array<std::array<int, 3>, 8> hexahedron{{{1, 3, 4},
                                                                 {2, 0, 5},
                                                                 {3, 1, 6},
                                                                 {0, 2, 7},
                                                                 {7, 5, 0},
                                                                 {4, 6, 1},
                                                                 {5, 7, 2},
                                                                 {6, 4, 3}}};
      static const std::array<std::array<int, 3>, 6> prism{
        {{1, 2, 3}, {2, 0, 4}, {0, 1, 5}, {5, 4, 0}, {3, 5, 1}, {4, 3, 2}}};
      const auto corners  = corners_of(mesh, cell);
      const auto type     = mesh.cell_types[cell];
      const int  n        = nodes_per_cell(type);
      double     smallest = 0.0;
      corner              = -1;
      for (int i = 0; i < n; ++i)
        {
          double value = 0.0;
          if (type == CellType::quadrilateral)
            value = triangle_area(corners[i],
                                  corners[quadrilateral[i][0]],
                                  corners[quadrilateral[i][1]]);
          else
            {
              const auto &edges =
                type == CellType::hexahedron ? hexahedron[i] : prism[i];
              value = tetrahedron_volume(corners[i],
                                         corners[edges[0]],
                                         corners[edges[1]],
                                         corners[edges[2]]);
            }
          if (corner < 0 || value < smallest)
            {
              smallest = value;
              corner   = i;
            }
        }
      return smallest;
    }

    // Area vector of a vertex loop (sum of the cross products of the fan
    // around its centre): normal times area, also for a warped loop.
    Point
    area_vector(const std::vector<Point> &loop, Point &centre)
    {
      centre = {0.0, 0.0, 0.0};
      for (const auto &p : loop)
        for (int d = 0; d < 3; ++d)
          centre[d] += p[d] / loop.size();
      Point sum{0.0, 0.0, 0.0};
      for (std::size_t i = 0; i < loop.size(); ++i)
        {
          const Point piece =
            cross(difference(loop[i], centre),
                  difference(loop[(i + 1) % loop.size()], centre));
          for (int d = 0; d < 3; ++d)
            sum[d] += 0.5 * piece[d];
        }
      return sum;
    }

    // Relative distance beyond which a vertex outside one of its cell's face
    // planes makes the cell non-convex. Looser than round-off because
    // real fluid meshes have slightly warped faces; the projection treats the
    // cell as the intersection of its face half-spaces, which differs from a
    // warped cell by that order.
    constexpr double convexity_tolerance = 1e-4;

    // Relative measure at or below which a cell counts as degenerate.
    constexpr double degenerate_tolerance = 1e-12;

    void
    check_measure(const std::string &mesh_name,
                  int                dim,
                  Index              cell,
                  double             measure,
                  double             size)
    {
      const double scale = dim == 2 ? size * size : size * size * size;
      if (measure > degenerate_tolerance * scale)
        return;
      std::ostringstream what;
      if (measure < 0.0)
        what << "is inverted (" << measure_word(dim) << " " << measure << " "
             << measure_unit(dim) << ")";
      else
        what << "is degenerate (" << measure_word(dim) << " " << measure << " "
             << measure_unit(dim) << " for a size of " << size << " m)";
      fail_cell(mesh_name, cell, what.str());
    }

    // Faces of a 3D polyhedral cell as point loops. The storage is per
    // thread and reused from cell to cell (validation and measures of large
    // fluid meshes would otherwise spend their time in the allocator); the
    // result is valid until the next call on the same thread.
    const std::vector<std::vector<Point>> &
    face_loops(const PolyhedralMesh &mesh, Index cell)
    {
      thread_local std::vector<std::vector<Point>> loops;
      loops.resize(mesh.cell_offsets[cell + 1] - mesh.cell_offsets[cell]);
      for (Index k = mesh.cell_offsets[cell]; k < mesh.cell_offsets[cell + 1];
           ++k)
        {
          const Index face = mesh.cell_faces[k];
          auto       &loop = loops[k - mesh.cell_offsets[cell]];
          loop.clear();
          for (Index v = mesh.face_offsets[face];
               v < mesh.face_offsets[face + 1];
               ++v)
            loop.push_back(point_of(mesh.points, 3, mesh.face_vertices[v]));
        }
      return loops;
    }

    // Vertex loop of a 2D polyhedral cell; per-thread storage as above.
    const std::vector<Point> &
    polygon_of(const PolyhedralMesh &mesh, Index cell)
    {
      thread_local std::vector<Point> loop;
      loop.clear();
      for (Index k = mesh.cell_offsets[cell]; k < mesh.cell_offsets[cell + 1];
           ++k)
        loop.push_back(point_of(mesh.points, 2, mesh.cell_vertices[k]));
      return loop;
    }

    double
    polygon_area(const std::vector<Point> &loop)
    {
      double area = 0.0;
      for (std::size_t i = 0; i < loop.size(); ++i)
        {
          const Point &a = loop[i];
          const Point &b = loop[(i + 1) % loop.size()];
          area += 0.5 * (a[0] * b[1] - a[1] * b[0]);
        }
      return area;
    }

    // Volume of a polyhedral cell from the fans of its faces around the
    // cell centre; each face counts positively whatever its orientation,
    // which is right for the convex cells the projection accepts.
    double
    polyhedron_volume(const std::vector<std::vector<Point>> &loops)
    {
      Point       centre{0.0, 0.0, 0.0};
      std::size_t count = 0;
      for (const auto &loop : loops)
        for (const auto &p : loop)
          {
            for (int d = 0; d < 3; ++d)
              centre[d] += p[d];
            ++count;
          }
      for (int d = 0; d < 3; ++d)
        centre[d] /= count;
      double volume = 0.0;
      for (const auto &loop : loops)
        {
          Point       face_centre;
          const Point area = area_vector(loop, face_centre);
          volume += std::abs(dot(area, difference(face_centre, centre))) / 3.0;
        }
      return volume;
    }

    // All vertices of the face loops (with repetitions); per-thread storage.
    const std::vector<Point> &
    all_points(const std::vector<std::vector<Point>> &loops)
    {
      thread_local std::vector<Point> points;
      points.clear();
      for (const auto &loop : loops)
        points.insert(points.end(), loop.begin(), loop.end());
      return points;
    }
  } // namespace

  void
  validate(const FiniteElementMesh &mesh, int threads)
  {
    check_dimension_and_points(mesh.name, mesh.dim, mesh.points);
    if (mesh.n_cells() == 0)
      fail(mesh.name, "the mesh has no cells");
    if (mesh.cell_offsets.size() != mesh.cell_types.size() + 1 ||
        mesh.cell_offsets.front() != 0 ||
        mesh.cell_offsets.back() != static_cast<Index>(mesh.cell_nodes.size()))
      fail(mesh.name,
           "cell_offsets must hold n_cells + 1 entries from 0 to the size of "
           "cell_nodes");
    const Index n_nodes = mesh.n_nodes();
    check_cells(mesh.n_cells(), threads, [&](Index cell) {
      const CellType type = mesh.cell_types[cell];
      if (dimension_of(type) != mesh.dim)
        fail_cell(mesh.name,
                  cell,
                  std::string("is a ") + name_of(type) + " in a " +
                    std::to_string(mesh.dim) + "D mesh");
      if (mesh.cell_offsets[cell + 1] - mesh.cell_offsets[cell] !=
          nodes_per_cell(type))
        fail_cell(mesh.name,
                  cell,
                  std::string("is a ") + name_of(type) + " with " +
                    std::to_string(mesh.cell_offsets[cell + 1] -
                                   mesh.cell_offsets[cell]) +
                    " nodes");
      for (Index k = mesh.cell_offsets[cell]; k < mesh.cell_offsets[cell + 1];
           ++k)
        if (mesh.cell_nodes[k] < 0 || mesh.cell_nodes[k] >= n_nodes)
          fail_cell(mesh.name,
                    cell,
                    "refers to node " + std::to_string(mesh.cell_nodes[k]) +
                      " but the mesh has " + std::to_string(n_nodes) +
                      " nodes");
      const double measure = finite_element_cell_measure(mesh, cell);
      const double size    = cell_size(mesh, cell);
      check_measure(mesh.name, mesh.dim, cell, measure, size);
      if (type != CellType::triangle && type != CellType::tetrahedron)
        {
          int          corner = -1;
          const double corner_measure =
            smallest_corner_jacobian(mesh, cell, corner);
          if (corner_measure <= 0.0)
            {
              std::ostringstream what;
              what << "is inverted at its node " << corner
                   << " (the cell map folds over: corner "
                   << measure_word(mesh.dim) << " " << corner_measure << " "
                   << measure_unit(mesh.dim) << ")";
              fail_cell(mesh.name, cell, what.str());
            }
        }
    });
  }

  void
  validate(const PolyhedralMesh &mesh, int threads)
  {
    check_dimension_and_points(mesh.name, mesh.dim, mesh.points);
    if (mesh.n_cells() == 0)
      fail(mesh.name, "the mesh has no cells");
    const auto &items = mesh.dim == 2 ? mesh.cell_vertices : mesh.cell_faces;
    if (mesh.cell_offsets.front() != 0 ||
        mesh.cell_offsets.back() != static_cast<Index>(items.size()))
      fail(mesh.name,
           std::string("cell_offsets must run from 0 to the size of ") +
             (mesh.dim == 2 ? "cell_vertices" : "cell_faces"));
    const Index n_points = mesh.n_points();
    const Index n_faces  = mesh.face_offsets.empty() ?
                             0 :
                             static_cast<Index>(mesh.face_offsets.size() - 1);
    if (mesh.dim == 3 &&
        (mesh.face_offsets.empty() || mesh.face_offsets.front() != 0 ||
         mesh.face_offsets.back() !=
           static_cast<Index>(mesh.face_vertices.size())))
      fail(mesh.name,
           "face_offsets must run from 0 to the size of face_vertices");
    for (Index cell = 0; cell < mesh.n_cells(); ++cell)
      if (mesh.cell_offsets[cell + 1] < mesh.cell_offsets[cell])
        fail_cell(mesh.name, cell, "has decreasing cell_offsets");
    check_cells(mesh.n_cells(), threads, [&](Index cell) {
      const Index begin = mesh.cell_offsets[cell];
      const Index end   = mesh.cell_offsets[cell + 1];
      if (end < begin)
        fail_cell(mesh.name, cell, "has decreasing cell_offsets");
      if (mesh.dim == 2)
        {
          if (end - begin < 3)
            fail_cell(mesh.name,
                      cell,
                      "has " + std::to_string(end - begin) +
                        " vertices (a polygon needs 3)");
          for (Index k = begin; k < end; ++k)
            if (mesh.cell_vertices[k] < 0 || mesh.cell_vertices[k] >= n_points)
              fail_cell(mesh.name,
                        cell,
                        "refers to point " +
                          std::to_string(mesh.cell_vertices[k]) +
                          " but the mesh has " + std::to_string(n_points) +
                          " points");
          const auto  &loop = polygon_of(mesh, cell);
          const double size = diameter(loop);
          check_measure(mesh.name, 2, cell, polygon_area(loop), size);
          for (std::size_t i = 0; i < loop.size(); ++i)
            {
              const Point &a = loop[i];
              const Point &b = loop[(i + 1) % loop.size()];
              const Point &c = loop[(i + 2) % loop.size()];
              if (triangle_area(a, b, c) < -convexity_tolerance * size * size)
                fail_cell(mesh.name,
                          cell,
                          "is not convex (reflex angle at its vertex " +
                            std::to_string((i + 1) % loop.size()) + ")");
            }
        }
      else
        {
          if (end - begin < 4)
            fail_cell(mesh.name,
                      cell,
                      "has " + std::to_string(end - begin) +
                        " faces (a polyhedron needs 4)");
          for (Index k = begin; k < end; ++k)
            {
              const Index face = mesh.cell_faces[k];
              if (face < 0 || face >= n_faces)
                fail_cell(mesh.name,
                          cell,
                          "refers to face " + std::to_string(face) +
                            " but the mesh has " + std::to_string(n_faces) +
                            " faces");
              if (mesh.face_offsets[face + 1] - mesh.face_offsets[face] < 3)
                fail_cell(mesh.name,
                          cell,
                          "has the face " + std::to_string(face) +
                            " with fewer than 3 vertices");
              for (Index v = mesh.face_offsets[face];
                   v < mesh.face_offsets[face + 1];
                   ++v)
                if (mesh.face_vertices[v] < 0 ||
                    mesh.face_vertices[v] >= n_points)
                  fail_cell(mesh.name,
                            cell,
                            "has the face " + std::to_string(face) +
                              " that refers to point " +
                              std::to_string(mesh.face_vertices[v]) +
                              " but the mesh has " + std::to_string(n_points) +
                              " points");
            }
          const auto  &loops  = face_loops(mesh, cell);
          const auto  &points = all_points(loops);
          const double size   = diameter(points);
          check_measure(mesh.name, 3, cell, polyhedron_volume(loops), size);
          Point centre{0.0, 0.0, 0.0};
          for (const auto &p : points)
            for (int d = 0; d < 3; ++d)
              centre[d] += p[d] / points.size();
          for (std::size_t f = 0; f < loops.size(); ++f)
            {
              Point        face_centre;
              Point        normal = area_vector(loops[f], face_centre);
              const double length = norm(normal);
              if (length <= degenerate_tolerance * size * size)
                fail_cell(mesh.name,
                          cell,
                          "has the face " +
                            std::to_string(mesh.cell_faces[begin + f]) +
                            " of zero area");
              const double outward =
                dot(normal, difference(face_centre, centre)) > 0.0 ? 1.0 : -1.0;
              for (const auto &p : points)
                if (outward * dot(normal, difference(p, face_centre)) / length >
                    convexity_tolerance * size)
                  fail_cell(mesh.name,
                            cell,
                            "is not convex (a vertex lies outside the plane "
                            "of its face " +
                              std::to_string(mesh.cell_faces[begin + f]) + ")");
            }
        }
    });
  }

  PolyhedralMesh
  to_polyhedral(const FiniteElementMesh &mesh)
  {
    validate(mesh);
    PolyhedralMesh result;
    result.dim    = mesh.dim;
    result.points = mesh.points;
    // A mesh that keeps the finite element default name becomes the
    // polyhedral default, so that messages about the two sides differ.
    if (mesh.name != FiniteElementMesh().name)
      result.name = mesh.name;
    result.cell_offsets.push_back(0);
    if (mesh.dim == 3)
      result.face_offsets.push_back(0);
    // Faces of the 3D cells in gmsh/VTK numbering.
    static const std::vector<std::vector<int>> tetrahedron_faces{{0, 2, 1},
                                                                 {0, 1, 3},
                                                                 {1, 2, 3},
                                                                 {0, 3, 2}};
    static const std::vector<std::vector<int>> hexahedron_faces{{0, 3, 2, 1},
                                                                {4, 5, 6, 7},
                                                                {0, 1, 5, 4},
                                                                {1, 2, 6, 5},
                                                                {2, 3, 7, 6},
                                                                {3, 0, 4, 7}};
    static const std::vector<std::vector<int>> prism_faces{
      {0, 2, 1}, {3, 4, 5}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}};
    for (Index cell = 0; cell < mesh.n_cells(); ++cell)
      {
        const Index   *nodes = mesh.cell_nodes.data() + mesh.cell_offsets[cell];
        const CellType type  = mesh.cell_types[cell];
        if (mesh.dim == 2)
          {
            result.cell_vertices.insert(result.cell_vertices.end(),
                                        nodes,
                                        nodes + nodes_per_cell(type));
            result.cell_offsets.push_back(
              static_cast<Index>(result.cell_vertices.size()));
            continue;
          }
        const auto  &faces = type == CellType::tetrahedron ? tetrahedron_faces :
                             type == CellType::hexahedron  ? hexahedron_faces :
                                                             prism_faces;
        const double size  = cell_size(mesh, cell);
        for (const auto &face : faces)
          {
            if (face.size() == 4)
              {
                // A quadrilateral face is planar if its fourth corner lies in
                // the plane of the other three.
                const Point  a      = point_of(mesh.points, 3, nodes[face[0]]);
                const Point  b      = point_of(mesh.points, 3, nodes[face[1]]);
                const Point  c      = point_of(mesh.points, 3, nodes[face[2]]);
                const Point  d      = point_of(mesh.points, 3, nodes[face[3]]);
                const Point  normal = cross(difference(b, a), difference(c, a));
                const double distance =
                  std::abs(dot(normal, difference(d, a))) / norm(normal);
                if (distance > 1e-10 * size)
                  {
                    std::ostringstream what;
                    what << "is a " << name_of(type)
                         << " with a non-planar face (corner off the plane "
                            "by "
                         << distance
                         << " m): not a convex polytope, cannot be a P0 cell";
                    fail_cell(mesh.name, cell, what.str());
                  }
              }
            for (int local : face)
              result.face_vertices.push_back(nodes[local]);
            result.cell_faces.push_back(
              static_cast<Index>(result.face_offsets.size() - 1));
            result.face_offsets.push_back(
              static_cast<Index>(result.face_vertices.size()));
          }
        result.cell_offsets.push_back(
          static_cast<Index>(result.cell_faces.size()));
      }
    return result;
  }

  std::vector<double>
  cell_measures(const FiniteElementMesh &mesh, int threads)
  {
    std::vector<double> measures(mesh.n_cells());

#pragma omp parallel for num_threads(std::max(1, threads)) schedule(static)
    for (Index cell = 0; cell < mesh.n_cells(); ++cell)
      measures[cell] = finite_element_cell_measure(mesh, cell);
    return measures;
  }

  std::vector<double>
  cell_measures(const PolyhedralMesh &mesh, int threads)
  {
    std::vector<double> measures(mesh.n_cells());

#pragma omp parallel for num_threads(std::max(1, threads)) schedule(static)
    for (Index cell = 0; cell < mesh.n_cells(); ++cell)
      measures[cell] = mesh.dim == 2 ?
                         polygon_area(polygon_of(mesh, cell)) :
                         polyhedron_volume(face_loops(mesh, cell));
    return measures;
  }
} // namespace fsci::transfer
