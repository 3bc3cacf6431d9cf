// The benchmark figures are only as good as its meshes: these tests pin the
// geometry that both benchmark executables rely on.
#include "transfer_lib/bench/benchmark_meshes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <gtest/gtest.h>
#include <map>
#include <numeric>

using namespace fsci::transfer;

namespace
{
  double
  total(const std::vector<double> &values)
  {
    return std::accumulate(values.begin(), values.end(), 0.0);
  }
} // namespace


TEST(BenchmarkMeshes, SolidIsAValidRotatedCubeOfSixTetsPerSubCube)
{
  const FiniteElementMesh solid = bench::make_rotated_solid_cube(5);
  EXPECT_NO_THROW(validate(solid));
  EXPECT_EQ(solid.n_cells(), 6 * 5 * 5 * 5);
  EXPECT_EQ(solid.n_nodes(), 6 * 6 * 6);

  // A rotation keeps the volume: 0.6^3, to round-off.
  const std::vector<double> volumes = cell_measures(solid);
  EXPECT_NEAR(total(volumes), 0.216, 1e-14);
  for (const double volume : volumes)
    EXPECT_GT(volume, 0.0);

  // Inside the unit box, with the margin stated in the header (0.9625).
  const auto [lowest, highest] =
    std::minmax_element(solid.points.begin(), solid.points.end());
  EXPECT_GT(*lowest, 0.03);
  EXPECT_LT(*highest, 0.97);
}

TEST(BenchmarkMeshes, SolidTetrahedraMeetFaceToFace)
{
  // A conforming mesh: every face belongs to one tetrahedron on the boundary
  // (2 triangles per sub-cube face there) and to two inside.
  const int                           m     = 4;
  const FiniteElementMesh             solid = bench::make_rotated_solid_cube(m);
  std::map<std::array<Index, 3>, int> face_count;
  for (Index cell = 0; cell < solid.n_cells(); ++cell)
    {
      const Index *nodes = &solid.cell_nodes[solid.cell_offsets[cell]];
      for (int left_out = 0; left_out < 4; ++left_out)
        {
          std::array<Index, 3> face{};
          int                  k = 0;
          for (int v = 0; v < 4; ++v)
            if (v != left_out)
              face[k++] = nodes[v];
          std::sort(face.begin(), face.end());
          ++face_count[face];
        }
    }
  int boundary = 0, interior = 0, other = 0;
  for (const auto &[face, count] : face_count)
    (count == 1 ? boundary : count == 2 ? interior : other) += 1;
  EXPECT_EQ(boundary, 6 * m * m * 2);
  EXPECT_EQ(interior, (4 * solid.n_cells() - boundary) / 2);
  EXPECT_EQ(other, 0);
}

TEST(BenchmarkMeshes, FluidBoxFillsTheUnitCubeWithSharedFaces)
{
  const int            n     = 4;
  const PolyhedralMesh fluid = bench::make_fluid_box(n);
  EXPECT_NO_THROW(validate(fluid));
  EXPECT_EQ(fluid.n_cells(), n * n * n);
  EXPECT_EQ(static_cast<int>(fluid.face_offsets.size()) - 1,
            3 * (n + 1) * n * n);

  const std::vector<double> volumes = cell_measures(fluid);
  EXPECT_NEAR(total(volumes), 1.0, 1e-14);
  for (const double volume : volumes)
    EXPECT_NEAR(volume, 1.0 / (n * n * n), 1e-15);

  // Cell (i,j,k) has index i + n (j + n k): the mean of its points is its
  // centre ((i + 1/2) / n, ...).
  const Index           cell = 1 + n * (2 + n * 3);
  std::array<double, 3> centre{};
  int                   n_corners = 0;
  for (Index f = fluid.cell_offsets[cell]; f < fluid.cell_offsets[cell + 1];
       ++f)
    {
      const Index face = fluid.cell_faces[f];
      for (Index v = fluid.face_offsets[face]; v < fluid.face_offsets[face + 1];
           ++v, ++n_corners)
        for (int d = 0; d < 3; ++d)
          centre[d] += fluid.points[3 * fluid.face_vertices[v] + d];
    }
  EXPECT_EQ(n_corners, 24);
  EXPECT_NEAR(centre[0] / n_corners, 1.5 / n, 1e-15);
  EXPECT_NEAR(centre[1] / n_corners, 2.5 / n, 1e-15);
  EXPECT_NEAR(centre[2] / n_corners, 3.5 / n, 1e-15);
}

TEST(BenchmarkMeshes, FluidCellsHaveTheSizeOfTheSolidCellBoxes)
{
  for (const int m : {16, 24, 32})
    {
      const FiniteElementMesh solid = bench::make_rotated_solid_cube(m);
      const int               n     = bench::matching_fluid_subdivisions(solid);
      const double ratio = (1.0 / n) / bench::mean_cell_box_size(solid);
      EXPECT_GT(ratio, 0.95) << "m = " << m;
      EXPECT_LT(ratio, 1.05) << "m = " << m;
    }
  // An unrotated sub-cube is the box of each of its Kuhn tetrahedra, so the
  // rotated boxes are larger than the sub-cube edge 0.6 / m.
  const FiniteElementMesh solid = bench::make_rotated_solid_cube(10);
  EXPECT_GT(bench::mean_cell_box_size(solid), 0.06);
  EXPECT_LT(bench::mean_cell_box_size(solid), 0.06 * std::sqrt(3.0));
}
