// Fields of fsci-transfer as HDF5 (one group per mesh: points, cells and one
// dataset per field) plus an XDMF file beside it that ParaView opens.
#pragma once

#include "transfer_lib/mesh/mesh.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace fsci::transfer::cli
{
  struct MeshFields
  {
    struct Field
    {
      std::string         name;
      bool                nodal = true; // else one value per cell
      std::vector<double> values;
    };

    std::string         group;  // "source" or "target"
    std::vector<double> points; // 3 per point (z = 0 in 2D)
    // XDMF "Mixed" topology: per cell its XDMF type id then its nodes
    // (polygons: id 3, vertex count, vertices; polyhedra: id 16, face count,
    // then per face its vertex count and vertices).
    std::vector<std::int64_t> cells;
    Index                     n_cells = 0;
    std::vector<Field>        fields;
  };

  // Geometry and topology of a mesh, without fields.
  MeshFields
  describe_mesh(const std::string &group, const FiniteElementMesh &mesh);
  MeshFields
  describe_mesh(const std::string &group, const PolyhedralMesh &mesh);

  // Writes `meshes` to `hdf5_path` (datasets /<group>/points, /<group>/cells,
  // /<group>/<field>) and the XDMF file with the same name ending in .xdmf.
  // Throws InputError naming the path if a file cannot be written.
  void
  write_fields(const std::string             &hdf5_path,
               const std::vector<MeshFields> &meshes);

  // The XDMF path that write_fields uses for `hdf5_path`.
  std::string
  xdmf_path_of(const std::string &hdf5_path);
} // namespace fsci::transfer::cli
