// Small vector helpers and the cell geometry shared by the validation, the
// nodal normals and the assembly of the mortar operator (internal header).
#pragma once

#include "transfer_lib/geometry/clipping.hpp"
#include "transfer_lib/mortar/surface_mortar.hpp"

#include <array>
#include <cmath>

namespace fsci::transfer::surface_geometry
{
  using geometry::cross;
  using geometry::dot;
  using geometry::Vector2;
  using geometry::Vector3;

  constexpr int max_cell_nodes = 4;

  inline Vector3
  operator-(const Vector3 &a, const Vector3 &b)
  {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  }
  inline Vector3
  operator+(const Vector3 &a, const Vector3 &b)
  {
    return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
  }
  inline Vector3
  operator*(const double s, const Vector3 &a)
  {
    return {s * a[0], s * a[1], s * a[2]};
  }
  inline double
  norm(const Vector3 &a)
  {
    return std::sqrt(dot(a, a));
  }

  // The nodes of a cell as 3D points (z = 0 in 2D).
  struct CellNodes
  {
    int                                 count = 0;
    std::array<Vector3, max_cell_nodes> x{};
  };

  inline CellNodes
  cell_nodes(const SurfaceMesh &surface, const Index cell)
  {
    CellNodes    result;
    const Index *nodes = surface.nodes_of(cell);
    result.count       = surface.n_cell_nodes(cell);
    for (int a = 0; a < result.count; ++a)
      {
        result.x[a] = {0.0, 0.0, 0.0};
        for (int d = 0; d < surface.dim; ++d)
          result.x[a][d] =
            surface
              .points[static_cast<std::size_t>(nodes[a]) * surface.dim + d];
      }
    return result;
  }

  // The area vector of a cell: its outward normal times its measure (length
  // in 2D: (dy, -dx)). A quadrilateral's is half the cross product of its
  // diagonals, exact for planar ones and the vector area of the node loop for
  // warped ones.
  inline Vector3
  area_vector(const CellNodes &cell, const int dim)
  {
    if (dim == 2)
      {
        const Vector3 edge = cell.x[1] - cell.x[0];
        return {edge[1], -edge[0], 0.0};
      }
    if (cell.count == 3)
      return 0.5 * cross(cell.x[1] - cell.x[0], cell.x[2] - cell.x[0]);
    return 0.5 * cross(cell.x[2] - cell.x[0], cell.x[3] - cell.x[1]);
  }
} // namespace fsci::transfer::surface_geometry
