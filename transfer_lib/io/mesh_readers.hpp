// Readers of the mesh files that the pipeline produces: gmsh .msh files for
// the solids (and for fluid meshes made with gmsh), OpenFOAM polyMesh
// directories for the fluid.
//
// Every reader returns the mesh types of mesh.hpp with `name` set to the path
// it was given, and throws InputError for any bad input; the message names
// the file, the line (or byte offset, or entry) and the reason.
#pragma once

#include "transfer_lib/mesh/mesh.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace fsci::transfer::io
{
  // A gmsh physical group: the bodies and boundaries of a scene are named by
  // them.
  struct PhysicalGroup
  {
    int         dim = 0;
    int         tag = 0;
    std::string name; // empty when the file gives no name
  };

  struct GmshMesh
  {
    FiniteElementMesh mesh;
    // Physical group of every cell of `mesh` (a tag of dimension mesh.dim), 0
    // for a cell in no physical group. A cell whose entity belongs to several
    // groups gets the requested one if a filter was given, else the first.
    std::vector<int> cell_physical_tags;
    // Every group of $PhysicalNames (all dimensions), in file order.
    std::vector<PhysicalGroup> physical_groups;
    // The gmsh tag of every node of `mesh`.
    std::vector<std::int64_t> node_tags;

    // Name of the group (dim, tag); empty when unnamed or unknown.
    std::string
    physical_name(int dim, int tag) const;
  };

  // Reads a gmsh mesh: MSH 4.1 (ASCII or binary) or MSH 2.2 (ASCII).
  //
  // The mesh dimension is the highest dimension of any element in the file;
  // only the cells of that dimension are kept (lower-dimensional elements are
  // boundaries). Supported cells: first-order triangles and quadrilaterals in
  // 2D, tetrahedra, hexahedra and prisms in 3D; any other element type of the
  // top dimension (second order, pyramids...) is an error naming the type. A
  // 2D mesh must lie in the plane z = 0; its points have 2 coordinates.
  //
  // With `physical_tag`, only the cells of that physical group (of the top
  // dimension) are kept, and it is an error if there are none; unsupported
  // elements outside that group are skipped, not reported. The mesh keeps
  // only the nodes its cells use, in the order of the file.
  GmshMesh
  read_gmsh(const std::string &path,
            std::optional<int> physical_tag = std::nullopt);

  enum class OpenFoamMode
  {
    // 2D if the mesh has faces on `empty` patches (OpenFOAM's way of saying
    // one cell thick), 3D otherwise.
    automatic,
    // Always the 3D polyhedra.
    force3d
  };

  // Reads an OpenFOAM mesh from a case directory (its constant/polyMesh) or a
  // polyMesh directory: points, faces, owner, neighbour and boundary, each
  // ASCII or binary (faceCompactList faces; labels of 32 or 64 bits, scalars
  // of 64 bits, as the header's `arch` says) and possibly gzipped
  // (`points.gz`...). Cell c of the result is OpenFOAM's cell c.
  //
  // 3D: cells are given by their faces. 2D (see OpenFoamMode): the mesh must
  // be one cell thick in z, with its empty patches normal to z on the planes
  // z = z_min and z = z_max and its other faces parallel to z; each cell
  // becomes the polygon of its face on z = z_min, counter-clockwise, z
  // dropped. Anything else is an error that says why the mesh is not 2D.
  PolyhedralMesh
  read_openfoam(const std::string &case_or_polymesh_directory,
                OpenFoamMode       mode = OpenFoamMode::automatic);

  enum class MeshFormat
  {
    gmsh,
    openfoam
  };

  // A file whose name ends in ".msh" is gmsh; a directory that is a polyMesh
  // (has `faces` or `faces.gz`) or contains constant/polyMesh is OpenFOAM.
  // Throws InputError for anything else, naming the path.
  MeshFormat
  detect_mesh_format(const std::string &path);
} // namespace fsci::transfer::io
