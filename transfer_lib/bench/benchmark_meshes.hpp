// The meshes of the transfer benchmark, built in code so that both benchmark
// executables (transfer_lib's own and the deal.II peer) see exactly the same
// geometry, node numbering and cell numbering.
//
// Fluid: the unit box [0,1]^3 as a structured grid of n^3 hexahedral cells,
// stored as an OpenFOAM-like polyhedral mesh (shared quad faces).
// Solid: the cube [0.2,0.8]^3 as a structured grid of m^3 sub-cubes, each
// split into the 6 tetrahedra of the Kuhn (Freudenthal) subdivision, rotated
// about its centre by fixed angles about the x and y axes so that no solid
// face is parallel to a fluid face. The rotated cube stays inside the box
// (largest coordinate 0.9625).
#pragma once

#include "transfer_lib/mesh/mesh.hpp"

#include <array>

namespace fsci::transfer::bench
{
  // Side of the solid cube and its centre.
  constexpr double solid_cube_side   = 0.6;
  constexpr double solid_cube_centre = 0.5;
  // Rotation angles (radians): first about y, then about x.
  constexpr double rotation_about_y = 0.3;
  constexpr double rotation_about_x = 0.4;

  // Number of fluid cells per side such that a fluid cell has about the size
  // of the axis-aligned box of a solid cell (what the broad phase sees):
  // the nearest integer to 1 / mean_cell_box_size(solid).
  int
  matching_fluid_subdivisions(const FiniteElementMesh &solid);

  // The rotation applied to the solid, as a point map.
  std::array<double, 3>
  rotate_about_solid_centre(const std::array<double, 3> &point);

  // m^3 sub-cubes, 6 m^3 tetrahedra, (m+1)^3 nodes; node (i,j,k) has index
  // i + (m+1) (j + (m+1) k).
  FiniteElementMesh
  make_rotated_solid_cube(int solid_subdivisions);

  // n^3 cells; cell (i,j,k) has index i + n (j + n k) and occupies
  // [i/n,(i+1)/n] x [j/n,(j+1)/n] x [k/n,(k+1)/n].
  PolyhedralMesh
  make_fluid_box(int fluid_subdivisions);

  // Mean edge length of the axis-aligned bounding boxes of the solid cells
  // (the cube root of the mean box volume): the size the broad phase sees.
  double
  mean_cell_box_size(const FiniteElementMesh &mesh);
} // namespace fsci::transfer::bench
