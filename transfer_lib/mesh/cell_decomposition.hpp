// Internal to transfer_lib: the split of a standard cell into simplices, used
// for its measure, its validation and as the clipping geometry of the
// projection.
//
// quadrilateral -> 2 triangles (diagonal 0-2); prism -> 3 tetrahedra with the
// diagonal of each quadrilateral face through that face's smallest global
// node, which makes two cells that share a face split it the same way
// (Dompierre et al.); hexahedron with planar faces -> 6 tetrahedra around
// the main diagonal that starts at the node of smallest global index (exact:
// the union is the cell); hexahedron with a warped face -> 12 tetrahedra,
// each joining the cell centre (the image of the reference centre) to one
// triangle of a face split through the face's smallest global node. The
// warped case replaces each bilinear face by two triangles, the same two in
// both cells of the face, so a conforming mesh is still tiled without gaps or
// overlaps; the sub-simplices then differ from the trilinear cell by the
// order of the warp.
//
// Every sub-simplex is listed with the orientation that is positive on the
// reference cell, so its signed measure is negative exactly where the cell
// is inverted.
#pragma once

#include "transfer_lib/mesh/mesh.hpp"

#include <array>

namespace fsci::transfer::internal
{
  // Local node number of the cell centre in a decomposition that uses it.
  constexpr int cell_centre = 8;

  // The faces of a hexahedron in gmsh/VTK node order, each a loop
  // counter-clockwise seen from outside the positively oriented cell; shared
  // by the planarity test of the split and the clipping of planar hexahedra.
  inline constexpr std::array<std::array<int, 4>, 6> hexahedron_faces{
    {{0, 3, 2, 1},
     {4, 5, 6, 7},
     {0, 1, 5, 4},
     {1, 2, 6, 5},
     {2, 3, 7, 6},
     {3, 0, 4, 7}}};

  struct CellDecomposition
  {
    int  n_simplices       = 0;
    int  nodes_per_simplex = 0;
    bool uses_centre       = false;
    // The union of the sub-simplices is the cell itself (simplices,
    // quadrilaterals, and 3D cells whose faces are planar).
    bool                               exact = true;
    std::array<std::array<int, 4>, 12> simplices{}; // local node numbers
  };

  // `global_nodes` are the cell's node indices (nodes_per_cell(type) of
  // them; only their order matters) and `positions` their coordinates (z = 0
  // in 2D), which decide whether a hexahedron's faces are planar.
  CellDecomposition
  decompose(CellType                     type,
            const Index                 *global_nodes,
            const std::array<double, 3> *positions);

  // The centre of a cell: the mean of its nodes.
  std::array<double, 3>
  centre_of(CellType type, const std::array<double, 3> *positions);
} // namespace fsci::transfer::internal
