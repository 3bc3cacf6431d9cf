// The two kinds of mesh that transfer_lib projects between.
//
// A FiniteElementMesh carries a nodal P1/Q1 space (the solid, deal.II side):
// standard cells given by their nodes. A PolyhedralMesh carries a cell-wise
// constant P0 space (the fluid, OpenFOAM side): convex polygons in 2D and
// convex polyhedra given by their faces in 3D. Both are plain arrays so that a
// caller can fill them from any solver without a dependency on it.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace fsci::transfer
{
  using Index = std::int32_t;

  // Node ordering of the standard cells follows gmsh (and VTK) for the first
  // order elements:
  //   triangle (3), quadrilateral (4, counter-clockwise), tetrahedron (4),
  //   hexahedron (8: bottom face 0-1-2-3 counter-clockwise seen from above,
  //   top face 4-5-6-7 above it), prism (6: triangle 0-1-2, triangle 3-4-5
  //   above it).
  enum class CellType
  {
    triangle,
    quadrilateral,
    tetrahedron,
    hexahedron,
    prism
  };

  // Number of nodes and the dimension of a standard cell.
  int
  nodes_per_cell(CellType type);
  int
  dimension_of(CellType type);
  const char *
  name_of(CellType type);

  // Every error about bad input derives from this, and its message names the
  // mesh (its source file when known) and the offending cell or node.
  class InputError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  struct FiniteElementMesh
  {
    int                   dim = 0;      // 2 or 3; points have `dim` coordinates
    std::vector<double>   points;       // dim * n_nodes
    std::vector<CellType> cell_types;   // n_cells
    std::vector<Index>    cell_offsets; // n_cells + 1, into cell_nodes
    std::vector<Index>    cell_nodes;
    std::string           name = "solid mesh"; // used in error messages

    Index
    n_nodes() const
    {
      return dim == 0 ? 0 : static_cast<Index>(points.size() / dim);
    }
    Index
    n_cells() const
    {
      return static_cast<Index>(cell_types.size());
    }

    void
    add_cell(CellType type, const std::vector<Index> &nodes);
  };

  struct PolyhedralMesh
  {
    int                 dim = 0; // 2 or 3
    std::vector<double> points;  // dim * n_points
    // 2D: each cell is one convex polygon, its vertex loop counter-clockwise
    //     in cell_vertices[cell_offsets[c] .. cell_offsets[c+1]).
    // 3D: each cell is a list of faces in cell_faces[cell_offsets[c] ..
    //     cell_offsets[c+1]); face f has the vertex loop
    //     face_vertices[face_offsets[f] .. face_offsets[f+1]), oriented
    //     either way (orientation is recovered from the cell centre).
    std::vector<Index> cell_offsets;  // n_cells + 1
    std::vector<Index> cell_vertices; // 2D only
    std::vector<Index> cell_faces;    // 3D only
    std::vector<Index> face_offsets;  // 3D only, n_faces + 1
    std::vector<Index> face_vertices; // 3D only
    std::string        name = "fluid mesh";

    Index
    n_cells() const
    {
      return cell_offsets.empty() ? 0 :
                                    static_cast<Index>(cell_offsets.size() - 1);
    }
    Index
    n_points() const
    {
      return dim == 0 ? 0 : static_cast<Index>(points.size() / dim);
    }
  };

  // Checks a mesh before any work starts: dimension 2 or 3, cells of the
  // mesh's dimension, node indices in range, no NaN or infinite coordinate,
  // no inverted or degenerate cell (non-positive measure, relative to the
  // cell's size; a quadrilateral, hexahedron or prism must also not fold
  // over at any corner). A polyhedral cell must moreover be convex (2D: a
  // counter-clockwise loop without reflex angle; 3D: faces of non-zero area
  // with every vertex inside each face plane). Throws InputError naming the
  // mesh, the cell and the reason.
  // An empty mesh is an error too: a caller that means "no solid" passes none.
  // The cells are checked on `threads` threads; the error reported is that
  // of the smallest failing cell whatever their number.
  void
  validate(const FiniteElementMesh &mesh, int threads = 1);
  void
  validate(const PolyhedralMesh &mesh, int threads = 1);

  // The cells of a finite element mesh seen as convex polytopes, for a P0
  // space on them (a gmsh fluid mesh, or P0 targets in tests). The mesh is
  // validated first. Hexahedra and prisms with a non-planar quadrilateral
  // face (a corner farther than 1e-10 times the cell size from the plane of
  // the other three) are not convex polytopes: they are rejected with an
  // InputError. The result keeps the mesh's name unless that is the default
  // "solid mesh" (then it is the polyhedral default "fluid mesh").
  PolyhedralMesh
  to_polyhedral(const FiniteElementMesh &mesh);

  // Measure (area in 2D, volume in 3D) of every cell.
  // For finite element cells: the measure of the cell's split into
  // simplices (see mesh/cell_decomposition.hpp), which is the exact measure
  // for planar faces.
  std::vector<double>
  cell_measures(const FiniteElementMesh &mesh, int threads = 1);
  std::vector<double>
  cell_measures(const PolyhedralMesh &mesh, int threads = 1);
} // namespace fsci::transfer
