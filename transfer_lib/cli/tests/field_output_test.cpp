// write_fields: the HDF5 datasets read back through the HDF5 C API, and the
// XDMF file naming them.
#include "transfer_lib/cli/field_output.hpp"
#include "transfer_lib/io/mesh_readers.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <iterator>

namespace fsci::transfer::cli
{
  namespace
  {
    const std::string data = "../io/tests/data/";

    template <typename T>
    std::vector<T>
    read_dataset(hid_t file, const std::string &name, hid_t type)
    {
      const hid_t dataset = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
      EXPECT_GE(dataset, 0) << name;
      const hid_t    space = H5Dget_space(dataset);
      std::vector<T> values(H5Sget_simple_extent_npoints(space));
      EXPECT_GE(
        H5Dread(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
        0);
      H5Sclose(space);
      H5Dclose(dataset);
      return values;
    }

    std::string
    scratch(const std::string &name)
    {
      return (std::filesystem::path(::testing::TempDir()) /
              ("fsci_cli_field_output_" + name))
        .string();
    }
  } // namespace

  TEST(FieldOutput, MixedMeshesRoundTripThroughHdf5)
  {
    const FiniteElementMesh solid =
      io::read_gmsh(data + "gmsh/box_mixed_v41.msh").mesh;
    const PolyhedralMesh fluid =
      io::read_openfoam(data + "openfoam/box3d_ascii");
    MeshFields          source = describe_mesh("source", solid);
    std::vector<double> nodal(solid.n_nodes());
    for (Index k = 0; k < solid.n_nodes(); ++k)
      nodal[k] = 0.5 * k;
    source.fields     = {{"linear", true, nodal}};
    MeshFields target = describe_mesh("target", fluid);
    target.fields     = {
          {"linear", false, std::vector<double>(fluid.n_cells(), 2.0)}};

    const std::string path = scratch("fields.h5");
    write_fields(path, {source, target});

    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    const auto points =
      read_dataset<double>(file, "/source/points", H5T_NATIVE_DOUBLE);
    ASSERT_EQ(points.size(), 3u * solid.n_nodes());
    EXPECT_EQ(points, solid.points);
    const auto cells =
      read_dataset<std::int64_t>(file, "/source/cells", H5T_NATIVE_INT64);
    // 8 hexahedra (id 9 + 8 nodes) and 16 prisms (id 8 + 6 nodes).
    ASSERT_EQ(cells.size(), 8u * 9 + 16u * 7);
    EXPECT_EQ(cells[0], 9);
    EXPECT_EQ(read_dataset<double>(file, "/source/linear", H5T_NATIVE_DOUBLE),
              nodal);
    const auto fluid_cells =
      read_dataset<std::int64_t>(file, "/target/cells", H5T_NATIVE_INT64);
    // 16 polyhedra: id 16, 6 faces, and per face 4 + its 4 vertices.
    ASSERT_EQ(fluid_cells.size(), 16u * (2 + 6 * 5));
    EXPECT_EQ(fluid_cells[0], 16);
    EXPECT_EQ(fluid_cells[1], 6);
    EXPECT_EQ(fluid_cells[2], 4);
    EXPECT_EQ(read_dataset<double>(file, "/target/linear", H5T_NATIVE_DOUBLE),
              std::vector<double>(16, 2.0));
    H5Fclose(file);

    std::ifstream     xdmf_file(xdmf_path_of(path));
    const std::string xdmf(std::istreambuf_iterator<char>(xdmf_file), {});
    EXPECT_EQ(xdmf_path_of(path), scratch("fields.xdmf"));
    for (const std::string item :
         {"fsci_cli_field_output_fields.h5:/source/points",
          "fsci_cli_field_output_fields.h5:/source/cells",
          "fsci_cli_field_output_fields.h5:/target/linear",
          "NumberOfElements=\"24\"",
          "NumberOfElements=\"16\"",
          "Center=\"Node\"",
          "Center=\"Cell\""})
      EXPECT_NE(xdmf.find(item), std::string::npos) << item;
  }

  TEST(FieldOutput, PolygonsArePaddedTo3d)
  {
    const PolyhedralMesh mesh =
      io::read_openfoam(data + "openfoam/channel2d_ascii");
    const MeshFields described = describe_mesh("target", mesh);
    ASSERT_EQ(described.points.size(), 3u * mesh.n_points());
    EXPECT_EQ(described.points[2], 0.0);
    EXPECT_EQ(described.points[3], mesh.points[2]);
    // Polygons: id 3, vertex count 4, four vertices.
    ASSERT_EQ(described.cells.size(), 12u * 6);
    EXPECT_EQ(described.cells[0], 3);
    EXPECT_EQ(described.cells[1], 4);
  }

  TEST(FieldOutput, UnwritablePathIsAnInputError)
  {
    const MeshFields mesh =
      describe_mesh("source",
                    io::read_openfoam(data + "openfoam/channel2d_ascii"));
    try
      {
        write_fields("/nonexistent_directory/fields.h5", {mesh});
        ADD_FAILURE() << "no InputError";
      }
    catch (const InputError &error)
      {
        EXPECT_NE(
          std::string(error.what()).find("/nonexistent_directory/fields.h5"),
          std::string::npos);
      }
  }
} // namespace fsci::transfer::cli
