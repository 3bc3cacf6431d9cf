// Surfaces for the mortar tests: curves (2D) and structured patches (3D)
// mapped from a parameter domain, with a deterministic in-plane distortion
// of the interior parameter nodes for non-matching, non-uniform meshes.
#pragma once

#include "transfer_lib/mortar/surface_mortar.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace fsci::transfer::mortar_test
{
  using Point3 = std::array<double, 3>;

  // Parameter node i of n on [0, 1], moved by up to `distortion` of a cell
  // in a deterministic pattern (end points fixed).
  inline double
  parameter_node(const int    i,
                 const int    n,
                 const double distortion,
                 const int    salt)
  {
    const double u = static_cast<double>(i) / n;
    if (i == 0 || i == n)
      return u;
    return u + distortion / n * std::sin(12.9898 * (i + 1) + 78.233 * salt);
  }

  // A 2D curve u -> map(u) with n segments. The segments run with growing u;
  // with `reverse` they run the other way, flipping the normal (dy, -dx).
  inline SurfaceMesh
  curve_surface(const int                                           n,
                const std::function<std::array<double, 2>(double)> &map,
                const bool                                          reverse,
                const double                                        distortion,
                const std::string                                  &name)
  {
    SurfaceMesh surface;
    surface.dim  = 2;
    surface.name = name;
    for (int i = 0; i <= n; ++i)
      {
        const std::array<double, 2> x =
          map(parameter_node(i, n, distortion, 1));
        surface.points.push_back(x[0]);
        surface.points.push_back(x[1]);
      }
    for (Index i = 0; i < n; ++i)
      if (reverse)
        surface.add_cell({i + 1, i});
      else
        surface.add_cell({i, i + 1});
    return surface;
  }

  enum class Faces
  {
    triangles,
    quadrilaterals
  };

  // A 3D patch (u, v) in [0, 1]^2 -> map(u, v) with nx x ny cells, split into
  // triangles (alternating diagonals) or kept as quadrilaterals. The cells
  // are counter-clockwise in (u, v); `reverse` flips them. With
  // `tensor_distortion` the parameter lines stay straight (rectangles in
  // (u, v): the nodes move along the axes only); otherwise every interior
  // node moves on its own.
  inline SurfaceMesh
  patch_surface(const int                                    nx,
                const int                                    ny,
                const Faces                                  faces,
                const std::function<Point3(double, double)> &map,
                const bool                                   reverse,
                const double                                 distortion,
                const bool                                   tensor_distortion,
                const std::string                           &name)
  {
    SurfaceMesh surface;
    surface.dim  = 3;
    surface.name = name;
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i)
        {
          double u = parameter_node(i, nx, distortion, 2);
          double v = parameter_node(j, ny, distortion, 3);
          if (!tensor_distortion && i > 0 && i < nx && j > 0 && j < ny)
            {
              u = parameter_node(i, nx, distortion, 5 + 7 * j);
              v = parameter_node(j, ny, distortion, 11 + 3 * i);
            }
          const Point3 x = map(u, v);
          surface.points.insert(surface.points.end(), x.begin(), x.end());
        }
    auto node = [&](const int i, const int j)
      { return static_cast<Index>(j * (nx + 1) + i); };
    auto add = [&](std::vector<Index> nodes)
      {
        if (reverse)
          std::reverse(nodes.begin() + 1, nodes.end());
        surface.add_cell(nodes);
      };
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        {
          const Index a = node(i, j), b = node(i + 1, j),
                      c = node(i + 1, j + 1), d = node(i, j + 1);
          if (faces == Faces::quadrilaterals)
            add({a, b, c, d});
          else if ((i + j) % 2 == 0)
            {
              add({a, b, c});
              add({a, c, d});
            }
          else
            {
              add({a, b, d});
              add({b, c, d});
            }
        }
    return surface;
  }

  // Σ_j A_kj of a CSR row.
  inline double
  row_sum(const SparseMatrix &matrix, const Index row)
  {
    double sum = 0.0;
    for (std::int64_t i = matrix.row_offsets[row];
         i < matrix.row_offsets[row + 1];
         ++i)
      sum += matrix.values[i];
    return sum;
  }

  inline double
  total(const SparseMatrix &matrix)
  {
    double sum = 0.0;
    for (const double value : matrix.values)
      sum += value;
    return sum;
  }

  // Nodes on the boundary of the surface: the end nodes of a 2D curve, the
  // nodes of edges with one adjacent cell in 3D.
  inline std::vector<bool>
  boundary_nodes(const SurfaceMesh &surface)
  {
    std::map<std::pair<Index, Index>, int> edge_cells;
    std::vector<int>                       node_cells(surface.n_nodes(), 0);
    for (Index cell = 0; cell < surface.n_cells(); ++cell)
      {
        const int    n     = surface.n_cell_nodes(cell);
        const Index *nodes = surface.nodes_of(cell);
        for (int i = 0; i < n; ++i)
          {
            ++node_cells[nodes[i]];
            const Index a = nodes[i], b = nodes[(i + 1) % n];
            ++edge_cells[{std::min(a, b), std::max(a, b)}];
          }
      }
    std::vector<bool> boundary(surface.n_nodes(), false);
    if (surface.dim == 2)
      for (Index node = 0; node < surface.n_nodes(); ++node)
        boundary[node] = node_cells[node] < 2;
    else
      for (const auto &[edge, count] : edge_cells)
        if (count == 1)
          boundary[edge.first] = boundary[edge.second] = true;
    return boundary;
  }

  inline Point3
  node_point(const SurfaceMesh &surface, const Index node)
  {
    Point3 x{0.0, 0.0, 0.0};
    for (int d = 0; d < surface.dim; ++d)
      x[d] = surface.points[static_cast<std::size_t>(node) * surface.dim + d];
    return x;
  }
} // namespace fsci::transfer::mortar_test
