#include "transfer_lib/mesh/cell_decomposition.hpp"
#include "transfer_lib/mesh/mesh.hpp"
#include "transfer_lib/mesh/tests/test_meshes.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <numeric>

using namespace fsci::transfer;
using namespace fsci::transfer::testing;

namespace
{
  double
  total(const std::vector<double> &values)
  {
    return std::accumulate(values.begin(), values.end(), 0.0);
  }

  // Runs validate() and returns the message of the InputError it throws
  // (empty if it throws none).
  template <typename Mesh>
  std::string
  validation_message(const Mesh &mesh)
  {
    try
      {
        validate(mesh);
      }
    catch (const InputError &error)
      {
        return error.what();
      }
    return "";
  }

  FiniteElementMesh
  single_cell(CellType type, const std::vector<double> &points, int dim)
  {
    FiniteElementMesh mesh;
    mesh.dim    = dim;
    mesh.points = points;
    mesh.name   = "solid mesh 'test.msh'";
    std::vector<Index> nodes(nodes_per_cell(type));
    std::iota(nodes.begin(), nodes.end(), 0);
    mesh.add_cell(type, nodes);
    return mesh;
  }

  // A hexahedron with planar faces that is not a parallelepiped: a frustum
  // with bottom [0,2]^2 at z = 0 and top [0.5,1.5]^2 at z = 1.
  const std::vector<double> frustum_points{0,   0, 0,   2,   0,   0,   2,   2,
                                           0,   0, 2,   0,   0.5, 0.5, 1,   1.5,
                                           0.5, 1, 1.5, 1.5, 1,   0.5, 1.5, 1};
} // namespace

TEST(CellTypes, CountsAndNames)
{
  EXPECT_EQ(nodes_per_cell(CellType::triangle), 3);
  EXPECT_EQ(nodes_per_cell(CellType::quadrilateral), 4);
  EXPECT_EQ(nodes_per_cell(CellType::tetrahedron), 4);
  EXPECT_EQ(nodes_per_cell(CellType::hexahedron), 8);
  EXPECT_EQ(nodes_per_cell(CellType::prism), 6);
  EXPECT_EQ(dimension_of(CellType::quadrilateral), 2);
  EXPECT_EQ(dimension_of(CellType::prism), 3);
  EXPECT_STREQ(name_of(CellType::hexahedron), "hexahedron");
}

TEST(CellMeasures, GridsOfEveryTypeTileTheirBox)
{
  const Box    box{{-1.0, 0.5, 2.0}, {1.5, 2.0, 2.75}};
  const double area   = 2.5 * 1.5;
  const double volume = 2.5 * 1.5 * 0.75;
  // Tolerance 1e-13 relative: sums of a few hundred round-off errors.
  EXPECT_NEAR(total(cell_measures(simplex_grid(2, {5, 4, 0}, box))),
              area,
              1e-13 * area);
  EXPECT_NEAR(total(cell_measures(tensor_grid(2, {5, 4, 0}, box))),
              area,
              1e-13 * area);
  EXPECT_NEAR(total(cell_measures(simplex_grid(3, {4, 3, 2}, box))),
              volume,
              1e-13 * volume);
  EXPECT_NEAR(total(cell_measures(tensor_grid(3, {4, 3, 2}, box))),
              volume,
              1e-13 * volume);
  EXPECT_NEAR(total(cell_measures(prism_grid({4, 3, 2}, box))),
              volume,
              1e-13 * volume);

  // Perturbed cells still tile the box exactly: neighbours split their
  // shared (warped) faces the same way.
  FiniteElementMesh perturbed = tensor_grid(3, {4, 4, 4}, box);
  perturb_interior(perturbed, 0.05, box);
  EXPECT_NEAR(total(cell_measures(perturbed)), volume, 1e-13 * volume);
  FiniteElementMesh quads = tensor_grid(2, {5, 4, 0}, box);
  perturb_interior(quads, 0.05, box);
  EXPECT_NEAR(total(cell_measures(quads)), area, 1e-13 * area);
  FiniteElementMesh tets = simplex_grid(3, {4, 4, 4}, box);
  perturb_interior(tets, 0.05, box);
  EXPECT_NEAR(total(cell_measures(tets)), volume, 1e-13 * volume);
  FiniteElementMesh prisms = prism_grid({4, 4, 4}, box);
  perturb_interior(prisms, 0.05, box);
  EXPECT_NEAR(total(cell_measures(prisms)), volume, 1e-13 * volume);
  EXPECT_NO_THROW(validate(perturbed));
}

TEST(CellMeasures, FrustumHexahedronIsExact)
{
  // Volume of a square frustum: h/3 (A1 + A2 + sqrt(A1 A2)) = (4 + 1 + 2)/3.
  const auto mesh = single_cell(CellType::hexahedron, frustum_points, 3);
  EXPECT_NEAR(cell_measures(mesh)[0], 7.0 / 3.0, 1e-14);
  // Every choice of the starting corner gives the same volume.
  for (Index smallest = 0; smallest < 8; ++smallest)
    {
      FiniteElementMesh renumbered = mesh;
      for (Index k = 0; k < 8; ++k)
        renumbered.cell_nodes[k] = k;
      // Decomposition driven by fake global numbers with `smallest` least.
      std::vector<Index> global(8);
      for (Index k = 0; k < 8; ++k)
        global[k] = k == smallest ? 0 : 10 + k;
      std::array<std::array<double, 3>, 8> positions;
      for (int n = 0; n < 8; ++n)
        positions[n] = {frustum_points[3 * n],
                        frustum_points[3 * n + 1],
                        frustum_points[3 * n + 2]};
      const auto split = internal::decompose(CellType::hexahedron,
                                             global.data(),
                                             positions.data());
      EXPECT_FALSE(split.uses_centre);
      ASSERT_EQ(split.n_simplices, 6);
      double volume = 0.0;
      for (int s = 0; s < 6; ++s)
        {
          std::array<std::array<double, 3>, 4> x;
          for (int v = 0; v < 4; ++v)
            for (int d = 0; d < 3; ++d)
              x[v][d] = frustum_points[3 * split.simplices[s][v] + d];
          const double a[3]  = {x[1][0] - x[0][0],
                                x[1][1] - x[0][1],
                                x[1][2] - x[0][2]};
          const double b[3]  = {x[2][0] - x[0][0],
                                x[2][1] - x[0][1],
                                x[2][2] - x[0][2]};
          const double c[3]  = {x[3][0] - x[0][0],
                                x[3][1] - x[0][1],
                                x[3][2] - x[0][2]};
          const double piece = (a[0] * (b[1] * c[2] - b[2] * c[1]) -
                                a[1] * (b[0] * c[2] - b[2] * c[0]) +
                                a[2] * (b[0] * c[1] - b[1] * c[0])) /
                               6.0;
          EXPECT_GT(piece, 0.0) << "corner " << smallest << " tet " << s;
          volume += piece;
        }
      EXPECT_NEAR(volume, 7.0 / 3.0, 1e-14) << "corner " << smallest;
    }
}

TEST(CellDecomposition, WarpedHexahedraUseTheCentre)
{
  // The unit cube with node 6 lifted: three faces warp, so the split uses
  // the centre; its volume is that of the polyhedron whose faces are split
  // through their smallest node.
  std::vector<double> points{0, 0, 0, 1, 0, 0, 1, 1, 0,   0, 1, 0,
                             0, 0, 1, 1, 0, 1, 1, 1, 1.3, 0, 1, 1};
  std::array<std::array<double, 3>, 8> positions;
  for (int n = 0; n < 8; ++n)
    positions[n] = {points[3 * n], points[3 * n + 1], points[3 * n + 2]};
  std::vector<Index> global{0, 1, 2, 3, 4, 5, 6, 7};
  const auto         split =
    internal::decompose(CellType::hexahedron, global.data(), positions.data());
  ASSERT_TRUE(split.uses_centre);
  ASSERT_EQ(split.n_simplices, 12);
  FiniteElementMesh mesh;
  mesh.dim    = 3;
  mesh.points = points;
  mesh.add_cell(CellType::hexahedron, global);
  // The volume is affine in the position of one vertex: lifting node 6 by
  // 0.3 adds a third of 0.3 times the area of the top-face triangles through
  // node 6 (the top is split along 4-6, so both, total area 1); the side
  // triangles through node 6 have horizontal normals and add nothing.
  EXPECT_NEAR(cell_measures(mesh)[0], 1.1, 1e-14);
}

TEST(CellDecomposition, PrismSplitsAgreeOnSharedFaces)
{
  // Every permutation of global numbers gives three positive tetrahedra of
  // total volume 1/2 on the reference prism, and cuts each quadrilateral face
  // along the diagonal through its node of smallest global number (and never
  // along the other one), which is what makes two prisms that share the face
  // split it alike.
  const std::vector<double> reference{
    0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1};
  std::vector<Index> global{0, 1, 2, 3, 4, 5};
  do
    {
      std::array<std::array<double, 3>, 6> positions;
      for (int n = 0; n < 6; ++n)
        positions[n] = {reference[3 * n],
                        reference[3 * n + 1],
                        reference[3 * n + 2]};
      const auto split =
        internal::decompose(CellType::prism, global.data(), positions.data());
      ASSERT_EQ(split.n_simplices, 3);
      double volume = 0.0;
      for (int s = 0; s < 3; ++s)
        {
          const auto &t = split.simplices[s];
          auto        p = [&](int v, int d) { return reference[3 * t[v] + d]; };
          const double a[3]  = {p(1, 0) - p(0, 0),
                                p(1, 1) - p(0, 1),
                                p(1, 2) - p(0, 2)};
          const double b[3]  = {p(2, 0) - p(0, 0),
                                p(2, 1) - p(0, 1),
                                p(2, 2) - p(0, 2)};
          const double c[3]  = {p(3, 0) - p(0, 0),
                                p(3, 1) - p(0, 1),
                                p(3, 2) - p(0, 2)};
          const double piece = (a[0] * (b[1] * c[2] - b[2] * c[1]) -
                                a[1] * (b[0] * c[2] - b[2] * c[0]) +
                                a[2] * (b[0] * c[1] - b[1] * c[0])) /
                               6.0;
          EXPECT_GT(piece, 1e-3);
          volume += piece;
        }
      EXPECT_NEAR(volume, 0.5, 1e-15);

      auto is_edge = [&](int a, int b) {
        for (int s = 0; s < 3; ++s)
          {
            const auto &t = split.simplices[s];
            if (std::count(t.begin(), t.end(), a) == 1 &&
                std::count(t.begin(), t.end(), b) == 1)
              return true;
          }
        return false;
      };
      const std::array<std::array<int, 4>, 3> quadrilateral_faces{
        {{0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}}};
      for (const auto &face : quadrilateral_faces)
        {
          int smallest = 0;
          for (int i = 1; i < 4; ++i)
            if (global[face[i]] < global[face[smallest]])
              smallest = i;
          EXPECT_TRUE(is_edge(face[smallest], face[(smallest + 2) % 4]))
            << "face " << face[0] << face[1] << face[2] << face[3];
          EXPECT_FALSE(
            is_edge(face[(smallest + 1) % 4], face[(smallest + 3) % 4]))
            << "face " << face[0] << face[1] << face[2] << face[3];
        }
    }
  while (std::next_permutation(global.begin(), global.end()));
}

TEST(Validate, AcceptsGoodMeshes)
{
  EXPECT_NO_THROW(validate(simplex_grid(2, {3, 3, 0})));
  EXPECT_NO_THROW(validate(tensor_grid(3, {2, 2, 2})));
  EXPECT_NO_THROW(validate(prism_grid({2, 2, 2})));
  EXPECT_NO_THROW(validate(to_polyhedral(tensor_grid(3, {2, 2, 2}))));
  EXPECT_NO_THROW(validate(to_polyhedral(simplex_grid(2, {2, 2, 0}))));
}

TEST(Validate, RejectsBadFiniteElementMeshes)
{
  const std::vector<double> unit_tet{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  FiniteElementMesh good = single_cell(CellType::tetrahedron, unit_tet, 3);

  FiniteElementMesh empty;
  empty.dim = 3;
  EXPECT_NE(validation_message(empty).find("has no cells"), std::string::npos);

  FiniteElementMesh wrong_dim = good;
  wrong_dim.dim               = 4;
  EXPECT_EQ(validation_message(wrong_dim),
            "solid mesh 'test.msh': dimension 4 is not 2 or 3");

  FiniteElementMesh wrong_type = good;
  wrong_type.add_cell(CellType::triangle, {0, 1, 2});
  EXPECT_EQ(validation_message(wrong_type),
            "solid mesh 'test.msh': cell 1 is a triangle in a 3D mesh");

  FiniteElementMesh out_of_range = good;
  out_of_range.add_cell(CellType::tetrahedron, {0, 1, 2, 7});
  EXPECT_EQ(
    validation_message(out_of_range),
    "solid mesh 'test.msh': cell 1 refers to node 7 but the mesh has 4 nodes");

  FiniteElementMesh not_finite = good;
  not_finite.points[4]         = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(validation_message(not_finite),
            "solid mesh 'test.msh': point 1 has the coordinate nan");
  not_finite.points[4] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(validation_message(not_finite),
            "solid mesh 'test.msh': point 1 has the coordinate inf");

  FiniteElementMesh inverted = good;
  std::swap(inverted.cell_nodes[1], inverted.cell_nodes[2]);
  EXPECT_EQ(validation_message(inverted),
            "solid mesh 'test.msh': cell 0 is inverted (volume -0.166667 m^3)");

  FiniteElementMesh degenerate = good;
  degenerate.points[11]        = 1e-13; // apex nearly in the base plane
  EXPECT_NE(validation_message(degenerate)
              .find("cell 0 is degenerate (volume 1.66667e-14 m^3"),
            std::string::npos)
    << validation_message(degenerate);

  // A quadrilateral that folds over at a corner but keeps a positive area.
  FiniteElementMesh folded =
    single_cell(CellType::quadrilateral, {0, 0, 4, 0, 1, 1, 0, 4}, 2);
  EXPECT_EQ(validation_message(folded).rfind(
              "solid mesh 'test.msh': cell 0 is inverted at its node 2", 0),
            0u)
    << validation_message(folded);

  // Hexahedron with top and bottom swapped: negative volume.
  std::vector<double> upside_down = frustum_points;
  for (int n = 0; n < 8; ++n)
    upside_down[3 * n + 2] = 1.0 - upside_down[3 * n + 2];
  EXPECT_EQ(
    validation_message(single_cell(CellType::hexahedron, upside_down, 3))
      .rfind("solid mesh 'test.msh': cell 0 is inverted (volume -2.33333 m^3)",
             0),
    0u);

  FiniteElementMesh bad_offsets   = good;
  bad_offsets.cell_offsets.back() = 3;
  EXPECT_NE(validation_message(bad_offsets).find("cell_offsets"),
            std::string::npos);

  EXPECT_THROW(good.add_cell(CellType::tetrahedron, {0, 1, 2}), InputError);
}

TEST(Validate, ReportsTheSmallestFailingCellOnAnyNumberOfThreads)
{
  auto mesh = simplex_grid(3, {6, 6, 6});
  mesh.name = "solid mesh 'many.msh'";
  // Cells 1000 and 7 inverted: with several threads the check of cell 1000
  // may finish first, yet the message names cell 7.
  for (Index cell : {1000, 7})
    std::swap(mesh.cell_nodes[4 * cell + 1], mesh.cell_nodes[4 * cell + 2]);
  for (int threads : {1, 2, 3})
    {
      std::string message;
      try
        {
          validate(mesh, threads);
        }
      catch (const InputError &error)
        {
          message = error.what();
        }
      EXPECT_EQ(message.rfind("solid mesh 'many.msh': cell 7 is inverted", 0),
                0u)
        << message;
    }
}

TEST(Validate, RejectsBadPolyhedralMeshes)
{
  PolyhedralMesh square;
  square.dim           = 2;
  square.name          = "fluid mesh 'constant/polyMesh'";
  square.points        = {0, 0, 1, 0, 1, 1, 0, 1};
  square.cell_offsets  = {0, 4};
  square.cell_vertices = {0, 1, 2, 3};
  EXPECT_NO_THROW(validate(square));

  PolyhedralMesh clockwise = square;
  clockwise.cell_vertices  = {0, 3, 2, 1};
  EXPECT_EQ(validation_message(clockwise),
            "fluid mesh 'constant/polyMesh': cell 0 is inverted (area -1 m^2)");

  PolyhedralMesh non_convex = square;
  non_convex.points[4]      = 0.2; // vertex 2 pulled inside: a dart
  non_convex.points[5]      = 0.2;
  EXPECT_EQ(validation_message(non_convex),
            "fluid mesh 'constant/polyMesh': cell 0 is not convex (reflex "
            "angle at its vertex 2)");

  PolyhedralMesh out_of_range   = square;
  out_of_range.cell_vertices[3] = 9;
  EXPECT_EQ(validation_message(out_of_range),
            "fluid mesh 'constant/polyMesh': cell 0 refers to point 9 but the "
            "mesh has 4 points");

  PolyhedralMesh flat = square;
  flat.points         = {0, 0, 1, 0, 1, 1e-13, 0, 1e-13};
  EXPECT_NE(validation_message(flat).find("cell 0 is degenerate"),
            std::string::npos);

  PolyhedralMesh cube = to_polyhedral(tensor_grid(3, {1, 1, 1}));
  cube.name           = "fluid mesh 'constant/polyMesh'";
  EXPECT_NO_THROW(validate(cube));
  PolyhedralMesh dented = cube;
  // Node 6 = (1,1,1) pushed towards the centre: faces through it are warped
  // far beyond the convexity tolerance.
  dented.points[18] = dented.points[19] = dented.points[20] = 0.7;
  EXPECT_NE(validation_message(dented).find("cell 0 is not convex"),
            std::string::npos)
    << validation_message(dented);
  PolyhedralMesh missing_face = cube;
  missing_face.cell_faces.pop_back();
  missing_face.cell_offsets.back() -= 1;
  missing_face.cell_faces.resize(3);
  missing_face.cell_offsets.back() = 3;
  EXPECT_EQ(validation_message(missing_face),
            "fluid mesh 'constant/polyMesh': cell 0 has 3 faces (a polyhedron "
            "needs 4)");
  PolyhedralMesh nan_point = cube;
  nan_point.points[0]      = std::nan("");
  EXPECT_EQ(validation_message(nan_point),
            "fluid mesh 'constant/polyMesh': point 0 has the coordinate nan");
  PolyhedralMesh no_cells;
  no_cells.dim = 3;
  EXPECT_EQ(validation_message(no_cells), "fluid mesh: the mesh has no cells");
}

TEST(ToPolyhedral, KeepsMeasuresAndRejectsWarpedHexahedra)
{
  const Box box{{0, 0, 0}, {2, 1, 1}};
  for (const auto &mesh : {tensor_grid(3, {3, 2, 2}, box),
                           prism_grid({2, 2, 2}, box),
                           simplex_grid(3, {2, 2, 1}, box)})
    {
      const auto fe         = cell_measures(mesh);
      const auto polyhedral = cell_measures(to_polyhedral(mesh));
      ASSERT_EQ(fe.size(), polyhedral.size());
      for (std::size_t c = 0; c < fe.size(); ++c)
        EXPECT_NEAR(fe[c], polyhedral[c], 1e-15);
    }
  const auto quads = tensor_grid(2, {3, 2, 0}, box);
  EXPECT_NEAR(total(cell_measures(to_polyhedral(quads))), 2.0, 1e-14);

  FiniteElementMesh warped = tensor_grid(3, {2, 2, 2}, box);
  perturb_interior(warped, 0.05, box);
  try
    {
      to_polyhedral(warped);
      FAIL() << "a warped hexahedron must be rejected";
    }
  catch (const InputError &error)
    {
      EXPECT_NE(std::string(error.what()).find("non-planar face"),
                std::string::npos);
    }
}
