// read_gmsh on the fixtures of tests/data/gmsh (see generate.sh): counts,
// measures of the known boxes, physical groups, the three encodings giving the
// same mesh, and every kind of bad input.
#include "transfer_lib/io/mesh_readers.hpp"
#include "transfer_lib/io/tests/test_files.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace fsci::transfer::io
{
  namespace
  {
    using test::expect_input_error;
    using test::fixture;
    using test::total_measure;

    const std::vector<std::string> encodings = {"_v41.msh",
                                                "_v41_binary.msh",
                                                "_v22.msh"};

    std::string
    gmsh_fixture(const std::string &stem, const std::string &encoding)
    {
      return fixture("gmsh/" + stem + encoding);
    }

    double
    measure_of_group(const GmshMesh &gmsh, int tag)
    {
      const std::vector<double> measures = cell_measures(gmsh.mesh);
      double                    total    = 0;
      for (std::size_t c = 0; c < measures.size(); ++c)
        if (gmsh.cell_physical_tags[c] == tag)
          total += measures[c];
      return total;
    }

    // Both meshes are the same up to the rounding of the ASCII numbers.
    void
    expect_same_mesh(const GmshMesh &expected, const GmshMesh &actual)
    {
      ASSERT_EQ(expected.mesh.dim, actual.mesh.dim);
      EXPECT_EQ(expected.mesh.cell_types, actual.mesh.cell_types);
      EXPECT_EQ(expected.mesh.cell_offsets, actual.mesh.cell_offsets);
      EXPECT_EQ(expected.mesh.cell_nodes, actual.mesh.cell_nodes);
      EXPECT_EQ(expected.node_tags, actual.node_tags);
      EXPECT_EQ(expected.cell_physical_tags, actual.cell_physical_tags);
      ASSERT_EQ(expected.mesh.points.size(), actual.mesh.points.size());
      for (std::size_t i = 0; i < expected.mesh.points.size(); ++i)
        EXPECT_NEAR(expected.mesh.points[i], actual.mesh.points[i], 1e-15);
    }
  } // namespace

  TEST(GmshReader, TrianglesInTwoBodiesInEveryEncoding)
  {
    for (const auto &encoding : encodings)
      {
        SCOPED_TRACE(encoding);
        const std::string path = gmsh_fixture("square_tri", encoding);
        const GmshMesh    gmsh = read_gmsh(path);
        EXPECT_EQ(gmsh.mesh.name, path);
        EXPECT_EQ(gmsh.mesh.dim, 2);
        EXPECT_EQ(gmsh.mesh.n_cells(), 28);
        EXPECT_EQ(gmsh.mesh.n_nodes(), 22);
        for (const CellType type : gmsh.mesh.cell_types)
          EXPECT_EQ(type, CellType::triangle);
        validate(gmsh.mesh);
        // The unit square, split at x = 0.5.
        EXPECT_NEAR(total_measure(gmsh.mesh), 1.0, 1e-14);
        EXPECT_NEAR(measure_of_group(gmsh, 11), 0.5, 1e-14);
        EXPECT_NEAR(measure_of_group(gmsh, 12), 0.5, 1e-14);
        EXPECT_EQ(gmsh.physical_name(2, 11), "left");
        EXPECT_EQ(gmsh.physical_name(2, 12), "right");
        EXPECT_EQ(gmsh.physical_name(1, 21), "bottom");
        EXPECT_EQ(gmsh.physical_name(2, 99), "");
        ASSERT_EQ(gmsh.node_tags.size(), 22u);
      }
  }

  TEST(GmshReader, EncodingsGiveTheSameMesh)
  {
    for (const std::string stem :
         {"square_tri", "square_quad", "box_tet", "box_mixed"})
      {
        SCOPED_TRACE(stem);
        const GmshMesh ascii = read_gmsh(gmsh_fixture(stem, "_v41.msh"));
        expect_same_mesh(ascii,
                         read_gmsh(gmsh_fixture(stem, "_v41_binary.msh")));
        expect_same_mesh(ascii, read_gmsh(gmsh_fixture(stem, "_v22.msh")));
      }
  }

  TEST(GmshReader, PhysicalFilterKeepsOneBodyAndItsNodes)
  {
    for (const auto &encoding : encodings)
      {
        SCOPED_TRACE(encoding);
        const GmshMesh left =
          read_gmsh(gmsh_fixture("square_tri", encoding), 11);
        EXPECT_NEAR(total_measure(left.mesh), 0.5, 1e-14);
        EXPECT_EQ(left.mesh.n_cells(), 14);
        for (const int tag : left.cell_physical_tags)
          EXPECT_EQ(tag, 11);
        // Nodes of the left half only: x <= 0.5.
        EXPECT_EQ(left.mesh.n_nodes(), 13);
        for (Index node = 0; node < left.mesh.n_nodes(); ++node)
          EXPECT_LE(left.mesh.points[2 * node], 0.5 + 1e-12);
        validate(left.mesh);
      }
  }

  TEST(GmshReader, StructuredQuadrilaterals)
  {
    const GmshMesh gmsh = read_gmsh(gmsh_fixture("square_quad", "_v41.msh"));
    EXPECT_EQ(gmsh.mesh.dim, 2);
    EXPECT_EQ(gmsh.mesh.n_cells(), 8);
    EXPECT_EQ(gmsh.mesh.n_nodes(), 15);
    for (const CellType type : gmsh.mesh.cell_types)
      EXPECT_EQ(type, CellType::quadrilateral);
    validate(gmsh.mesh);
    // [0,2] x [0,1] in 4 x 2 equal squares, all counter-clockwise (gmsh's
    // transfinite node positions are off by up to 1e-12).
    for (const double measure : cell_measures(gmsh.mesh))
      EXPECT_NEAR(measure, 0.25, 1e-11);
    EXPECT_NEAR(total_measure(gmsh.mesh), 2.0, 1e-14);
    EXPECT_EQ(gmsh.physical_name(2, 1), "plate");
  }

  TEST(GmshReader, Tetrahedra)
  {
    for (const auto &encoding : encodings)
      {
        SCOPED_TRACE(encoding);
        const GmshMesh gmsh = read_gmsh(gmsh_fixture("box_tet", encoding));
        EXPECT_EQ(gmsh.mesh.dim, 3);
        EXPECT_EQ(gmsh.mesh.n_cells(), 109);
        for (const CellType type : gmsh.mesh.cell_types)
          EXPECT_EQ(type, CellType::tetrahedron);
        validate(gmsh.mesh);
        EXPECT_NEAR(total_measure(gmsh.mesh), 1.0 * 0.5 * 0.25, 1e-14);
        for (const int tag : gmsh.cell_physical_tags)
          EXPECT_EQ(tag, 5);
        EXPECT_EQ(gmsh.physical_name(3, 5), "block");
      }
  }

  TEST(GmshReader, HexahedraAndPrisms)
  {
    for (const auto &encoding : encodings)
      {
        SCOPED_TRACE(encoding);
        const GmshMesh gmsh = read_gmsh(gmsh_fixture("box_mixed", encoding));
        EXPECT_EQ(gmsh.mesh.dim, 3);
        ASSERT_EQ(gmsh.mesh.n_cells(), 24);
        int n_hexahedra = 0, n_prisms = 0;
        for (Index c = 0; c < gmsh.mesh.n_cells(); ++c)
          {
            const CellType type = gmsh.mesh.cell_types[c];
            n_hexahedra += type == CellType::hexahedron;
            n_prisms += type == CellType::prism;
            // The groups were made from the cell types.
            EXPECT_EQ(gmsh.cell_physical_tags[c],
                      type == CellType::hexahedron ? 1 : 2);
          }
        EXPECT_EQ(n_hexahedra, 8);
        EXPECT_EQ(n_prisms, 16);
        validate(gmsh.mesh);
        EXPECT_NEAR(total_measure(gmsh.mesh), 0.5, 1e-14);
        EXPECT_NEAR(measure_of_group(gmsh, 1), 0.25, 1e-14);
        EXPECT_NEAR(measure_of_group(gmsh, 2), 0.25, 1e-14);
        EXPECT_EQ(gmsh.physical_name(3, 1), "hexes");
        EXPECT_EQ(gmsh.physical_name(3, 2), "prisms");
        const GmshMesh prisms =
          read_gmsh(gmsh_fixture("box_mixed", encoding), 2);
        EXPECT_EQ(prisms.mesh.n_cells(), 16);
        EXPECT_NEAR(total_measure(prisms.mesh), 0.25, 1e-14);
      }
  }

  TEST(GmshReader, MissingFile)
  {
    expect_input_error([] { read_gmsh("tests/data/gmsh/no_such_mesh.msh"); },
                       {"tests/data/gmsh/no_such_mesh.msh", "cannot open"});
  }

  TEST(GmshReader, TruncatedFiles)
  {
    for (const auto &encoding : encodings)
      {
        SCOPED_TRACE(encoding);
        const std::string text =
          test::read_text(gmsh_fixture("box_tet", encoding));
        // Cut in the middle of $Elements (the last part of the file).
        const std::string path =
          test::write_scratch_file("truncated.msh",
                                   text.substr(0, text.size() * 9 / 10));
        expect_input_error([&] { read_gmsh(path); },
                           {path,
                            encoding == "_v41_binary.msh" ? "byte offset" :
                                                            "line",
                            "ends early"});
      }
  }

  TEST(GmshReader, ElementWithUnknownNode)
  {
    // The first tetrahedron of box_tet_v41.msh (on line 177) gets a node tag
    // that $Nodes does not define.
    std::string text = test::read_text(gmsh_fixture("box_tet", "_v41.msh"));
    const std::size_t block = text.find("\n3 1 4 109\n");
    ASSERT_NE(block, std::string::npos);
    const std::size_t line   = text.find('\n', block + 1) + 1;
    const std::size_t second = text.find(' ', line) + 1;
    text.replace(second, text.find(' ', second) - second, "9999");
    const std::string path = test::write_scratch_file("bad_node.msh", text);
    const auto        line_number =
      1 + std::count(text.begin(), text.begin() + line, '\n');
    expect_input_error([&] { read_gmsh(path); },
                       {path,
                        "line " + std::to_string(line_number),
                        "refers to node tag 9999"});
  }

  TEST(GmshReader, SecondOrderElementsAreRefusedByName)
  {
    const std::string path = fixture("gmsh/square_tri_order2_v41.msh");
    expect_input_error([&] { read_gmsh(path); },
                       {path, "6-node second order triangle", "gmsh type 9"});
  }

  TEST(GmshReader, UnknownElementType)
  {
    const std::string path = test::write_scratch_file("unknown_type.msh",
                                                      "$MeshFormat\n2.2 0 8\n"
                                                      "$EndMeshFormat\n"
                                                      "$Nodes\n1\n1 0 0 0\n"
                                                      "$EndNodes\n"
                                                      "$Elements\n1\n"
                                                      "1 77 2 0 1 1\n"
                                                      "$EndElements\n");
    expect_input_error([&] { read_gmsh(path); },
                       {path, "line 10", "unknown gmsh element type 77"});
  }

  TEST(GmshReader, UnsupportedVersion)
  {
    const std::string path =
      test::write_scratch_file("version.msh",
                               "$MeshFormat\n4.0 0 8\n$EndMeshFormat\n");
    expect_input_error([&] { read_gmsh(path); },
                       {path, "line 2", "version 4.0 is not supported"});
  }

  TEST(GmshReader, NotAGmshFile)
  {
    const std::string path =
      test::write_scratch_file("garbage.msh", "solid ascii\nfacet normal\n");
    expect_input_error([&] { read_gmsh(path); },
                       {path, "line 1", "$MeshFormat"});
  }

  TEST(GmshReader, PlanarMeshOutsideZ0)
  {
    const std::string path = test::write_scratch_file(
      "raised.msh",
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n1 0 0 1\n2 1 0 1\n"
      "3 0 1 1\n$EndNodes\n$Elements\n1\n1 2 2 0 1 1 2 3\n$EndElements\n");
    expect_input_error([&] { read_gmsh(path); },
                       {path, "node tag 1", "plane z = 0"});
  }

  TEST(GmshReader, CountMismatch)
  {
    // $Nodes declares 3 nodes but holds 2: the third "node" is the end tag.
    const std::string path = test::write_scratch_file(
      "count.msh",
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n1 0 0 0\n2 1 0 0\n"
      "$EndNodes\n$Elements\n0\n$EndElements\n");
    expect_input_error([&] { read_gmsh(path); },
                       {path, "line 8", "expected an integer (node tag)"});
  }

  TEST(GmshReader, ImplausibleCountIsAnErrorNotAnAllocation)
  {
    const std::string path = test::write_scratch_file(
      "huge.msh",
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n2000000000\n1 0 0 0\n"
      "$EndNodes\n");
    expect_input_error([&] { read_gmsh(path); },
                       {path, "line 5", "declares 2000000000 nodes"});
  }

  TEST(GmshReader, PhysicalFilterWithoutCells)
  {
    const std::string path = gmsh_fixture("square_tri", "_v41.msh");
    expect_input_error([&] { read_gmsh(path, 42); },
                       {path, "no 2D cells in physical group 42"});
  }

  TEST(GmshReader, NoSurfaceOrVolumeElements)
  {
    const std::string path = test::write_scratch_file(
      "lines.msh",
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n2\n1 0 0 0\n2 1 0 0\n"
      "$EndNodes\n$Elements\n1\n1 1 2 0 1 1 2\n$EndElements\n");
    expect_input_error([&] { read_gmsh(path); },
                       {path, "no surface or volume elements"});
  }
} // namespace fsci::transfer::io
