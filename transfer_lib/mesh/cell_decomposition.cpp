#include "transfer_lib/mesh/cell_decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fsci::transfer::internal
{
  namespace
  {
    using Point = std::array<double, 3>;

    double
    reference_volume(const Point &a,
                     const Point &b,
                     const Point &c,
                     const Point &d)
    {
      const Point u{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      const Point v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      const Point w{d[0] - a[0], d[1] - a[1], d[2] - a[2]};
      return u[0] * (v[1] * w[2] - v[2] * w[1]) -
             u[1] * (v[0] * w[2] - v[2] * w[0]) +
             u[2] * (v[0] * w[1] - v[1] * w[0]);
    }

    // Swaps two nodes of each tetrahedron that is negative on the reference
    // cell, so that the lists below need no hand-checked orientation.
    // Reference positions may include the centre at index cell_centre.
    template <std::size_t n_nodes>
    void
    orient_on_reference(CellDecomposition                &decomposition,
                        const std::array<Point, n_nodes> &reference)
    {
      for (int s = 0; s < decomposition.n_simplices; ++s)
        {
          auto &tet = decomposition.simplices[s];
          if (reference_volume(reference[tet[0]],
                               reference[tet[1]],
                               reference[tet[2]],
                               reference[tet[3]]) < 0.0)
            std::swap(tet[2], tet[3]);
        }
    }

    // The unit cube with the gmsh/VTK node numbering: node n sits at the
    // corner whose coordinates are the bits of hexahedron_bits[n].
    constexpr std::array<int, 8> hexahedron_bits{0, 1, 3, 2, 4, 5, 7, 6};

    int
    hexahedron_node_of_bits(int bits)
    {
      for (int n = 0; n < 8; ++n)
        if (hexahedron_bits[n] == bits)
          return n;
      throw std::logic_error("hexahedron corner out of range");
    }

    std::array<Point, 8>
    reference_hexahedron()
    {
      std::array<Point, 8> corners;
      for (int n = 0; n < 8; ++n)
        corners[n] = {double(hexahedron_bits[n] & 1),
                      double((hexahedron_bits[n] >> 1) & 1),
                      double((hexahedron_bits[n] >> 2) & 1)};
      return corners;
    }

    // Six tetrahedra around the diagonal from `corner` to the opposite
    // corner; the other six corners form a closed loop in which neighbours
    // differ by one coordinate.
    CellDecomposition
    hexahedron_around_diagonal(int corner)
    {
      static const std::array<CellDecomposition, 8> table = [] {
        std::array<CellDecomposition, 8> result;
        const auto                       reference = reference_hexahedron();
        for (int c = 0; c < 8; ++c)
          {
            const int bits     = hexahedron_bits[c];
            const int opposite = hexahedron_node_of_bits(bits ^ 7);
            const std::array<int, 6> loop{
              bits ^ 1, bits ^ 3, bits ^ 2, bits ^ 6, bits ^ 4, bits ^ 5};
            CellDecomposition &decomposition = result[c];
            decomposition.n_simplices        = 6;
            decomposition.nodes_per_simplex  = 4;
            for (int i = 0; i < 6; ++i)
              decomposition.simplices[i] = {c,
                                            opposite,
                                            hexahedron_node_of_bits(loop[i]),
                                            hexahedron_node_of_bits(
                                              loop[(i + 1) % 6])};
            orient_on_reference(decomposition, reference);
          }
        return result;
      }();
      return table[corner];
    }

    // Relative distance of a quadrilateral face's fourth corner from the
    // plane of the other three below which the face counts as planar.
    constexpr double planarity_tolerance = 1e-12;

    constexpr std::array<std::array<int, 4>, 3> prism_quadrilateral_faces{
      {{0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}}};

    template <std::size_t n_faces>
    bool
    faces_are_planar(const Point                                   *positions,
                     int                                            n_nodes,
                     const std::array<std::array<int, 4>, n_faces> &faces)
    {
      double size = 0.0;
      for (int n = 1; n < n_nodes; ++n)
        for (int d = 0; d < 3; ++d)
          size = std::max(size, std::abs(positions[n][d] - positions[0][d]));
      for (const auto &face : faces)
        {
          const Point &a = positions[face[0]], &b = positions[face[1]],
                      &c = positions[face[2]], &d = positions[face[3]];
          const Point  u{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
          const Point  v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
          const Point  w{d[0] - a[0], d[1] - a[1], d[2] - a[2]};
          const Point  normal{u[1] * v[2] - u[2] * v[1],
                             u[2] * v[0] - u[0] * v[2],
                             u[0] * v[1] - u[1] * v[0]};
          const double length =
            std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] +
                      normal[2] * normal[2]);
          const double distance =
            std::abs(normal[0] * w[0] + normal[1] * w[1] + normal[2] * w[2]);
          if (!(distance <=
                planarity_tolerance * length * std::max(size, 1e-300)))
            return false;
        }
      return true;
    }

    // Twelve tetrahedra from the centre to the face triangles, each face
    // split through its smallest global node.
    CellDecomposition
    hexahedron_around_centre(const Index *global_nodes)
    {
      static const std::array<Point, 9> reference = [] {
        std::array<Point, 9> corners;
        const auto           cube = reference_hexahedron();
        std::copy(cube.begin(), cube.end(), corners.begin());
        corners[cell_centre] = {0.5, 0.5, 0.5};
        return corners;
      }();
      CellDecomposition decomposition;
      decomposition.n_simplices       = 12;
      decomposition.nodes_per_simplex = 4;
      decomposition.uses_centre       = true;
      int s                           = 0;
      for (const auto &face : hexahedron_faces)
        {
          const Index smallest_02 =
            std::min(global_nodes[face[0]], global_nodes[face[2]]);
          const Index smallest_13 =
            std::min(global_nodes[face[1]], global_nodes[face[3]]);
          if (smallest_02 < smallest_13)
            {
              decomposition.simplices[s++] = {cell_centre,
                                              face[0],
                                              face[1],
                                              face[2]};
              decomposition.simplices[s++] = {cell_centre,
                                              face[0],
                                              face[2],
                                              face[3]};
            }
          else
            {
              decomposition.simplices[s++] = {cell_centre,
                                              face[0],
                                              face[1],
                                              face[3]};
              decomposition.simplices[s++] = {cell_centre,
                                              face[1],
                                              face[2],
                                              face[3]};
            }
        }
      orient_on_reference(decomposition, reference);
      return decomposition;
    }

    // Prism split with the node of smallest global index moved to local
    // position 0 by a symmetry of the prism: then the two quadrilateral faces
    // through it are split through it, and the diagonal of the third face is
    // chosen by its own smallest node.
    CellDecomposition
    prism_split(const Index *global_nodes, const Point *positions)
    {
      const int smallest = static_cast<int>(
        std::min_element(global_nodes, global_nodes + 6) - global_nodes);
      // Symmetry: flip bottom and top if needed, then rotate the triangle.
      std::array<int, 6> local;
      const int          flip     = smallest >= 3 ? 3 : 0;
      const int          rotation = smallest % 3;
      for (int i = 0; i < 3; ++i)
        {
          local[i]     = (i + rotation) % 3 + flip;
          local[i + 3] = (i + rotation) % 3 + 3 - flip;
        }
      CellDecomposition decomposition;
      decomposition.n_simplices       = 3;
      decomposition.nodes_per_simplex = 4;
      const bool diagonal_1_5 =
        std::min(global_nodes[local[1]], global_nodes[local[5]]) <
        std::min(global_nodes[local[2]], global_nodes[local[4]]);
      const std::array<std::array<int, 4>, 3> pattern =
        diagonal_1_5 ?
          std::array<std::array<int, 4>, 3>{
            {{0, 1, 2, 5}, {0, 1, 5, 4}, {0, 4, 5, 3}}} :
          std::array<std::array<int, 4>, 3>{
            {{0, 1, 2, 4}, {0, 4, 2, 5}, {0, 4, 5, 3}}};
      for (int s = 0; s < 3; ++s)
        for (int k = 0; k < 4; ++k)
          decomposition.simplices[s][k] = local[pattern[s][k]];
      static const std::array<Point, 6> reference{
        {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}}};
      orient_on_reference(decomposition, reference);
      decomposition.exact =
        faces_are_planar(positions, 6, prism_quadrilateral_faces);
      return decomposition;
    }
  } // namespace

  std::array<double, 3>
  centre_of(CellType type, const std::array<double, 3> *positions)
  {
    const int             n = nodes_per_cell(type);
    std::array<double, 3> centre{0.0, 0.0, 0.0};
    for (int v = 0; v < n; ++v)
      for (int d = 0; d < 3; ++d)
        centre[d] += positions[v][d] / n;
    return centre;
  }

  CellDecomposition
  decompose(CellType                     type,
            const Index                 *global_nodes,
            const std::array<double, 3> *positions)
  {
    CellDecomposition decomposition;
    switch (type)
      {
        case CellType::triangle:
          decomposition.n_simplices       = 1;
          decomposition.nodes_per_simplex = 3;
          decomposition.simplices[0]      = {0, 1, 2, -1};
          return decomposition;
        case CellType::quadrilateral:
          // In 2D the edges are straight, so either diagonal tiles the
          // (convex) cell exactly.
          decomposition.n_simplices       = 2;
          decomposition.nodes_per_simplex = 3;
          decomposition.simplices[0]      = {0, 1, 2, -1};
          decomposition.simplices[1]      = {0, 2, 3, -1};
          return decomposition;
        case CellType::tetrahedron:
          decomposition.n_simplices       = 1;
          decomposition.nodes_per_simplex = 4;
          decomposition.simplices[0]      = {0, 1, 2, 3};
          return decomposition;
        case CellType::hexahedron:
          if (!faces_are_planar(positions, 8, hexahedron_faces))
            {
              decomposition       = hexahedron_around_centre(global_nodes);
              decomposition.exact = false;
              return decomposition;
            }
          return hexahedron_around_diagonal(static_cast<int>(
            std::min_element(global_nodes, global_nodes + 8) - global_nodes));
        case CellType::prism:
          return prism_split(global_nodes, positions);
      }
    throw std::logic_error("unknown cell type");
  }
} // namespace fsci::transfer::internal
