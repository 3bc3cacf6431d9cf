// The exact degrees of freedom and the L2 norms of fsci-transfer against
// integrals known in closed form on the boxes of the io/ fixtures.
#include "transfer_lib/cli/discrete_fields.hpp"
#include "transfer_lib/io/mesh_readers.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numeric>

namespace fsci::transfer::cli
{
  namespace
  {
    // The tests run in transfer_lib/cli.
    const std::string data = "../io/tests/data/";

    // ∫ f^2 of f = 1 + 2x - 3y + 0.5z over the box [0,a] x [0,b] x [0,c]
    // (c = 0: the rectangle [0,a] x [0,b] in the plane z = 0): measure *
    // (mean^2 + variance), the coordinates being independent and uniform.
    double
    linear_squared_integral(double a, double b, double c)
    {
      const double mean     = 1 + 2 * a / 2 - 3 * b / 2 + 0.5 * c / 2;
      const double variance = (4 * a * a + 9 * b * b + 0.25 * c * c) / 12;
      return a * b * (c > 0 ? c : 1) * (mean * mean + variance);
    }

    // ∫ f^2 of the smooth field over [0,1] x [0,0.5] x [0,0.25]:
    // ∫ sin^2(2 pi x) = 1/2, ∫ cos^2(2 pi y) over half a period = 1/4,
    // ∫ (1 + z/2)^2 dz = ((1 + c/2)^3 - 1) / (3/2).
    double
    smooth_squared_integral_over_box()
    {
      return 0.5 * 0.25 * (std::pow(1.125, 3) - 1) / 1.5;
    }

    double
    total(const std::vector<double> &values)
    {
      return std::accumulate(values.begin(), values.end(), 0.0);
    }
  } // namespace

  TEST(DiscreteFields, AnalyticFields)
  {
    EXPECT_DOUBLE_EQ(evaluate(AnalyticField::linear, {0.5, 0.25, 2}), 2.25);
    EXPECT_DOUBLE_EQ(evaluate(AnalyticField::constant, {3, 4, 5}), 1.0);
    EXPECT_NEAR(evaluate(AnalyticField::smooth, {0.25, 0.5, 1}), -1.5, 1e-15);
    EXPECT_EQ(parse_analytic_field("smooth"), AnalyticField::smooth);
    EXPECT_THROW(parse_analytic_field("quadratic"), InputError);
  }

  TEST(DiscreteFields, NodalLinearFieldIsExactOnEveryCellType)
  {
    struct Case
    {
      std::string file;
      double      a, b, c; // box sizes
    };
    for (const Case &box : {Case{"gmsh/box_tet_v41.msh", 1, 0.5, 0.25},
                            Case{"gmsh/box_mixed_v41.msh", 1, 1, 0.5},
                            Case{"gmsh/square_tri_v41.msh", 1, 1, 0},
                            Case{"gmsh/square_quad_v41.msh", 2, 1, 0}})
      {
        SCOPED_TRACE(box.file);
        const FiniteElementMesh   mesh = io::read_gmsh(data + box.file).mesh;
        const std::vector<double> values =
          nodal_values(mesh, AnalyticField::linear);
        const std::vector<bool> all(mesh.n_nodes(), true);
        const SquaredNorms      norms =
          nodal_squared_norms(mesh, values, all, AnalyticField::linear);
        EXPECT_LT(norms.error, 1e-28);
        const double expected = linear_squared_integral(box.a, box.b, box.c);
        EXPECT_NEAR(norms.exact, expected, 1e-13 * expected);
      }
  }

  TEST(DiscreteFields, NodalErrorOfAConstantOffset)
  {
    // Values off by 0.5 everywhere: the error norm squared is 0.25 |domain|
    // (gmsh's node positions are off by 1e-13).
    const FiniteElementMesh mesh =
      io::read_gmsh(data + "gmsh/box_mixed_v41.msh").mesh;
    std::vector<double> values(mesh.n_nodes(), 1.5);
    const SquaredNorms  norms =
      nodal_squared_norms(mesh,
                          values,
                          std::vector<bool>(mesh.n_nodes(), true),
                          AnalyticField::constant);
    EXPECT_NEAR(norms.error, 0.25 * 0.5, 1e-13);
    EXPECT_NEAR(norms.exact, 0.5, 1e-13);
    EXPECT_NEAR(norms.measure, 0.5, 1e-13);
  }

  TEST(DiscreteFields, UncoveredNodesDropTheirCells)
  {
    const FiniteElementMesh mesh =
      io::read_gmsh(data + "gmsh/square_quad_v41.msh").mesh;
    // Cover only the nodes with x <= 1: the left 2 x 2 cells of [0,2] x [0,1].
    std::vector<bool> covered(mesh.n_nodes());
    for (Index node = 0; node < mesh.n_nodes(); ++node)
      covered[node] = mesh.points[2 * node] <= 1 + 1e-9;
    const SquaredNorms norms =
      nodal_squared_norms(mesh,
                          std::vector<double>(mesh.n_nodes(), 0.0),
                          covered,
                          AnalyticField::constant);
    EXPECT_NEAR(norms.error, 1.0, 1e-11);
    EXPECT_NEAR(norms.exact, 1.0, 1e-11);
    EXPECT_NEAR(norms.measure, 1.0, 1e-11);
  }

  TEST(DiscreteFields, SmoothFieldNormOnTetrahedraAndPolyhedra)
  {
    const double            expected = smooth_squared_integral_over_box();
    const FiniteElementMesh tetrahedra =
      io::read_gmsh(data + "gmsh/box_tet_v41.msh").mesh;
    const SquaredNorms nodal =
      nodal_squared_norms(tetrahedra,
                          std::vector<double>(tetrahedra.n_nodes(), 0.0),
                          std::vector<bool>(tetrahedra.n_nodes(), true),
                          AnalyticField::smooth);
    // Degree 6 quadrature on cells of size 0.3 against a field of wave
    // length 1: accurate to about 1e-5 relative (measured 1.2e-5).
    EXPECT_NEAR(nodal.exact, expected, 3e-5 * expected);
    EXPECT_NEAR(nodal.error, expected, 3e-5 * expected);

    const PolyhedralMesh hexahedra =
      io::read_openfoam(data + "openfoam/box3d_ascii");
    const SquaredNorms cellwise =
      cellwise_squared_norms(hexahedra,
                             std::vector<double>(hexahedra.n_cells(), 0.0),
                             std::vector<double>(hexahedra.n_cells(), 1.0),
                             AnalyticField::smooth);
    EXPECT_NEAR(cellwise.exact, expected, 3e-5 * expected);
  }

  TEST(DiscreteFields, CellMeansIntegrateTheField)
  {
    // Sum of mean * measure = ∫ f, and the mean of a linear field over a box
    // cell is its value at the cell centre.
    for (const std::string name : {"box3d_binary", "channel2d_ascii"})
      {
        SCOPED_TRACE(name);
        const PolyhedralMesh mesh =
          io::read_openfoam(data + "openfoam/" + name);
        const std::vector<double> means =
          cell_means(mesh, AnalyticField::linear);
        const std::vector<double> measures = cell_measures(mesh);
        std::vector<double>       integrals(means.size());
        for (std::size_t c = 0; c < means.size(); ++c)
          integrals[c] = means[c] * measures[c];
        // box3d: [0,1] x [0,0.5] x [0,0.25]; channel2d: [0,2] x [0,1].
        const double expected =
          mesh.dim == 3 ? 0.125 * (1 + 1 - 0.75 + 0.0625) : 2.0 * (1 + 2 - 1.5);
        EXPECT_NEAR(total(integrals), expected, 1e-14);
        const SquaredNorms constant_error =
          cellwise_squared_norms(mesh,
                                 cell_means(mesh, AnalyticField::constant),
                                 std::vector<double>(mesh.n_cells(), 1.0),
                                 AnalyticField::constant);
        EXPECT_LT(constant_error.error, 1e-28);
        EXPECT_NEAR(constant_error.exact, total(measures), 1e-14);
      }
  }

  TEST(DiscreteFields, CoveredFractionWeightsTheCells)
  {
    const PolyhedralMesh mesh =
      io::read_openfoam(data + "openfoam/channel2d_ascii");
    std::vector<double> weights(mesh.n_cells(), 0.0);
    weights[0] = 0.5;
    const SquaredNorms norms =
      cellwise_squared_norms(mesh,
                             std::vector<double>(mesh.n_cells(), 0.0),
                             weights,
                             AnalyticField::constant);
    EXPECT_NEAR(norms.error, 0.5 * cell_measures(mesh)[0], 1e-15);
    EXPECT_NEAR(norms.measure, 0.5 * cell_measures(mesh)[0], 1e-15);
  }
} // namespace fsci::transfer::cli
