// read_openfoam on the blockMesh fixtures of tests/data/openfoam (see
// generate.sh): counts, measures of the known boxes, the 2D reduction and its
// orientation, ASCII == binary == gzipped, and every kind of bad input.
#include "transfer_lib/io/mesh_readers.hpp"
#include "transfer_lib/io/tests/test_files.hpp"

#include <array>
#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <set>

namespace fsci::transfer::io
{
  namespace
  {
    namespace filesystem = std::filesystem;
    using test::expect_input_error;
    using test::fixture;
    using test::total_measure;

    std::string
    case_directory(const std::string &name)
    {
      return fixture("openfoam/" + name);
    }

    // A scratch copy of a fixture case, to damage.
    std::string
    copy_case(const std::string &name)
    {
      const filesystem::path copy = test::scratch_path(name);
      filesystem::copy(case_directory(name),
                       copy,
                       filesystem::copy_options::recursive);
      return copy.string();
    }

    std::string
    polymesh_file(const std::string &case_path, const std::string &name)
    {
      return case_path + "/constant/polyMesh/" + name;
    }

    void
    overwrite(const std::string &path, const std::string &content)
    {
      std::ofstream file(path, std::ios::binary | std::ios::trunc);
      file << content;
    }

    // Replaces the first occurrence of `from` after `anchor` in a file.
    void
    edit_file(const std::string &path,
              const std::string &anchor,
              const std::string &from,
              const std::string &to)
    {
      std::string       text = test::read_text(path);
      const std::size_t at   = text.find(from, text.find(anchor));
      ASSERT_NE(at, std::string::npos) << path;
      text.replace(at, from.size(), to);
      overwrite(path, text);
    }

    // Vertex mean of a cell: of its polygon in 2D, of its faces' vertices in
    // 3D.
    std::array<double, 2>
    vertex_mean_xy(const PolyhedralMesh &mesh, Index cell)
    {
      std::set<Index> vertices;
      if (mesh.dim == 2)
        vertices.insert(mesh.cell_vertices.begin() + mesh.cell_offsets[cell],
                        mesh.cell_vertices.begin() +
                          mesh.cell_offsets[cell + 1]);
      else
        for (Index k = mesh.cell_offsets[cell]; k < mesh.cell_offsets[cell + 1];
             ++k)
          {
            const Index face = mesh.cell_faces[k];
            vertices.insert(mesh.face_vertices.begin() +
                              mesh.face_offsets[face],
                            mesh.face_vertices.begin() +
                              mesh.face_offsets[face + 1]);
          }
      std::array<double, 2> mean{};
      for (const Index v : vertices)
        for (int d = 0; d < 2; ++d)
          mean[d] += mesh.points[mesh.dim * v + d] / vertices.size();
      return mean;
    }

    double
    signed_polygon_area(const PolyhedralMesh &mesh, Index cell)
    {
      double      area  = 0;
      const Index begin = mesh.cell_offsets[cell];
      const Index n     = mesh.cell_offsets[cell + 1] - begin;
      for (Index k = 0; k < n; ++k)
        {
          const double *p = &mesh.points[2 * mesh.cell_vertices[begin + k]];
          const double *q =
            &mesh.points[2 * mesh.cell_vertices[begin + (k + 1) % n]];
          area += 0.5 * (p[0] * q[1] - p[1] * q[0]);
        }
      return area;
    }

    void
    expect_same_mesh(const PolyhedralMesh &expected,
                     const PolyhedralMesh &actual)
    {
      ASSERT_EQ(expected.dim, actual.dim);
      EXPECT_EQ(expected.cell_offsets, actual.cell_offsets);
      EXPECT_EQ(expected.cell_vertices, actual.cell_vertices);
      EXPECT_EQ(expected.cell_faces, actual.cell_faces);
      EXPECT_EQ(expected.face_offsets, actual.face_offsets);
      EXPECT_EQ(expected.face_vertices, actual.face_vertices);
      // blockMesh wrote the ASCII files with 17 digits: the same doubles.
      EXPECT_EQ(expected.points, actual.points);
    }
  } // namespace

  TEST(OpenFoamReader, Box3dInEveryEncoding)
  {
    const PolyhedralMesh ascii = read_openfoam(case_directory("box3d_ascii"));
    for (const std::string name :
         {"box3d_ascii", "box3d_binary", "box3d_binary_gz"})
      for (const std::string &path :
           {case_directory(name), case_directory(name) + "/constant/polyMesh"})
        {
          SCOPED_TRACE(path);
          const PolyhedralMesh mesh = read_openfoam(path);
          EXPECT_EQ(mesh.name, path);
          EXPECT_EQ(mesh.dim, 3);
          EXPECT_EQ(mesh.n_cells(), 16);
          EXPECT_EQ(mesh.n_points(), 45);
          EXPECT_EQ(mesh.face_offsets.size(), 69u);
          // Hexahedra: 6 faces each.
          for (Index c = 0; c < mesh.n_cells(); ++c)
            EXPECT_EQ(mesh.cell_offsets[c + 1] - mesh.cell_offsets[c], 6);
          validate(mesh);
          EXPECT_NEAR(total_measure(mesh), 1.0 * 0.5 * 0.25, 1e-15);
          expect_same_mesh(ascii, mesh);
          expect_same_mesh(mesh, read_openfoam(path, OpenFoamMode::force3d));
        }
  }

  TEST(OpenFoamReader, GradedCellsHaveTheirVolumes)
  {
    // simpleGrading (2 1 0.5) over 4 x 2 x 2 cells: the x widths grow by
    // 2^(1/3) from cell to cell, the z heights shrink by 0.5.
    const PolyhedralMesh mesh = read_openfoam(case_directory("box3d_binary"));
    const std::vector<double> measures = cell_measures(mesh);
    const double              ratio_x  = std::cbrt(2.0);
    const double first_width  = 1.0 / (1 + ratio_x + ratio_x * ratio_x + 2.0);
    const double first_height = 0.25 / 1.5;
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 4; ++i)
          {
            const double expected = first_width * std::pow(ratio_x, i) * 0.25 *
                                    first_height * std::pow(0.5, k);
            EXPECT_NEAR(measures[i + 4 * (j + 2 * k)], expected, 1e-15)
              << "cell " << i << " " << j << " " << k;
          }
  }

  TEST(OpenFoamReader, OneCellThickMeshIsReadAs2dPolygons)
  {
    const PolyhedralMesh ascii =
      read_openfoam(case_directory("channel2d_ascii"));
    for (const std::string name :
         {"channel2d_ascii", "channel2d_binary", "channel2d_ascii_gz"})
      {
        SCOPED_TRACE(name);
        const PolyhedralMesh mesh = read_openfoam(case_directory(name));
        EXPECT_EQ(mesh.dim, 2);
        EXPECT_EQ(mesh.n_cells(), 12);
        // The (4+1) x (3+1) points of the back plane only.
        EXPECT_EQ(mesh.n_points(), 20);
        EXPECT_TRUE(mesh.cell_faces.empty());
        EXPECT_TRUE(mesh.face_offsets.empty());
        for (Index c = 0; c < mesh.n_cells(); ++c)
          {
            EXPECT_EQ(mesh.cell_offsets[c + 1] - mesh.cell_offsets[c], 4);
            EXPECT_GT(signed_polygon_area(mesh, c), 0.0) << "cell " << c;
          }
        validate(mesh);
        EXPECT_NEAR(total_measure(mesh), 2.0 * 1.0, 1e-15);
        expect_same_mesh(ascii, mesh);

        // Cell c of the polygons is OpenFOAM's cell c.
        const PolyhedralMesh mesh3d =
          read_openfoam(case_directory(name), OpenFoamMode::force3d);
        EXPECT_EQ(mesh3d.dim, 3);
        ASSERT_EQ(mesh3d.n_cells(), 12);
        EXPECT_NEAR(total_measure(mesh3d), 2.0 * 1.0 * 0.1, 1e-15);
        const std::vector<double> areas   = cell_measures(mesh);
        const std::vector<double> volumes = cell_measures(mesh3d);
        for (Index c = 0; c < mesh.n_cells(); ++c)
          {
            const auto centre   = vertex_mean_xy(mesh, c);
            const auto centre3d = vertex_mean_xy(mesh3d, c);
            EXPECT_NEAR(centre[0], centre3d[0], 1e-15);
            EXPECT_NEAR(centre[1], centre3d[1], 1e-15);
            EXPECT_NEAR(areas[c] * 0.1, volumes[c], 1e-15);
          }
      }
  }

  TEST(OpenFoamReader, TriangularPrismsBecomeTriangles)
  {
    // gmshToFoam's numbering, not blockMesh's: back faces may come in either
    // orientation; every triangle must still come out counter-clockwise.
    const std::string    path = case_directory("triangles2d");
    const PolyhedralMesh mesh = read_openfoam(path);
    EXPECT_EQ(mesh.dim, 2);
    ASSERT_EQ(mesh.n_cells(), 26);
    for (Index c = 0; c < mesh.n_cells(); ++c)
      {
        EXPECT_EQ(mesh.cell_offsets[c + 1] - mesh.cell_offsets[c], 3);
        EXPECT_GT(signed_polygon_area(mesh, c), 0.0) << "cell " << c;
      }
    validate(mesh);
    EXPECT_NEAR(total_measure(mesh), 1.0, 1e-14);
    const PolyhedralMesh mesh3d = read_openfoam(path, OpenFoamMode::force3d);
    EXPECT_NEAR(total_measure(mesh3d), 0.05, 1e-15);
    const std::vector<double> areas   = cell_measures(mesh);
    const std::vector<double> volumes = cell_measures(mesh3d);
    for (Index c = 0; c < mesh.n_cells(); ++c)
      EXPECT_NEAR(areas[c] * 0.05, volumes[c], 1e-15);
  }

  TEST(OpenFoamReader, TwoCellsThickIsNot2d)
  {
    const std::string path = case_directory("thick2d");
    expect_input_error(
      [&] { read_openfoam(path); },
      {path, "cell 0 has 1 face(s)", "not one cell thick", "force3d"});
    const PolyhedralMesh mesh = read_openfoam(path, OpenFoamMode::force3d);
    EXPECT_EQ(mesh.n_cells(), 24);
    EXPECT_NEAR(total_measure(mesh), 0.2, 1e-15);
  }

  TEST(OpenFoamReader, EmptyPatchesNormalToXAreNot2d)
  {
    const std::string path = case_directory("thin_x");
    expect_input_error([&] { read_openfoam(path); },
                       {path, "empty patch 'leftAndRight'", "x-y plane"});
    EXPECT_EQ(read_openfoam(path, OpenFoamMode::force3d).n_cells(), 9);
  }

  TEST(OpenFoamReader, MissingDirectoryOrFile)
  {
    expect_input_error(
      [] { read_openfoam("tests/data/openfoam/no_such_case"); },
      {"no_such_case", "no such file or directory"});
    expect_input_error([] { read_openfoam("tests/data/gmsh"); },
                       {"tests/data/gmsh", "not an OpenFOAM case"});
    const std::string copy = copy_case("box3d_ascii");
    filesystem::remove(polymesh_file(copy, "neighbour"));
    expect_input_error([&] { read_openfoam(copy); },
                       {polymesh_file(copy, "neighbour"), "missing"});
  }

  TEST(OpenFoamReader, TruncatedBinaryPoints)
  {
    const std::string copy   = copy_case("box3d_binary");
    const std::string points = polymesh_file(copy, "points");
    const std::string text   = test::read_text(points);
    // Too short for the 45 points (24 bytes each) it declares: refused
    // before reading them.
    overwrite(points, text.substr(0, text.size() - 500));
    expect_input_error([&] { read_openfoam(copy); },
                       {points, "line 20", "ends early", "45 points"});
  }

  TEST(OpenFoamReader, TruncatedGzipFile)
  {
    const std::string copy  = copy_case("box3d_binary_gz");
    const std::string faces = polymesh_file(copy, "faces.gz");
    const std::string text  = test::read_text(faces);
    overwrite(faces, text.substr(0, text.size() / 2));
    expect_input_error([&] { read_openfoam(copy); }, {faces, "gzip"});
  }

  TEST(OpenFoamReader, TruncatedAsciiFaces)
  {
    const std::string copy  = copy_case("box3d_ascii");
    const std::string faces = polymesh_file(copy, "faces");
    const std::string text  = test::read_text(faces);
    // Faces 0-59 on lines 21-80: cut at the start of line 81.
    std::size_t cut = 0;
    for (int line = 1; line < 81; ++line)
      cut = text.find('\n', cut) + 1;
    overwrite(faces, text.substr(0, cut));
    expect_input_error([&] { read_openfoam(copy); },
                       {faces, "line 81", "ends early"});
    // Cut so early that the declared 68 faces cannot fit.
    overwrite(faces, text.substr(0, text.find("4(8 23 24 9)")));
    expect_input_error([&] { read_openfoam(copy); },
                       {faces, "line 19", "ends early", "68 faces"});
  }

  TEST(OpenFoamReader, FaceWithBadPointIndex)
  {
    const std::string copy  = copy_case("box3d_ascii");
    const std::string faces = polymesh_file(copy, "faces");
    // The first face, on line 21.
    edit_file(faces, "68\n(", "4(1 6 21 16)", "4(1 6 99 16)");
    expect_input_error(
      [&] { read_openfoam(copy); },
      {faces, "line 21", "face 0 refers to point 99", "45 points"});
  }

  TEST(OpenFoamReader, BinaryFaceWithBadPointIndex)
  {
    const std::string copy  = copy_case("box3d_binary");
    const std::string faces = polymesh_file(copy, "faces");
    std::string       text  = test::read_text(faces);
    // The second list (vertices) starts after "272\n(": set its first label.
    const std::size_t at = text.find("272\n(");
    ASSERT_NE(at, std::string::npos);
    const std::int32_t bad = 1000;
    std::memcpy(&text[at + 5], &bad, sizeof bad);
    overwrite(faces, text);
    expect_input_error(
      [&] { read_openfoam(copy); },
      {faces, "byte offset", "face vertices entry 0 is 1000", "45 points"});
  }

  TEST(OpenFoamReader, OwnerOfWrongLength)
  {
    const std::string copy  = copy_case("box3d_ascii");
    const std::string owner = polymesh_file(copy, "owner");
    // Drop the last entry and the count with it.
    std::string       text  = test::read_text(owner);
    const std::size_t count = text.find("\n68\n(");
    ASSERT_NE(count, std::string::npos);
    text.replace(count, 5, "\n67\n(");
    const std::size_t last = text.rfind("\n", text.rfind(")") - 1);
    text.erase(text.rfind("\n", last - 1), last - text.rfind("\n", last - 1));
    overwrite(owner, text);
    expect_input_error([&] { read_openfoam(copy); },
                       {owner, "owner has 67 entries", "68 faces"});
  }

  TEST(OpenFoamReader, ImplausibleCountsAreErrorsNotAllocations)
  {
    const std::string copy   = copy_case("box3d_binary");
    const std::string points = polymesh_file(copy, "points");
    edit_file(points, "object", "\n45\n(", "\n2000000000\n(");
    expect_input_error([&] { read_openfoam(copy); },
                       {points, "declares 2000000000 points"});

    // A cell index far beyond the mesh (it would size the cell arrays).
    const std::string other = copy_case("box3d_ascii");
    const std::string owner = polymesh_file(other, "owner");
    edit_file(owner, "68\n(", "\n0\n", "\n2000000000\n");
    expect_input_error([&] { read_openfoam(other); },
                       {owner,
                        "owner entry 0 is 2000000000",
                        "outside [0, 68)"});
  }

  TEST(OpenFoamReader, PatchOutsideTheFaces)
  {
    const std::string copy     = copy_case("box3d_ascii");
    const std::string boundary = polymesh_file(copy, "boundary");
    edit_file(boundary,
              "frontAndBack",
              "startFace       52",
              "startFace       60");
    expect_input_error([&] { read_openfoam(copy); },
                       {boundary, "patch 'frontAndBack'", "outside"});
  }

  TEST(OpenFoamReader, NotAFoamFile)
  {
    const std::string copy   = copy_case("box3d_ascii");
    const std::string points = polymesh_file(copy, "points");
    overwrite(points, "45\n(\n(0 0 0)\n");
    expect_input_error([&] { read_openfoam(copy); },
                       {points, "line 1", "FoamFile header"});
  }

  TEST(DetectMeshFormat, GmshAndOpenFoamPaths)
  {
    EXPECT_EQ(detect_mesh_format(fixture("gmsh/box_tet_v41.msh")),
              MeshFormat::gmsh);
    EXPECT_EQ(detect_mesh_format(case_directory("box3d_ascii")),
              MeshFormat::openfoam);
    EXPECT_EQ(detect_mesh_format(case_directory("box3d_binary_gz") +
                                 "/constant/polyMesh"),
              MeshFormat::openfoam);
    expect_input_error([] { detect_mesh_format("tests/data/nothing.msh"); },
                       {"tests/data/nothing.msh", "no such gmsh file"});
    expect_input_error([] { detect_mesh_format("tests/data/generate.sh"); },
                       {"tests/data/generate.sh", "not a mesh"});
    expect_input_error([] { detect_mesh_format("tests/data"); },
                       {"tests/data", "not an OpenFOAM case"});
  }
} // namespace fsci::transfer::io
