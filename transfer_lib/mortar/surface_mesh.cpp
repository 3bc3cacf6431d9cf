// SurfaceMesh: construction, validation, nodal normals and the Householder
// frame of a normal.
#include "transfer_lib/mortar/surface_geometry.hpp"
#include "transfer_lib/mortar/surface_mortar.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace fsci::transfer
{
  namespace
  {
    using namespace surface_geometry;

    [[noreturn]] void
    fail(const SurfaceMesh &surface, const std::string &what)
    {
      throw InputError("surface '" + surface.name + "': " + what);
    }

    [[noreturn]] void
    fail_cell(const SurfaceMesh &surface,
              const Index        cell,
              const std::string &what)
    {
      fail(surface, "cell " + std::to_string(cell) + ": " + what);
    }

    void
    validate_cell_geometry(const SurfaceMesh &surface,
                           const Index        cell,
                           const double       surface_diameter)
    {
      const CellNodes nodes        = cell_nodes(surface, cell);
      double          longest_edge = 0.0;
      for (int i = 0; i < nodes.count; ++i)
        longest_edge =
          std::max(longest_edge,
                   norm(nodes.x[(i + 1) % nodes.count] - nodes.x[i]));
      // Relative tolerances: a cell is degenerate when its measure is
      // round-off compared with its own size (the surface's for a segment,
      // whose only size is its length).
      constexpr double relative_tolerance = 1e-12;
      if (surface.dim == 2)
        {
          if (longest_edge <= relative_tolerance * surface_diameter)
            fail_cell(surface, cell, "degenerate segment (zero length)");
          return;
        }
      const Vector3 area = area_vector(nodes, surface.dim);
      if (norm(area) <= relative_tolerance * longest_edge * longest_edge)
        fail_cell(surface,
                  cell,
                  nodes.count == 3 ? "degenerate triangle (zero area)" :
                                     "degenerate quadrilateral (zero area)");
      if (nodes.count == 4)
        {
          // Each corner must turn the same way as the cell's normal: this
          // rejects inverted, non-convex and folded (bow-tie) loops.
          const Vector3 normal = area;
          for (int i = 0; i < 4; ++i)
            {
              const Vector3 to_next     = nodes.x[(i + 1) % 4] - nodes.x[i];
              const Vector3 to_previous = nodes.x[(i + 3) % 4] - nodes.x[i];
              const double  turn =
                dot(cross(to_next, to_previous), normal) / norm(normal);
              if (turn <= relative_tolerance * longest_edge * longest_edge)
                fail_cell(surface,
                          cell,
                          "inverted, non-convex or folded quadrilateral "
                          "(corner " +
                            std::to_string(i) + ")");
            }
        }
    }
  } // namespace

  void
  SurfaceMesh::add_cell(const std::vector<Index> &nodes)
  {
    if (cell_offsets.empty())
      cell_offsets.push_back(0);
    cell_nodes.insert(cell_nodes.end(), nodes.begin(), nodes.end());
    cell_offsets.push_back(static_cast<Index>(cell_nodes.size()));
  }

  void
  validate(const SurfaceMesh &surface)
  {
    if (surface.dim != 2 && surface.dim != 3)
      fail(surface,
           "dimension " + std::to_string(surface.dim) + " is not 2 or 3");
    if (surface.points.size() % surface.dim != 0)
      fail(surface,
           "the points array has " + std::to_string(surface.points.size()) +
             " values, not a multiple of the dimension " +
             std::to_string(surface.dim));
    const Index n_nodes = surface.n_nodes();
    if (n_nodes == 0)
      fail(surface, "no nodes");
    for (Index node = 0; node < n_nodes; ++node)
      for (int d = 0; d < surface.dim; ++d)
        if (!std::isfinite(
              surface.points[static_cast<std::size_t>(node) * surface.dim + d]))
          fail(surface,
               "node " + std::to_string(node) + " has a non-finite coordinate");

    if (surface.cell_offsets.empty() || surface.cell_offsets.front() != 0 ||
        surface.cell_offsets.back() !=
          static_cast<Index>(surface.cell_nodes.size()))
      fail(surface,
           "cell_offsets must start at 0 and end at the size of cell_nodes");
    if (surface.n_cells() == 0)
      fail(surface, "no cells");
    if (!surface.volume_node_ids.empty() &&
        surface.volume_node_ids.size() != static_cast<std::size_t>(n_nodes))
      fail(surface,
           "volume_node_ids has " +
             std::to_string(surface.volume_node_ids.size()) + " entries for " +
             std::to_string(n_nodes) + " nodes");

    std::array<double, 3> lower{0.0, 0.0, 0.0};
    std::array<double, 3> upper{0.0, 0.0, 0.0};
    for (int d = 0; d < surface.dim; ++d)
      {
        lower[d] = upper[d] = surface.points[d];
        for (Index node = 1; node < n_nodes; ++node)
          {
            const double x =
              surface.points[static_cast<std::size_t>(node) * surface.dim + d];
            lower[d] = std::min(lower[d], x);
            upper[d] = std::max(upper[d], x);
          }
      }
    const double surface_diameter = norm(upper - lower);

    for (Index cell = 0; cell < surface.n_cells(); ++cell)
      {
        const int n_cell_nodes = surface.n_cell_nodes(cell);
        if (surface.dim == 2 && n_cell_nodes != 2)
          fail_cell(surface,
                    cell,
                    "has " + std::to_string(n_cell_nodes) +
                      " nodes; a 2D surface cell is a segment of 2 nodes");
        if (surface.dim == 3 && n_cell_nodes != 3 && n_cell_nodes != 4)
          fail_cell(surface,
                    cell,
                    "has " + std::to_string(n_cell_nodes) +
                      " nodes; a 3D surface cell is a triangle (3) or a "
                      "quadrilateral (4)");
        const Index *nodes = surface.nodes_of(cell);
        for (int i = 0; i < n_cell_nodes; ++i)
          {
            if (nodes[i] < 0 || nodes[i] >= n_nodes)
              fail_cell(surface,
                        cell,
                        "node index " + std::to_string(nodes[i]) +
                          " out of range [0, " + std::to_string(n_nodes) + ")");
            for (int j = 0; j < i; ++j)
              if (nodes[j] == nodes[i])
                fail_cell(surface,
                          cell,
                          "repeated node " + std::to_string(nodes[i]) +
                            " (degenerate cell)");
          }
        validate_cell_geometry(surface, cell, surface_diameter);
      }
  }

  void
  orient_cells_outward(SurfaceMesh               &surface,
                       const std::vector<double> &inside_points)
  {
    validate(surface);
    const int dim = surface.dim;
    if (inside_points.size() !=
        static_cast<std::size_t>(surface.n_cells()) * dim)
      fail(surface,
           "orient_cells_outward: " + std::to_string(inside_points.size()) +
             " inside point coordinates for " +
             std::to_string(surface.n_cells()) + " cells of dimension " +
             std::to_string(dim));
    for (Index cell = 0; cell < surface.n_cells(); ++cell)
      {
        const CellNodes nodes = cell_nodes(surface, cell);
        const Vector3   area  = area_vector(nodes, dim);
        Vector3         centre{0.0, 0.0, 0.0};
        for (int a = 0; a < nodes.count; ++a)
          centre = centre + (1.0 / nodes.count) * nodes.x[a];
        Vector3 to_inside{0.0, 0.0, 0.0};
        for (int d = 0; d < dim; ++d)
          to_inside[d] =
            inside_points[static_cast<std::size_t>(cell) * dim + d] - centre[d];
        const double side = dot(area, to_inside);
        if (!std::isfinite(side) ||
            std::abs(side) <= 1e-12 * norm(area) * norm(to_inside))
          fail_cell(surface,
                    cell,
                    "its inside point lies in the cell's plane (or is not "
                    "finite): the outward side is undefined");
        if (side > 0.0)
          {
            // A segment swaps its two nodes; a loop is reversed after its
            // first node, which keeps a quadrilateral a loop.
            Index *first =
              surface.cell_nodes.data() + surface.cell_offsets[cell];
            std::reverse(first + (nodes.count == 2 ? 0 : 1),
                         first + nodes.count);
          }
      }
  }

  std::vector<double>
  nodal_normals(const SurfaceMesh &surface)
  {
    const int           dim = surface.dim;
    std::vector<double> normals(static_cast<std::size_t>(surface.n_nodes()) *
                                  dim,
                                0.0);
    for (Index cell = 0; cell < surface.n_cells(); ++cell)
      {
        const Vector3 area  = area_vector(cell_nodes(surface, cell), dim);
        const Index  *nodes = surface.nodes_of(cell);
        for (int i = 0; i < surface.n_cell_nodes(cell); ++i)
          for (int d = 0; d < dim; ++d)
            normals[static_cast<std::size_t>(nodes[i]) * dim + d] += area[d];
      }
    for (Index node = 0; node < surface.n_nodes(); ++node)
      {
        double *normal = normals.data() + static_cast<std::size_t>(node) * dim;
        double  length = 0.0;
        for (int d = 0; d < dim; ++d)
          length += normal[d] * normal[d];
        length = std::sqrt(length);
        if (length > 0.0)
          for (int d = 0; d < dim; ++d)
            normal[d] /= length;
      }
    return normals;
  }

  std::vector<double>
  householder_frame(const double *normal, const int dim)
  {
    if (dim != 2 && dim != 3)
      throw InputError("householder_frame: dimension " + std::to_string(dim) +
                       " is not 2 or 3");
    double length_squared = 0.0;
    for (int d = 0; d < dim; ++d)
      length_squared += normal[d] * normal[d];
    if (!(std::abs(std::sqrt(length_squared) - 1.0) <= 1e-10))
      throw InputError("householder_frame: the normal is not a unit vector "
                       "(length " +
                       std::to_string(std::sqrt(length_squared)) + ")");
    // H = I - 2 v v^T / |v|^2 with v = n + s e_1, s = sign(n_1): adding
    // rather than subtracting e_1 avoids cancellation, and H n = -s e_1.
    // Flipping the sign of the first row by -s then gives O n = e_1 while O
    // stays orthogonal.
    const double          sign = normal[0] >= 0.0 ? 1.0 : -1.0;
    std::array<double, 3> v{normal[0] + sign, 0.0, 0.0};
    for (int d = 1; d < dim; ++d)
      v[d] = normal[d];
    double v_squared = 0.0;
    for (int d = 0; d < dim; ++d)
      v_squared += v[d] * v[d];
    std::vector<double> frame(static_cast<std::size_t>(dim) * dim);
    for (int row = 0; row < dim; ++row)
      for (int column = 0; column < dim; ++column)
        {
          const double householder =
            (row == column ? 1.0 : 0.0) - 2.0 * v[row] * v[column] / v_squared;
          frame[row * dim + column] =
            row == 0 ? -sign * householder : householder;
        }
    return frame;
  }
} // namespace fsci::transfer
