// Flat surfaces: exactness of the mortar operator on non-matching meshes.
//
// The slave surface is the unit interval (2D) or square (3D) at height 0,
// facing down; the master surface lies below it, facing up, and covers the
// slave only for x >= 0.3, so that some slave nodes are fully covered, some
// partly and some not at all.
#include "transfer_lib/mortar/tests/mortar_test_meshes.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <gtest/gtest.h>
#include <ostream>

namespace fsci::transfer
{
  namespace
  {
    using mortar_test::Faces;
    using mortar_test::Point3;

    constexpr double master_x_begin = 0.3;
    constexpr double overlap_area   = 1.0 - master_x_begin;

    struct FlatCase
    {
      int         dim;
      Faces       faces;
      const char *name;
    };

    // For readable test names in ctest.
    void
    PrintTo(const FlatCase &flat, std::ostream *stream)
    {
      *stream << flat.name;
    }

    // z = -height(x, y) is the master surface (y ignored in 2D).
    using Height = std::function<double(double, double)>;

    SurfaceMesh
    slave_surface(const FlatCase &flat, const int n)
    {
      if (flat.dim == 2)
        return mortar_test::curve_surface(
          n,
          [](const double u) { return std::array<double, 2>{u, 0.0}; },
          false,
          0.3,
          "slave");
      // Quadrilateral slaves stay rectangles, so that the dual basis is a
      // polynomial in the plane and every flat identity is exact.
      return mortar_test::patch_surface(
        n,
        n + 1,
        flat.faces,
        [](const double u, const double v) { return Point3{u, v, 0.0}; },
        true,
        0.3,
        flat.faces == Faces::quadrilaterals,
        "slave");
    }

    SurfaceMesh
    master_surface(const FlatCase &flat, const int n, const Height &height)
    {
      if (flat.dim == 2)
        return mortar_test::curve_surface(
          n,
          [&](const double u)
            {
              const double x = master_x_begin + 1.2 * u;
              return std::array<double, 2>{x, -height(x, 0.0)};
            },
          true,
          0.35,
          "master");
      return mortar_test::patch_surface(
        n,
        n - 1,
        flat.faces,
        [&](const double u, const double v)
          {
            const double x = master_x_begin + 1.2 * u;
            const double y = -0.2 + 1.4 * v;
            return Point3{x, y, -height(x, y)};
          },
        false,
        0.3,
        false,
        "master");
    }

    bool
    fully_covered(const MortarOperator &mortar, const Index node)
    {
      return mortar.covered_fraction[node] >= 1.0 - 1e-12;
    }

    void
    check_parallel_planes(const FlatCase &flat, const double gap)
    {
      SCOPED_TRACE("gap " + std::to_string(gap));
      const SurfaceMesh slave = slave_surface(flat, 7);
      const SurfaceMesh master =
        master_surface(flat, 9, [&](double, double) { return gap; });
      const MortarOperator mortar = assemble_mortar_operator(slave, master);
      ASSERT_TRUE(mortar.warnings.empty());

      double sum_of_diagonal = 0.0;
      for (const double d : mortar.dual_diagonal)
        sum_of_diagonal += d;
      EXPECT_NEAR(sum_of_diagonal, 1.0, 1e-12);
      EXPECT_NEAR(mortar.slave_area, 1.0, 1e-12);
      EXPECT_NEAR(mortar_test::total(mortar.mortar_matrix),
                  overlap_area,
                  1e-12);
      EXPECT_NEAR(mortar.overlap_area, overlap_area, 1e-12);

      int n_full = 0, n_partial = 0, n_uncovered = 0;
      for (Index k = 0; k < mortar.n_slave_nodes; ++k)
        {
          const double d = mortar.dual_diagonal[k];
          if (fully_covered(mortar, k))
            {
              ++n_full;
              EXPECT_NEAR(mortar_test::row_sum(mortar.mortar_matrix, k),
                          d,
                          1e-12)
                << "node " << k;
              EXPECT_NEAR(mortar_test::row_sum(mortar.transfer_matrix, k),
                          1.0,
                          1e-12)
                << "node " << k;
              EXPECT_NEAR(mortar.weighted_gap[k], gap * d, 1e-12)
                << "node " << k;
            }
          else if (mortar.covered_fraction[k] > 0.0)
            ++n_partial;
          else
            {
              ++n_uncovered;
              EXPECT_EQ(mortar.mortar_matrix.row_offsets[k + 1],
                        mortar.mortar_matrix.row_offsets[k]);
              EXPECT_EQ(mortar.weighted_gap[k], 0.0);
            }
          // The slave plane faces down.
          EXPECT_NEAR(mortar.normals[k * flat.dim + flat.dim - 1], -1.0, 1e-14);
        }
      EXPECT_GT(n_full, 0);
      EXPECT_GT(n_partial, 0);
      EXPECT_GT(n_uncovered, 0);
      EXPECT_EQ(static_cast<int>(mortar.candidate_nodes.size()),
                n_full + n_partial);
    }


    class MortarFlat : public ::testing::TestWithParam<FlatCase>
    {
    };

    // An open gap (master below) and a penetration (master 0.03 above the
    // slave plane): the weighted gap has the sign of the distance.
    TEST_P(MortarFlat, ParallelPlanes)
    {
      for (const double gap : {0.05, -0.03})
        check_parallel_planes(GetParam(), gap);
    }

    // A rigid motion of both surfaces changes nothing but the normals.
    TEST_P(MortarFlat, InvariantUnderRigidMotion)
    {
      const FlatCase   &flat   = GetParam();
      const SurfaceMesh slave  = slave_surface(flat, 6);
      const SurfaceMesh master = master_surface(
        flat, 7, [](double x, double y) { return 0.1 + 0.05 * x - 0.03 * y; });
      // Rotation by 0.7 rad about the axis (1, 2, 2) / 3 (2D: about e_z)
      // and a translation.
      const double angle = 0.7, c = std::cos(angle), s = std::sin(angle);
      const Point3 axis = flat.dim == 3 ? Point3{1.0 / 3, 2.0 / 3, 2.0 / 3} :
                                          Point3{0.0, 0.0, 1.0};
      double       rotation[3][3];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          {
            const double cross_term =
              (i == j ? 0.0 :
                        ((3 + j - i) % 3 == 1 ? -1.0 : 1.0) * axis[3 - i - j]);
            rotation[i][j] = (i == j ? c : 0.0) +
                             (1.0 - c) * axis[i] * axis[j] + s * cross_term;
          }
      auto move = [&](SurfaceMesh surface)
        {
          for (Index node = 0; node < surface.n_nodes(); ++node)
            {
              const Point3 x = mortar_test::node_point(surface, node);
              for (int i = 0; i < flat.dim; ++i)
                {
                  double rotated = 0.4 * (i + 1);
                  for (int j = 0; j < 3; ++j)
                    rotated += rotation[i][j] * x[j];
                  surface.points[node * flat.dim + i] = rotated;
                }
            }
          return surface;
        };
      const MortarOperator reference = assemble_mortar_operator(slave, master);
      const MortarOperator moved =
        assemble_mortar_operator(move(slave), move(master));
      ASSERT_EQ(reference.mortar_matrix.columns, moved.mortar_matrix.columns);
      for (std::int64_t i = 0; i < reference.mortar_matrix.nnz(); ++i)
        EXPECT_NEAR(reference.mortar_matrix.values[i],
                    moved.mortar_matrix.values[i],
                    1e-13);
      for (Index k = 0; k < reference.n_slave_nodes; ++k)
        {
          EXPECT_NEAR(reference.dual_diagonal[k],
                      moved.dual_diagonal[k],
                      1e-13);
          EXPECT_NEAR(reference.weighted_gap[k], moved.weighted_gap[k], 1e-13);
          // The normal -e_z turns with the surfaces.
          for (int i = 0; i < flat.dim; ++i)
            EXPECT_NEAR(moved.normals[k * flat.dim + i],
                        -rotation[i][flat.dim - 1],
                        1e-13);
        }
    }
    TEST_P(MortarFlat, TiltedMasterAffineGapAndLinearTransfer)
    {
      const FlatCase &flat = GetParam();
      // Affine gap g(x, y) = 0.1 + 0.05 x - 0.03 y: the master plane lies at
      // z = -g below the slave (the slave normal is -e_z).
      const Height height = [](const double x, const double y)
        { return 0.1 + 0.05 * x - 0.03 * y; };
      const SurfaceMesh    slave  = slave_surface(flat, 6);
      const SurfaceMesh    master = master_surface(flat, 8, height);
      const MortarOperator mortar = assemble_mortar_operator(slave, master);

      // An affine displacement field on the master (dim interleaved
      // components), interpolated at its nodes; T moves it to the slave.
      auto displacement = [&](const Point3 &x, const int component)
        {
          return 1.0 + component + (2.0 - component) * x[0] - 3.0 * x[1] +
                 (0.5 + component) * x[2];
        };
      const int           dim = flat.dim;
      std::vector<double> master_values(master.n_nodes() * dim);
      for (Index j = 0; j < master.n_nodes(); ++j)
        for (int c = 0; c < dim; ++c)
          master_values[j * dim + c] =
            displacement(mortar_test::node_point(master, j), c);
      std::vector<double> slave_values(slave.n_nodes() * dim);
      mortar.transfer_matrix.multiply(master_values.data(),
                                      slave_values.data(),
                                      dim);

      // Nodal forces on the fully covered slave nodes go to the master with
      // T^T and keep their total.
      std::vector<double> slave_forces(slave.n_nodes() * dim, 0.0);
      std::vector<double> total_force(dim, 0.0);

      int n_checked = 0;
      for (Index k = 0; k < mortar.n_slave_nodes; ++k)
        {
          if (!fully_covered(mortar, k))
            continue;
          ++n_checked;
          const Point3 x = mortar_test::node_point(slave, k);
          const double y = dim == 3 ? x[1] : 0.0;
          const double g = height(x[0], y);
          EXPECT_NEAR(mortar.weighted_gap[k],
                      g * mortar.dual_diagonal[k],
                      1e-12)
            << "node " << k;
          // The master point of slave node k lies at distance g along -e_z.
          Point3 on_master = x;
          on_master[dim - 1] -= g;
          for (int c = 0; c < dim; ++c)
            {
              EXPECT_NEAR(slave_values[k * dim + c],
                          displacement(on_master, c),
                          1e-12)
                << "node " << k << " component " << c;
              slave_forces[k * dim + c] = std::sin(3.0 * k + c);
              total_force[c] += slave_forces[k * dim + c];
            }
        }
      EXPECT_GT(n_checked, 0);

      std::vector<double> master_forces(master.n_nodes() * dim);
      mortar.transfer_matrix.multiply_transpose(slave_forces.data(),
                                                master_forces.data(),
                                                dim);
      for (int c = 0; c < dim; ++c)
        {
          double total_on_master = 0.0;
          for (Index j = 0; j < master.n_nodes(); ++j)
            total_on_master += master_forces[j * dim + c];
          EXPECT_NEAR(total_on_master, total_force[c], 1e-12)
            << "component " << c;
        }
    }

    TEST_P(MortarFlat, CoveredPartDualBasisReproducesConstantsEverywhere)
    {
      const FlatCase   &flat  = GetParam();
      const SurfaceMesh slave = slave_surface(flat, 7);
      const SurfaceMesh master =
        master_surface(flat, 9, [](double, double) { return 0.02; });
      MortarOptions options;
      options.dual_basis_domain = DualBasisDomain::covered_part;
      const MortarOperator mortar =
        assemble_mortar_operator(slave, master, options);

      double sum_of_diagonal = 0.0;
      for (const double d : mortar.dual_diagonal)
        sum_of_diagonal += d;
      EXPECT_NEAR(sum_of_diagonal, overlap_area, 1e-12);
      ASSERT_FALSE(mortar.candidate_nodes.empty());
      for (const Index k : mortar.candidate_nodes)
        {
          EXPECT_NEAR(mortar_test::row_sum(mortar.mortar_matrix, k),
                      mortar.dual_diagonal[k],
                      1e-12)
            << "node " << k;
          EXPECT_NEAR(mortar.weighted_gap[k],
                      0.02 * mortar.dual_diagonal[k],
                      1e-12);
        }
    }

    TEST_P(MortarFlat, SameResultOnOneAndTwoThreads)
    {
      const FlatCase   &flat  = GetParam();
      const SurfaceMesh slave = slave_surface(flat, 12);
      const SurfaceMesh master =
        master_surface(flat,
                       15,
                       [](double x, double) { return 0.1 + 0.2 * x; });
      MortarOptions serial_options;
      serial_options.threads = 1;
      MortarOptions parallel_options;
      parallel_options.threads = 2;
      const MortarOperator serial =
        assemble_mortar_operator(slave, master, serial_options);
      const MortarOperator parallel =
        assemble_mortar_operator(slave, master, parallel_options);
      ASSERT_EQ(serial.mortar_matrix.nnz(), parallel.mortar_matrix.nnz());
      EXPECT_EQ(serial.mortar_matrix.columns, parallel.mortar_matrix.columns);
      for (std::int64_t i = 0; i < serial.mortar_matrix.nnz(); ++i)
        EXPECT_NEAR(serial.mortar_matrix.values[i],
                    parallel.mortar_matrix.values[i],
                    1e-15);
      for (Index k = 0; k < serial.n_slave_nodes; ++k)
        {
          EXPECT_NEAR(serial.dual_diagonal[k],
                      parallel.dual_diagonal[k],
                      1e-15);
          EXPECT_NEAR(serial.weighted_gap[k], parallel.weighted_gap[k], 1e-15);
        }
      EXPECT_EQ(serial.statistics.pairs, parallel.statistics.pairs);
    }

    INSTANTIATE_TEST_SUITE_P(
      Surfaces,
      MortarFlat,
      ::testing::Values(FlatCase{2, Faces::triangles, "segments"},
                        FlatCase{3, Faces::triangles, "triangles"},
                        FlatCase{3, Faces::quadrilaterals, "quadrilaterals"}),
      [](const auto &info) { return std::string(info.param.name); });

    // Matching meshes: the slave and the master are the same distorted
    // mesh, so M_kj = ∫ psi_k phi_j = δ_kj D_kk is the biorthogonality
    // itself, integrated by the segment-based quadrature.
    TEST(MortarMatching, DistortedTrianglesGiveDiagonalMortarMatrix)
    {
      for (const DualBasisDomain domain :
           {DualBasisDomain::whole_cell, DualBasisDomain::covered_part})
        for (const Faces faces : {Faces::triangles, Faces::quadrilaterals})
          {
            // Quadrilaterals are not affine, so the dual basis is a
            // polynomial only in their reference coordinates: the
            // segment-based quadrature integrates it exactly only in
            // covered_part mode, where D and psi come from the same points.
            if (faces == Faces::quadrilaterals &&
                domain == DualBasisDomain::whole_cell)
              continue;
            // A tilted plane, and its copy shifted by `offset` along the
            // plane's unit normal (t_u x t_v = (-0.2, 0.16, 1)).
            auto plane = [](const double offset)
              {
                return [offset](const double u, const double v)
                  {
                    const double scale =
                      offset / std::sqrt(0.04 + 0.0256 + 1.0);
                    return Point3{u + 0.3 * v - 0.2 * scale,
                                  v + 0.16 * scale,
                                  0.2 * u - 0.1 * v + scale};
                  };
              };
            const SurfaceMesh slave = mortar_test::patch_surface(
              5, 4, faces, plane(0.0), true, 0.3, false, "slave");
            const SurfaceMesh master = mortar_test::patch_surface(
              5, 4, faces, plane(-0.05), false, 0.3, false, "master");
            MortarOptions options;
            options.dual_basis_domain = domain;
            const MortarOperator mortar =
              assemble_mortar_operator(slave, master, options);
            const SparseMatrix &m = mortar.mortar_matrix;
            for (Index k = 0; k < m.n_rows; ++k)
              for (std::int64_t i = m.row_offsets[k]; i < m.row_offsets[k + 1];
                   ++i)
                EXPECT_NEAR(m.values[i],
                            m.columns[i] == k ? mortar.dual_diagonal[k] : 0.0,
                            1e-12)
                  << "row " << k << " column " << m.columns[i];
            EXPECT_EQ(static_cast<Index>(mortar.candidate_nodes.size()),
                      slave.n_nodes());
          }
    }
    // Master edges exactly on slave nodes and edges: the overlap is exact,
    // cells that only touch along an edge produce no sliver, and a sliver
    // overlap of 1e-13 neither makes a candidate nor a non-finite T entry
    // in covered_part mode.
    TEST(MortarAligned, TouchingEdgesAndSlivers)
    {
      for (const int dim : {2, 3})
        for (const double shift : {0.0, -1e-13})
          for (const DualBasisDomain domain :
               {DualBasisDomain::whole_cell, DualBasisDomain::covered_part})
            {
              SCOPED_TRACE(std::to_string(dim) + "D, master from x = 0.5 + " +
                           std::to_string(shift));
              const double begin = 0.5 + shift;
              SurfaceMesh  slave, master;
              if (dim == 2)
                {
                  slave = mortar_test::curve_surface(
                    4,
                    [](const double u)
                      { return std::array<double, 2>{u, 0.0}; },
                    false,
                    0.0,
                    "slave");
                  master = mortar_test::curve_surface(
                    3,
                    [&](const double u)
                      { return std::array<double, 2>{begin + u, -0.1}; },
                    true,
                    0.0,
                    "master");
                }
              else
                {
                  slave = mortar_test::patch_surface(
                    4,
                    4,
                    Faces::triangles,
                    [](const double u, const double v)
                      { return Point3{u, v, 0.0}; },
                    true,
                    0.0,
                    true,
                    "slave");
                  master = mortar_test::patch_surface(
                    3,
                    4,
                    Faces::quadrilaterals,
                    [&](const double u, const double v)
                      { return Point3{begin + u, v, -0.1}; },
                    false,
                    0.0,
                    true,
                    "master");
                }
              MortarOptions options;
              options.dual_basis_domain = domain;
              const MortarOperator mortar =
                assemble_mortar_operator(slave, master, options);
              EXPECT_NEAR(mortar.overlap_area, 0.5 - shift, 1e-12);
              EXPECT_NEAR(mortar_test::total(mortar.mortar_matrix),
                          0.5 - shift,
                          1e-12);
              for (const double value : mortar.transfer_matrix.values)
                EXPECT_TRUE(std::isfinite(value));
              for (Index k = 0; k < slave.n_nodes(); ++k)
                {
                  const double x = slave.points[k * dim];
                  const bool   candidate =
                    std::binary_search(mortar.candidate_nodes.begin(),
                                       mortar.candidate_nodes.end(),
                                       k);
                  // Nodes left of x = 0.25 see nothing; at x = 0.25 the
                  // support touches the master along an edge (shift 0) or
                  // overlaps it by a sliver (below the threshold).
                  if (x <= 0.25 + 1e-14)
                    {
                      EXPECT_FALSE(candidate) << "node " << k;
                      EXPECT_LE(mortar.covered_fraction[k], 1e-12);
                      if (shift == 0.0)
                        {
                          EXPECT_EQ(mortar.covered_fraction[k], 0.0);
                        }
                    }
                  else
                    {
                      EXPECT_TRUE(candidate) << "node " << k;
                    }
                  if (x >= 0.75 - 1e-14)
                    {
                      EXPECT_NEAR(mortar.covered_fraction[k], 1.0, 1e-12);
                    }
                  if (candidate && (x >= 0.75 - 1e-14 ||
                                    domain == DualBasisDomain::covered_part))
                    {
                      EXPECT_NEAR(mortar_test::row_sum(mortar.transfer_matrix,
                                                       k),
                                  1.0,
                                  1e-12)
                        << "node " << k;
                    }
                }
            }
    }
  } // namespace
} // namespace fsci::transfer
