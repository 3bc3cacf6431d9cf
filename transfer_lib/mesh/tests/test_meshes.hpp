// Meshes built in code for the tests of transfer_lib: structured grids of
// every cell type on a box, optionally perturbed and rotated.
#pragma once

#include "transfer_lib/mesh/mesh.hpp"

#include <array>
#include <cmath>
#include <random>

namespace fsci::transfer::testing
{
  struct Box
  {
    std::array<double, 3> lower{0.0, 0.0, 0.0};
    std::array<double, 3> upper{1.0, 1.0, 1.0};
  };

  // Nodes of an n[0] x n[1] (x n[2]) grid of cells, x fastest.
  inline FiniteElementMesh
  grid_points(int dim, const std::array<int, 3> &n, const Box &box)
  {
    FiniteElementMesh mesh;
    mesh.dim = dim;
    for (int k = 0; k <= (dim == 3 ? n[2] : 0); ++k)
      for (int j = 0; j <= n[1]; ++j)
        for (int i = 0; i <= n[0]; ++i)
          {
            const std::array<int, 3> index{i, j, k};
            for (int d = 0; d < dim; ++d)
              mesh.points.push_back(
                box.lower[d] + (box.upper[d] - box.lower[d]) * index[d] / n[d]);
          }
    return mesh;
  }

  inline Index
  grid_node(const std::array<int, 3> &n, int i, int j, int k = 0)
  {
    return i + (n[0] + 1) * (j + (n[1] + 1) * k);
  }

  // 2D: each square split into two triangles (alternating diagonals when
  // `alternate`); 3D: each cube into six tetrahedra around its main diagonal.
  inline FiniteElementMesh
  simplex_grid(int                       dim,
               const std::array<int, 3> &n,
               const Box                &box       = {},
               bool                      alternate = false)
  {
    FiniteElementMesh mesh = grid_points(dim, n, box);
    if (dim == 2)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
          {
            const Index a = grid_node(n, i, j), b = grid_node(n, i + 1, j),
                        c = grid_node(n, i + 1, j + 1),
                        d = grid_node(n, i, j + 1);
            if (alternate && (i + j) % 2 == 1)
              {
                mesh.add_cell(CellType::triangle, {a, b, d});
                mesh.add_cell(CellType::triangle, {b, c, d});
              }
            else
              {
                mesh.add_cell(CellType::triangle, {a, b, c});
                mesh.add_cell(CellType::triangle, {a, c, d});
              }
          }
    else
      for (int k = 0; k < n[2]; ++k)
        for (int j = 0; j < n[1]; ++j)
          for (int i = 0; i < n[0]; ++i)
            {
              // Corner c has the offsets of its bits; the six tetrahedra walk
              // from corner 0 to corner 7 along the edges in every order.
              auto corner = [&](int bits) {
                return grid_node(n,
                                 i + (bits & 1),
                                 j + ((bits >> 1) & 1),
                                 k + ((bits >> 2) & 1));
              };
              const int paths[6][2] = {
                {1, 3}, {1, 5}, {2, 3}, {2, 6}, {4, 5}, {4, 6}};
              for (const auto &path : paths)
                {
                  std::vector<Index> tet{corner(0),
                                         corner(path[0]),
                                         corner(path[1]),
                                         corner(7)};
                  // Orientation: positive when the walk x, y, z is even.
                  const bool even = (path[0] == 1 && path[1] == 3) ||
                                    (path[0] == 2 && path[1] == 6) ||
                                    (path[0] == 4 && path[1] == 5);
                  if (!even)
                    std::swap(tet[1], tet[2]);
                  mesh.add_cell(CellType::tetrahedron, tet);
                }
            }
    return mesh;
  }

  // Quadrilaterals (2D) or hexahedra (3D), gmsh node order.
  inline FiniteElementMesh
  tensor_grid(int dim, const std::array<int, 3> &n, const Box &box = {})
  {
    FiniteElementMesh mesh = grid_points(dim, n, box);
    if (dim == 2)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
          mesh.add_cell(CellType::quadrilateral,
                        {grid_node(n, i, j),
                         grid_node(n, i + 1, j),
                         grid_node(n, i + 1, j + 1),
                         grid_node(n, i, j + 1)});
    else
      for (int k = 0; k < n[2]; ++k)
        for (int j = 0; j < n[1]; ++j)
          for (int i = 0; i < n[0]; ++i)
            mesh.add_cell(CellType::hexahedron,
                          {grid_node(n, i, j, k),
                           grid_node(n, i + 1, j, k),
                           grid_node(n, i + 1, j + 1, k),
                           grid_node(n, i, j + 1, k),
                           grid_node(n, i, j, k + 1),
                           grid_node(n, i + 1, j, k + 1),
                           grid_node(n, i + 1, j + 1, k + 1),
                           grid_node(n, i, j + 1, k + 1)});
    return mesh;
  }

  // Each cube split into two prisms (triangles in x-y, extruded in z).
  inline FiniteElementMesh
  prism_grid(const std::array<int, 3> &n, const Box &box = {})
  {
    FiniteElementMesh mesh = grid_points(3, n, box);
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
          {
            auto node = [&](int di, int dj, int dk) {
              return grid_node(n, i + di, j + dj, k + dk);
            };
            mesh.add_cell(CellType::prism,
                          {node(0, 0, 0),
                           node(1, 0, 0),
                           node(1, 1, 0),
                           node(0, 0, 1),
                           node(1, 0, 1),
                           node(1, 1, 1)});
            mesh.add_cell(CellType::prism,
                          {node(0, 0, 0),
                           node(1, 1, 0),
                           node(0, 1, 0),
                           node(0, 0, 1),
                           node(1, 1, 1),
                           node(0, 1, 1)});
          }
    return mesh;
  }

  // Moves every node that is not on the boundary of `box` by a random
  // vector of at most `amplitude` in each coordinate (reproducible).
  inline void
  perturb_interior(FiniteElementMesh &mesh,
                   double             amplitude,
                   const Box         &box  = {},
                   unsigned           seed = 1)
  {
    std::mt19937                           generator(seed);
    std::uniform_real_distribution<double> offset(-amplitude, amplitude);
    for (Index node = 0; node < mesh.n_nodes(); ++node)
      {
        bool on_boundary = false;
        for (int d = 0; d < mesh.dim; ++d)
          {
            const double x = mesh.points[node * mesh.dim + d];
            on_boundary = on_boundary || std::abs(x - box.lower[d]) < 1e-12 ||
                          std::abs(x - box.upper[d]) < 1e-12;
          }
        for (int d = 0; d < mesh.dim; ++d)
          {
            const double shift = offset(generator);
            if (!on_boundary)
              mesh.points[node * mesh.dim + d] += shift;
          }
      }
  }

  // Rotation about the z axis (2D: about the origin) by `angle`, then about
  // the x axis by `tilt` in 3D.
  inline void
  rotate(std::vector<double> &points, int dim, double angle, double tilt = 0.0)
  {
    for (std::size_t p = 0; p < points.size() / dim; ++p)
      {
        double      *x  = &points[p * dim];
        const double x0 = std::cos(angle) * x[0] - std::sin(angle) * x[1];
        const double y0 = std::sin(angle) * x[0] + std::cos(angle) * x[1];
        x[0]            = x0;
        x[1]            = y0;
        if (dim == 3)
          {
            const double y1 = std::cos(tilt) * x[1] - std::sin(tilt) * x[2];
            const double z1 = std::sin(tilt) * x[1] + std::cos(tilt) * x[2];
            x[1]            = y1;
            x[2]            = z1;
          }
      }
  }

  // Every point moved by the same vector.
  inline void
  translate(std::vector<double>         &points,
            int                          dim,
            const std::array<double, 3> &shift)
  {
    for (std::size_t p = 0; p < points.size() / dim; ++p)
      for (int d = 0; d < dim; ++d)
        points[p * dim + d] += shift[d];
  }
} // namespace fsci::transfer::testing
