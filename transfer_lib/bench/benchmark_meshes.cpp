#include "transfer_lib/bench/benchmark_meshes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fsci::transfer::bench
{
  int
  matching_fluid_subdivisions(const FiniteElementMesh &solid)
  {
    return static_cast<int>(std::lround(1.0 / mean_cell_box_size(solid)));
  }


  std::array<double, 3>
  rotate_about_solid_centre(const std::array<double, 3> &point)
  {
    const double x = point[0] - solid_cube_centre;
    const double y = point[1] - solid_cube_centre;
    const double z = point[2] - solid_cube_centre;

    const double cos_y = std::cos(rotation_about_y);
    const double sin_y = std::sin(rotation_about_y);
    const double x1    = cos_y * x + sin_y * z;
    const double z1    = -sin_y * x + cos_y * z;

    const double cos_x = std::cos(rotation_about_x);
    const double sin_x = std::sin(rotation_about_x);
    const double y2    = cos_x * y - sin_x * z1;
    const double z2    = sin_x * y + cos_x * z1;

    return {solid_cube_centre + x1,
            solid_cube_centre + y2,
            solid_cube_centre + z2};
  }


  FiniteElementMesh
  make_rotated_solid_cube(const int solid_subdivisions)
  {
    const int    m          = solid_subdivisions;
    const int    per_side   = m + 1;
    const double spacing    = solid_cube_side / m;
    const double lower_left = solid_cube_centre - 0.5 * solid_cube_side;

    FiniteElementMesh mesh;
    mesh.dim  = 3;
    mesh.name = "rotated solid cube (" + std::to_string(m) + "^3 x 6 tets)";
    mesh.points.reserve(3 * static_cast<std::size_t>(per_side) * per_side *
                        per_side);
    for (int k = 0; k < per_side; ++k)
      for (int j = 0; j < per_side; ++j)
        for (int i = 0; i < per_side; ++i)
          {
            const auto rotated =
              rotate_about_solid_centre({lower_left + i * spacing,
                                         lower_left + j * spacing,
                                         lower_left + k * spacing});
            mesh.points.insert(mesh.points.end(),
                               rotated.begin(),
                               rotated.end());
          }

    const auto node = [per_side](const int i, const int j, const int k) {
      return static_cast<Index>(i + per_side * (j + per_side * k));
    };

    // The Kuhn subdivision: one tetrahedron per order in which the path from
    // corner (0,0,0) to corner (1,1,1) of a sub-cube takes its three unit
    // steps. All sub-cubes share the main diagonal direction, so the
    // tetrahedra of neighbouring sub-cubes meet face to face.
    constexpr std::array<std::array<int, 3>, 6> step_orders = {{{{0, 1, 2}},
                                                                {{0, 2, 1}},
                                                                {{1, 0, 2}},
                                                                {{1, 2, 0}},
                                                                {{2, 0, 1}},
                                                                {{2, 1, 0}}}};

    mesh.cell_types.reserve(6 * static_cast<std::size_t>(m) * m * m);
    mesh.cell_offsets.reserve(6 * static_cast<std::size_t>(m) * m * m + 1);
    mesh.cell_nodes.reserve(24 * static_cast<std::size_t>(m) * m * m);
    mesh.cell_offsets.push_back(0);
    for (int k = 0; k < m; ++k)
      for (int j = 0; j < m; ++j)
        for (int i = 0; i < m; ++i)
          for (const auto &order : step_orders)
            {
              std::array<std::array<int, 3>, 4> corners{};
              for (int step = 0; step < 3; ++step)
                {
                  corners[step + 1]              = corners[step];
                  corners[step + 1][order[step]] = 1;
                }
              // Half of the step orders give negatively oriented
              // tetrahedra; swapping two vertices makes every cell positive in
              // gmsh's sense. corners[0] is the origin, so the orientation is
              // the determinant of the other three corners.
              const auto &a           = corners[1];
              const auto &b           = corners[2];
              const auto &c           = corners[3];
              const int   orientation = a[0] * (b[1] * c[2] - b[2] * c[1]) -
                                      a[1] * (b[0] * c[2] - b[2] * c[0]) +
                                      a[2] * (b[0] * c[1] - b[1] * c[0]);
              if (orientation < 0)
                std::swap(corners[1], corners[2]);

              for (const auto &corner : corners)
                mesh.cell_nodes.push_back(
                  node(i + corner[0], j + corner[1], k + corner[2]));
              mesh.cell_types.push_back(CellType::tetrahedron);
              mesh.cell_offsets.push_back(
                static_cast<Index>(mesh.cell_nodes.size()));
            }
    return mesh;
  }


  PolyhedralMesh
  make_fluid_box(const int fluid_subdivisions)
  {
    const int    n        = fluid_subdivisions;
    const int    per_side = n + 1;
    const double spacing  = 1.0 / n;

    PolyhedralMesh mesh;
    mesh.dim  = 3;
    mesh.name = "fluid box (" + std::to_string(n) + "^3 hexahedra)";
    mesh.points.reserve(3 * static_cast<std::size_t>(per_side) * per_side *
                        per_side);
    for (int k = 0; k < per_side; ++k)
      for (int j = 0; j < per_side; ++j)
        for (int i = 0; i < per_side; ++i)
          mesh.points.insert(mesh.points.end(),
                             {i * spacing, j * spacing, k * spacing});

    const auto point = [per_side](const int i, const int j, const int k) {
      return static_cast<Index>(i + per_side * (j + per_side * k));
    };

    // Faces are shared between neighbouring cells, as in OpenFOAM: first all
    // faces normal to x, then to y, then to z, each block lexicographic.
    const Index n_faces_per_direction = static_cast<Index>(per_side) * n * n;
    const auto  x_face = [n, per_side](const int i, const int j, const int k) {
      return static_cast<Index>(i + per_side * (j + n * k));
    };
    const auto y_face = [=](const int i, const int j, const int k) {
      return static_cast<Index>(n_faces_per_direction + i +
                                n * (j + per_side * k));
    };
    const auto z_face = [=](const int i, const int j, const int k) {
      return static_cast<Index>(2 * n_faces_per_direction + i +
                                n * (j + n * k));
    };

    mesh.face_offsets.reserve(3 * n_faces_per_direction + 1);
    mesh.face_vertices.reserve(12 *
                               static_cast<std::size_t>(n_faces_per_direction));
    mesh.face_offsets.push_back(0);
    const auto add_face = [&mesh](const std::array<Index, 4> &loop) {
      mesh.face_vertices.insert(mesh.face_vertices.end(),
                                loop.begin(),
                                loop.end());
      mesh.face_offsets.push_back(
        static_cast<Index>(mesh.face_vertices.size()));
    };
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < per_side; ++i)
          add_face({point(i, j, k),
                    point(i, j + 1, k),
                    point(i, j + 1, k + 1),
                    point(i, j, k + 1)});
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < per_side; ++j)
        for (int i = 0; i < n; ++i)
          add_face({point(i, j, k),
                    point(i, j, k + 1),
                    point(i + 1, j, k + 1),
                    point(i + 1, j, k)});
    for (int k = 0; k < per_side; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
          add_face({point(i, j, k),
                    point(i + 1, j, k),
                    point(i + 1, j + 1, k),
                    point(i, j + 1, k)});

    mesh.cell_offsets.reserve(static_cast<std::size_t>(n) * n * n + 1);
    mesh.cell_faces.reserve(6 * static_cast<std::size_t>(n) * n * n);
    mesh.cell_offsets.push_back(0);
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
          {
            mesh.cell_faces.insert(mesh.cell_faces.end(),
                                   {x_face(i, j, k),
                                    x_face(i + 1, j, k),
                                    y_face(i, j, k),
                                    y_face(i, j + 1, k),
                                    z_face(i, j, k),
                                    z_face(i, j, k + 1)});
            mesh.cell_offsets.push_back(
              static_cast<Index>(mesh.cell_faces.size()));
          }
    return mesh;
  }


  double
  mean_cell_box_size(const FiniteElementMesh &mesh)
  {
    double total_box_volume = 0.0;
    for (Index cell = 0; cell < mesh.n_cells(); ++cell)
      {
        std::array<double, 3> lower, upper;
        lower.fill(std::numeric_limits<double>::max());
        upper.fill(std::numeric_limits<double>::lowest());
        for (Index v = mesh.cell_offsets[cell]; v < mesh.cell_offsets[cell + 1];
             ++v)
          for (int d = 0; d < 3; ++d)
            {
              const double x = mesh.points[3 * mesh.cell_nodes[v] + d];
              lower[d]       = std::min(lower[d], x);
              upper[d]       = std::max(upper[d], x);
            }
        total_box_volume +=
          (upper[0] - lower[0]) * (upper[1] - lower[1]) * (upper[2] - lower[2]);
      }
    return std::cbrt(total_box_volume / mesh.n_cells());
  }
} // namespace fsci::transfer::bench
