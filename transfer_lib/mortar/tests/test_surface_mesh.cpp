// SurfaceMesh validation, nodal normals, the Householder frame, the
// Gauss-Legendre rules, the biorthogonality of the dual basis, and the
// legal but empty case of no overlap.
#include "transfer_lib/geometry/clipping.hpp"
#include "transfer_lib/mortar/gauss_legendre.hpp"
#include "transfer_lib/mortar/tests/mortar_test_meshes.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <string>

namespace fsci::transfer
{
  namespace
  {
    using mortar_test::Faces;
    using mortar_test::Point3;

    SurfaceMesh
    two_segments()
    {
      SurfaceMesh surface;
      surface.dim    = 2;
      surface.name   = "upper body";
      surface.points = {0.0, 0.0, 1.0, 0.0, 2.0, 0.5};
      surface.add_cell({0, 1});
      surface.add_cell({1, 2});
      return surface;
    }

    SurfaceMesh
    triangle_and_quadrilateral()
    {
      SurfaceMesh surface;
      surface.dim    = 3;
      surface.name   = "lower body";
      surface.points = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 2, 0, 0};
      surface.add_cell({0, 1, 2, 3});
      surface.add_cell({1, 4, 2});
      return surface;
    }

    // Expects InputError whose message contains every fragment.
    void
    expect_input_error(const SurfaceMesh              &surface,
                       const std::vector<std::string> &fragments)
    {
      try
        {
          validate(surface);
          ADD_FAILURE() << "no InputError for surface " << surface.name;
        }
      catch (const InputError &error)
        {
          const std::string message = error.what();
          for (const std::string &fragment : fragments)
            EXPECT_NE(message.find(fragment), std::string::npos)
              << "message \"" << message << "\" lacks \"" << fragment << "\"";
        }
    }

    TEST(MortarSurfaceMesh, ValidSurfacesPass)
    {
      EXPECT_NO_THROW(validate(two_segments()));
      EXPECT_NO_THROW(validate(triangle_and_quadrilateral()));
    }

    TEST(MortarSurfaceMesh, NonFiniteCoordinate)
    {
      SurfaceMesh surface = two_segments();
      surface.points[3]   = std::numeric_limits<double>::quiet_NaN();
      expect_input_error(surface, {"upper body", "node 1", "non-finite"});
      surface.points[3] = std::numeric_limits<double>::infinity();
      expect_input_error(surface, {"upper body", "node 1", "non-finite"});
    }

    TEST(MortarSurfaceMesh, DegenerateCells)
    {
      SurfaceMesh segment = two_segments();
      segment.points[4]   = 1.0; // node 2 onto node 1
      segment.points[5]   = 0.0;
      expect_input_error(segment,
                         {"upper body", "cell 1", "degenerate segment"});

      SurfaceMesh repeated = two_segments();
      repeated.cell_nodes  = {0, 1, 1, 1};
      expect_input_error(repeated, {"cell 1", "repeated node 1"});

      SurfaceMesh collinear = triangle_and_quadrilateral();
      collinear.points[12]  = 1.0; // node 4 onto the line of nodes 1 and 2
      collinear.points[13]  = 0.5;
      expect_input_error(collinear,
                         {"lower body", "cell 1", "degenerate triangle"});

      SurfaceMesh folded   = triangle_and_quadrilateral();
      folded.cell_nodes[2] = 3; // loop 0-1-3-2: a bow tie
      folded.cell_nodes[3] = 2;
      expect_input_error(folded, {"lower body", "cell 0", "quadrilateral"});

      SurfaceMesh non_convex = triangle_and_quadrilateral();
      non_convex.points[6]   = 0.3; // node 2 inside the triangle 0-1-3
      non_convex.points[7]   = 0.3;
      expect_input_error(non_convex, {"cell 0", "non-convex", "corner 2"});
    }

    TEST(MortarSurfaceMesh, IndexOutOfRangeAndWrongNodeCounts)
    {
      SurfaceMesh out_of_range   = triangle_and_quadrilateral();
      out_of_range.cell_nodes[5] = 5;
      expect_input_error(out_of_range,
                         {"lower body",
                          "cell 1",
                          "node index 5 out of range [0, 5)"});

      SurfaceMesh negative   = two_segments();
      negative.cell_nodes[0] = -1;
      expect_input_error(negative, {"cell 0", "node index -1 out of range"});

      SurfaceMesh triangle_in_2d = two_segments();
      triangle_in_2d.add_cell({0, 1, 2});
      expect_input_error(triangle_in_2d, {"cell 2", "has 3 nodes", "segment"});

      SurfaceMesh segment_in_3d = triangle_and_quadrilateral();
      segment_in_3d.add_cell({0, 1});
      expect_input_error(segment_in_3d, {"cell 2", "has 2 nodes"});

      SurfaceMesh bad_offsets         = two_segments();
      bad_offsets.cell_offsets.back() = 3;
      expect_input_error(bad_offsets, {"cell_offsets"});
    }

    TEST(MortarSurfaceMesh, DimensionErrors)
    {
      SurfaceMesh four_d = two_segments();
      four_d.dim         = 4;
      expect_input_error(four_d, {"upper body", "dimension 4 is not 2 or 3"});

      SurfaceMesh ragged = two_segments();
      ragged.points.push_back(1.0);
      expect_input_error(ragged,
                         {"7 values, not a multiple of the dimension 2"});

      SurfaceMesh empty;
      empty.dim    = 3;
      empty.name   = "nothing";
      empty.points = {0.0, 0.0, 0.0};
      expect_input_error(empty, {"nothing", "no cells"});

      SurfaceMesh volume_ids     = two_segments();
      volume_ids.volume_node_ids = {4, 7};
      expect_input_error(volume_ids,
                         {"volume_node_ids has 2 entries for 3 nodes"});

      // A 2D slave against a 3D master.
      try
        {
          assemble_mortar_operator(two_segments(),
                                   triangle_and_quadrilateral());
          ADD_FAILURE() << "no InputError for mismatched dimensions";
        }
      catch (const InputError &error)
        {
          const std::string message = error.what();
          EXPECT_NE(message.find("dimension mismatch"), std::string::npos)
            << message;
          EXPECT_NE(message.find("'upper body' is 2D"), std::string::npos)
            << message;
          EXPECT_NE(message.find("'lower body' is 3D"), std::string::npos)
            << message;
        }
    }

    TEST(MortarSurfaceMesh, NodalNormalsOfACircleAreRadial)
    {
      // Counter-clockwise arc of the unit circle: outward normal (dy, -dx)
      // points away from the centre; for equal segments the area-weighted
      // average at a node is exactly radial.
      const int         n      = 12;
      const SurfaceMesh circle = mortar_test::curve_surface(
        n,
        [](const double u)
          {
            return std::array<double, 2>{std::cos(2.0 * u), std::sin(2.0 * u)};
          },
        false,
        0.0,
        "circle");
      const std::vector<double> normals = nodal_normals(circle);
      for (Index k = 1; k < n; ++k)
        {
          EXPECT_NEAR(normals[2 * k], circle.points[2 * k], 1e-14);
          EXPECT_NEAR(normals[2 * k + 1], circle.points[2 * k + 1], 1e-14);
        }
      // End node: the normal of its only segment.
      const double angle = 2.0 / n;
      EXPECT_NEAR(normals[0], std::cos(0.5 * angle), 1e-14);
      EXPECT_NEAR(normals[1], std::sin(0.5 * angle), 1e-14);
    }

    TEST(MortarSurfaceMesh, NodalNormalsAreAreaWeighted)
    {
      // Nodes 1 and 2 are shared by the unit square (area vector (0, 0, 1))
      // and the triangle 1-4-2 = (1,0,0)-(2,0,1)-(1,1,0), whose area vector
      // is 0.5 (x4 - x1) x (x2 - x1) = 0.5 (1,0,1) x (0,1,0) = 0.5 (-1,0,1).
      SurfaceMesh surface               = triangle_and_quadrilateral();
      surface.points[14]                = 1.0; // node 4 at (2, 0, 1)
      const std::vector<double> normals = nodal_normals(surface);
      // Node 0: square only.
      EXPECT_NEAR(normals[0], 0.0, 1e-15);
      EXPECT_NEAR(normals[2], 1.0, 1e-15);
      // Node 1: (0, 0, 1) + 0.5 (-1, 0, 1) = (-0.5, 0, 1.5), normalised.
      const double length = std::sqrt(0.25 + 2.25);
      EXPECT_NEAR(normals[3], -0.5 / length, 1e-15);
      EXPECT_NEAR(normals[4], 0.0, 1e-15);
      EXPECT_NEAR(normals[5], 1.5 / length, 1e-15);
      // Node 4: the triangle only, (-1, 0, 1) / √2.
      EXPECT_NEAR(normals[12], -std::sqrt(0.5), 1e-15);
      EXPECT_NEAR(normals[14], std::sqrt(0.5), 1e-15);
    }

    TEST(MortarSurfaceMesh, OrientCellsOutward)
    {
      // The unit square's boundary with segments in both directions, and
      // the unit cube's faces as loops of either orientation.
      SurfaceMesh square;
      square.dim    = 2;
      square.name   = "square";
      square.points = {0, 0, 1, 0, 1, 1, 0, 1};
      square.add_cell({0, 1});
      square.add_cell({2, 1});
      square.add_cell({2, 3});
      square.add_cell({0, 3});
      orient_cells_outward(square, std::vector<double>(4 * 2, 0.5));

      SurfaceMesh cube;
      cube.dim  = 3;
      cube.name = "cube";
      for (int node = 0; node < 8; ++node)
        for (int d = 0; d < 3; ++d)
          cube.points.push_back((node >> d) & 1);
      for (const std::vector<Index> &face :
           std::vector<std::vector<Index>>{{0, 1, 3, 2},
                                           {4, 5, 7, 6},
                                           {0, 1, 5, 4},
                                           {2, 6, 7, 3},
                                           {0, 4, 6, 2},
                                           {1, 3, 7, 5}})
        cube.add_cell(face);
      orient_cells_outward(cube, std::vector<double>(6 * 3, 0.5));

      for (const SurfaceMesh *surface : {&square, &cube})
        {
          const int                 dim     = surface->dim;
          const std::vector<double> normals = nodal_normals(*surface);
          for (Index node = 0; node < surface->n_nodes(); ++node)
            for (int d = 0; d < dim; ++d)
              {
                const double outward =
                  surface->points[node * dim + d] > 0.5 ? 1.0 : -1.0;
                EXPECT_NEAR(normals[node * dim + d],
                            outward / std::sqrt(dim),
                            1e-15)
                  << surface->name << " node " << node;
              }
        }

      // An inside point in the plane of the first face.
      std::vector<double> in_plane(6 * 3, 0.5);
      in_plane[2] = 0.0;
      try
        {
          orient_cells_outward(cube, in_plane);
          ADD_FAILURE() << "no InputError for an inside point in the plane";
        }
      catch (const InputError &error)
        {
          const std::string message = error.what();
          EXPECT_NE(message.find("cube"), std::string::npos) << message;
          EXPECT_NE(message.find("cell 0"), std::string::npos) << message;
          EXPECT_NE(message.find("plane"), std::string::npos) << message;
        }
      EXPECT_THROW(orient_cells_outward(cube, std::vector<double>(5, 0.5)),
                   InputError);
    }

    TEST(MortarSurfaceMesh, HouseholderFrameIsOrthogonalWithNormalFirst)
    {
      const std::vector<std::vector<double>> normals = {{1.0, 0.0, 0.0},
                                                        {-1.0, 0.0, 0.0},
                                                        {0.0, 0.0, -1.0},
                                                        {0.48, -0.6, 0.64},
                                                        {-0.36, 0.48, 0.8}};
      for (const std::vector<double> &n : normals)
        for (const int dim : {2, 3})
          {
            std::vector<double> normal(n.begin(), n.begin() + dim);
            double              length = 0.0;
            for (const double c : normal)
              length += c * c;
            if (length == 0.0)
              continue;
            for (double &c : normal)
              c /= std::sqrt(length);
            const std::vector<double> frame =
              householder_frame(normal.data(), dim);
            for (int i = 0; i < dim; ++i)
              {
                double on_normal = 0.0;
                for (int k = 0; k < dim; ++k)
                  on_normal += frame[i * dim + k] * normal[k];
                EXPECT_NEAR(on_normal, i == 0 ? 1.0 : 0.0, 1e-15);
                for (int j = 0; j < dim; ++j)
                  {
                    double product = 0.0;
                    for (int k = 0; k < dim; ++k)
                      product += frame[i * dim + k] * frame[j * dim + k];
                    EXPECT_NEAR(product, i == j ? 1.0 : 0.0, 1e-15);
                  }
              }
          }
      const double not_unit[3] = {1.0, 1.0, 0.0};
      EXPECT_THROW(householder_frame(not_unit, 3), InputError);
    }

    TEST(MortarGaussLegendre, ExactForDegreeTwoNMinusOne)
    {
      for (int n = 1; n <= 10; ++n)
        {
          const LineQuadrature rule = gauss_legendre(n);
          for (int degree = 0; degree <= 2 * n - 1; ++degree)
            {
              double integral = 0.0;
              for (int q = 0; q < n; ++q)
                integral += rule.weights[q] * std::pow(rule.points[q], degree);
              EXPECT_NEAR(integral, 1.0 / (degree + 1), 1e-15)
                << n << " points, degree " << degree;
            }
        }
    }

    // ∫_K psi_i phi_j = δ_ij ∫_K phi_i, integrated here with an independent
    // rule (8 x 8 Gauss points on the reference square, a degree 8 rule on
    // triangles) on distorted cells.
    TEST(MortarDualBasis, BiorthogonalOnDistortedCells)
    {
      // A planar quadrilateral far from a parallelogram, tilted in space; a
      // sliver-ish triangle; a segment.
      SurfaceMesh quadrilateral;
      quadrilateral.dim    = 3;
      quadrilateral.points = {
        0.0, 0.0, 0.0, 2.0, 0.1, 0.2, 1.4, 1.3, 0.4, -0.2, 0.6, 0.1};
      quadrilateral.add_cell({0, 1, 2, 3});
      // Make the fourth node coplanar with the first three.
      {
        const Point3 a{0.0, 0.0, 0.0}, b{2.0, 0.1, 0.2}, c{1.4, 1.3, 0.4};
        const Point3 e1{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        const Point3 e2{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        const Point3 normal{e1[1] * e2[2] - e1[2] * e2[1],
                            e1[2] * e2[0] - e1[0] * e2[2],
                            e1[0] * e2[1] - e1[1] * e2[0]};
        // z of node 3 from normal · (x3 - a) = 0.
        quadrilateral.points[11] = -(normal[0] * quadrilateral.points[9] +
                                     normal[1] * quadrilateral.points[10]) /
                                   normal[2];
      }
      ASSERT_NO_THROW(validate(quadrilateral));

      SurfaceMesh triangle;
      triangle.dim    = 3;
      triangle.points = {0.0, 0.0, 0.0, 3.0, 0.2, 1.0, 0.4, 0.3, -0.5};
      triangle.add_cell({0, 1, 2});

      SurfaceMesh segment;
      segment.dim    = 2;
      segment.points = {0.3, -0.2, 1.7, 0.9};
      segment.add_cell({0, 1});

      const LineQuadrature gauss = gauss_legendre(8);
      auto check = [&](const SurfaceMesh &surface, const auto &integrate)
        {
          const int                 n = surface.n_cell_nodes(0);
          const std::vector<double> a = dual_basis_coefficients(surface, 0);
          ASSERT_EQ(static_cast<int>(a.size()), n * n);
          std::vector<double> psi_phi(n * n, 0.0), phi(n, 0.0);
          integrate(
            [&](const double weight, const std::array<double, 4> &shape)
              {
                for (int i = 0; i < n; ++i)
                  {
                    phi[i] += weight * shape[i];
                    double psi = 0.0;
                    for (int l = 0; l < n; ++l)
                      psi += a[i * n + l] * shape[l];
                    for (int j = 0; j < n; ++j)
                      psi_phi[i * n + j] += weight * psi * shape[j];
                  }
              });
          for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
              EXPECT_NEAR(psi_phi[i * n + j], i == j ? phi[i] : 0.0, 1e-12)
                << surface.name << " " << i << " " << j;
        };

      check(
        quadrilateral,
        [&](const auto &add)
          {
            const double *x = quadrilateral.points.data();
            for (int p = 0; p < 8; ++p)
              for (int q = 0; q < 8; ++q)
                {
                  const double xi = gauss.points[p], eta = gauss.points[q];
                  const std::array<double, 4> shape{(1 - xi) * (1 - eta),
                                                    xi * (1 - eta),
                                                    xi * eta,
                                                    (1 - xi) * eta};
                  const std::array<double, 4> d_xi{-(1 - eta),
                                                   1 - eta,
                                                   eta,
                                                   -eta};
                  const std::array<double, 4> d_eta{-(1 - xi), -xi, xi, 1 - xi};
                  Point3                      t1{0, 0, 0}, t2{0, 0, 0};
                  for (int a = 0; a < 4; ++a)
                    for (int d = 0; d < 3; ++d)
                      {
                        t1[d] += d_xi[a] * x[3 * a + d];
                        t2[d] += d_eta[a] * x[3 * a + d];
                      }
                  const double jacobian =
                    std::sqrt(std::pow(t1[1] * t2[2] - t1[2] * t2[1], 2) +
                              std::pow(t1[2] * t2[0] - t1[0] * t2[2], 2) +
                              std::pow(t1[0] * t2[1] - t1[1] * t2[0], 2));
                  add(gauss.weights[p] * gauss.weights[q] * jacobian, shape);
                }
          });
      check(triangle,
            [&](const auto &add)
              {
                const double area =
                  0.5 * std::sqrt(std::pow(0.2 * -0.5 - 1.0 * 0.3, 2) +
                                  std::pow(1.0 * 0.4 - 3.0 * -0.5, 2) +
                                  std::pow(3.0 * 0.3 - 0.2 * 0.4, 2));
                const geometry::SimplexQuadrature rule =
                  geometry::triangle_quadrature(8);
                for (int q = 0; q < rule.n_points; ++q)
                  add(rule.weights[q] * area,
                      {rule.barycentric[3 * q],
                       rule.barycentric[3 * q + 1],
                       rule.barycentric[3 * q + 2],
                       0.0});
              });
      check(segment,
            [&](const auto &add)
              {
                const double length = std::hypot(1.4, 1.1);
                for (int q = 0; q < 8; ++q)
                  add(gauss.weights[q] * length,
                      {1 - gauss.points[q], gauss.points[q], 0.0, 0.0});
              });

      // The segment's dual basis is the classical psi_1 = 2 phi_1 - phi_2.
      const std::vector<double> a = dual_basis_coefficients(segment, 0);
      EXPECT_NEAR(a[0], 2.0, 1e-14);
      EXPECT_NEAR(a[1], -1.0, 1e-14);
      EXPECT_THROW(dual_basis_coefficients(segment, 1), InputError);
    }

    TEST(MortarNoOverlap, EmptyOperatorAndWarning)
    {
      const SurfaceMesh slave = mortar_test::patch_surface(
        4,
        4,
        Faces::triangles,
        [](double u, double v) { return Point3{u, v, 0.0}; },
        true,
        0.2,
        false,
        "slave");
      // Facing the slave, but 5 below it: beyond the automatic search
      // distance (twice the largest cell diameter, here < 1).
      const SurfaceMesh far = mortar_test::patch_surface(
        3,
        3,
        Faces::quadrilaterals,
        [](double u, double v) { return Point3{u, v, -5.0}; },
        false,
        0.2,
        false,
        "far master");
      // Right below, but facing the same way as the slave: not a partner.
      const SurfaceMesh same_way = mortar_test::patch_surface(
        3,
        3,
        Faces::quadrilaterals,
        [](double u, double v) { return Point3{u, v, -0.1}; },
        true,
        0.2,
        false,
        "master facing away");
      for (const SurfaceMesh *master : {&far, &same_way})
        {
          const MortarOperator mortar =
            assemble_mortar_operator(slave, *master);
          EXPECT_EQ(mortar.mortar_matrix.nnz(), 0);
          EXPECT_EQ(mortar.mortar_matrix.n_rows, slave.n_nodes());
          EXPECT_EQ(mortar.mortar_matrix.n_cols, master->n_nodes());
          EXPECT_EQ(static_cast<Index>(mortar.mortar_matrix.row_offsets.size()),
                    slave.n_nodes() + 1);
          EXPECT_EQ(mortar.transfer_matrix.nnz(), 0);
          EXPECT_TRUE(mortar.candidate_nodes.empty());
          EXPECT_EQ(mortar.overlap_area, 0.0);
          EXPECT_NEAR(mortar.slave_area, 1.0, 1e-14);
          for (const double g : mortar.weighted_gap)
            EXPECT_EQ(g, 0.0);
          ASSERT_EQ(mortar.warnings.size(), 1u);
          EXPECT_NE(mortar.warnings[0].find("no overlap"), std::string::npos);
          EXPECT_NE(mortar.warnings[0].find(master->name), std::string::npos);
        }
      // With a search distance that reaches it, the far master covers the
      // whole slave at the gap 5.
      MortarOptions wide;
      wide.search_distance         = 5.5;
      const MortarOperator reached = assemble_mortar_operator(slave, far, wide);
      EXPECT_TRUE(reached.warnings.empty());
      EXPECT_GT(reached.statistics.pairs, 0);
      EXPECT_EQ(static_cast<Index>(reached.candidate_nodes.size()),
                slave.n_nodes());
      EXPECT_NEAR(reached.overlap_area, 1.0, 1e-12);
      for (Index k = 0; k < slave.n_nodes(); ++k)
        EXPECT_NEAR(reached.weighted_gap[k],
                    5.0 * reached.dual_diagonal[k],
                    1e-12);
    }
  } // namespace
} // namespace fsci::transfer
