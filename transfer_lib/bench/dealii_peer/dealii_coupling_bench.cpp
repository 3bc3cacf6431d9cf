// fsci-dealii-coupling-bench: the peer figure of the transfer benchmark.
//
//   fsci-dealii-coupling-bench --subdivisions M [--repeats 3]
//
// deal.II 9.4's NonMatching::create_coupling_mass_matrix couples the same
// rotated tetrahedral cube (the very mesh of fsci-transfer-bench: same nodes,
// same cells) to the same fluid box, on one thread:
//   space    = FE_DGQ(0) on GridGenerator::subdivided_hyper_cube(n, 0, 1),
//   immersed = FE_SimplexP(1) with MappingFE on the tetrahedra; the rule
//              "QGauss(q)" is QGaussSimplex<3>(q), q = 2, 3.
// deal.II 9.4 places the quadrature points of the immersed cells in the space
// mesh (GridTools::compute_point_locations), so simplices work as immersed
// cells and no hexahedral stand-in is needed.
//
// Timings (the run of least wall time of --repeats; its CPU time as *_cpu_s):
//   dealii_sparsity_qQ_s  create_coupling_sparsity_pattern into a
//                         DynamicSparsityPattern, and its copy into the
//                         SparsityPattern that the matrix needs;
//   dealii_qQ_s           create_coupling_mass_matrix alone, into that
//                         pattern. Both overloads used build their own
//                         GridTools::Cache (point-location tree), as
//                         transfer_lib's assembly builds its own broad phase.
// Comparison with the exact operator B of transfer_lib on the same meshes:
//   dealii_missed_nnz_qQ  (fluid cell, solid node) pairs with a nonzero exact
//                         entry (above 1e-12 of a fluid cell's volume) that
//                         the quadrature coupling leaves out;
//   dealii_qQ_relative_error  ||M_dealii - B||_F / ||B||_F.
// Prints one JSON object on stdout; progress goes to stderr.
#include "transfer_lib/bench/benchmark_meshes.hpp"
#include "transfer_lib/bench/command_line.hpp"
#include "transfer_lib/bench/json_line.hpp"
#include "transfer_lib/bench/timing.hpp"
#include "transfer_lib/projection/l2_projection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deal.II/base/multithread_info.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_dgq.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/mapping_fe.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/non_matching/coupling.h>
#include <iostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace
{
  using namespace dealii;
  namespace transfer = fsci::transfer;


  struct Settings
  {
    int solid_subdivisions;
    int repeats;
  };

  Settings
  parse_command_line(const int argc, char **argv)
  {
    const transfer::bench::CommandLine command_line(
      argc, argv, {"--subdivisions", "--repeats"});
    return {command_line.positive("--subdivisions", 16),
            command_line.positive("--repeats", 3)};
  }


  // The solid mesh of the benchmark as a deal.II triangulation with the same
  // vertex numbering (both use gmsh's positive tetrahedron orientation).
  void
  fill_triangulation(const transfer::FiniteElementMesh &mesh,
                     Triangulation<3>                  &triangulation)
  {
    std::vector<Point<3>> vertices(mesh.n_nodes());
    for (transfer::Index node = 0; node < mesh.n_nodes(); ++node)
      vertices[node] = Point<3>(mesh.points[3 * node],
                                mesh.points[3 * node + 1],
                                mesh.points[3 * node + 2]);
    std::vector<CellData<3>> cells;
    cells.reserve(mesh.n_cells());
    for (transfer::Index cell = 0; cell < mesh.n_cells(); ++cell)
      {
        CellData<3> data(4);
        for (unsigned int v = 0; v < 4; ++v)
          data.vertices[v] = mesh.cell_nodes[mesh.cell_offsets[cell] + v];
        cells.push_back(data);
      }
    triangulation.create_triangulation(vertices, cells, SubCellData());
  }


  // A matrix entry keyed by (fluid cell of the benchmark mesh, solid node).
  using KeyedEntries = std::vector<std::pair<std::int64_t, double>>;

  KeyedEntries
  keyed_entries(const SparseMatrix<double>      &matrix,
                const std::vector<std::int64_t> &fluid_cell_of_space_dof,
                const std::vector<std::int64_t> &node_of_immersed_dof,
                const std::int64_t               n_nodes)
  {
    KeyedEntries entries;
    for (const auto &entry : matrix)
      if (entry.value() != 0.0)
        entries.emplace_back(fluid_cell_of_space_dof[entry.row()] * n_nodes +
                               node_of_immersed_dof[entry.column()],
                             entry.value());
    std::sort(entries.begin(), entries.end());
    return entries;
  }

  KeyedEntries
  keyed_entries(const transfer::SparseMatrix &matrix)
  {
    KeyedEntries entries;
    for (transfer::Index row = 0; row < matrix.n_rows; ++row)
      for (std::int64_t entry = matrix.row_offsets[row];
           entry < matrix.row_offsets[row + 1];
           ++entry)
        entries.emplace_back(static_cast<std::int64_t>(row) * matrix.n_cols +
                               matrix.columns[entry],
                             matrix.values[entry]);
    std::sort(entries.begin(), entries.end());
    return entries;
  }

  struct PatternComparison
  {
    std::int64_t exact_nnz  = 0; // entries of B above the threshold
    std::int64_t missed_nnz = 0; // of those, absent from the approximation
    // Entries of the approximation where B has none: a quadrature point in a
    // cell that the solid does not overlap. Zero unless something is wrong.
    std::int64_t extra_nnz      = 0;
    double       relative_error = 0.0;
  };

  PatternComparison
  compare(const KeyedEntries &exact,
          const KeyedEntries &approximate,
          const double        threshold)
  {
    PatternComparison comparison;
    double            error_squared = 0.0;
    double            exact_squared = 0.0;
    auto              other         = approximate.begin();
    for (const auto &[key, value] : exact)
      {
        while (other != approximate.end() && other->first < key)
          {
            error_squared += other->second * other->second;
            ++comparison.extra_nnz;
            ++other;
          }
        const bool present = other != approximate.end() && other->first == key;
        const double approximate_value = present ? other->second : 0.0;
        if (present)
          ++other;
        error_squared +=
          (value - approximate_value) * (value - approximate_value);
        exact_squared += value * value;
        if (value > threshold)
          {
            ++comparison.exact_nnz;
            if (!present)
              ++comparison.missed_nnz;
          }
      }
    for (; other != approximate.end(); ++other)
      {
        error_squared += other->second * other->second;
        ++comparison.extra_nnz;
      }
    comparison.relative_error = std::sqrt(error_squared / exact_squared);
    return comparison;
  }


  // The run of least wall time among `repeats`; `prepare` runs untimed
  // before each.
  template <typename Prepare, typename Operation>
  transfer::bench::RunTime
  best_of(const int repeats, Prepare &&prepare, Operation &&operation)
  {
    transfer::bench::RunTime best;
    for (int repeat = 0; repeat < repeats; ++repeat)
      {
        prepare();
        const transfer::bench::RunTime run =
          transfer::bench::time_run(operation);
        if (run.wall < best.wall)
          best = run;
      }
    return best;
  }


  void
  run(const Settings &settings)
  {
    // The comparison is single-threaded on both sides.
    MultithreadInfo::set_thread_limit(1);

    const int                         m = settings.solid_subdivisions;
    const transfer::FiniteElementMesh solid =
      transfer::bench::make_rotated_solid_cube(m);
    const int n = transfer::bench::matching_fluid_subdivisions(solid);
    const transfer::PolyhedralMesh fluid = transfer::bench::make_fluid_box(n);
    std::cerr << "fsci-dealii-coupling-bench: solid " << m
              << "^3 x 6 tets, fluid " << n << "^3 hexes" << std::endl;

    Triangulation<3> space_triangulation;
    GridGenerator::subdivided_hyper_cube(space_triangulation, n, 0.0, 1.0);
    Triangulation<3> immersed_triangulation;
    fill_triangulation(solid, immersed_triangulation);

    const FE_DGQ<3>      space_fe(0);
    const FE_SimplexP<3> immersed_fe(1);
    const MappingFE<3>   immersed_mapping(immersed_fe);
    DoFHandler<3>        space_dh(space_triangulation);
    DoFHandler<3>        immersed_dh(immersed_triangulation);
    space_dh.distribute_dofs(space_fe);
    immersed_dh.distribute_dofs(immersed_fe);

    // deal.II's numbering of both spaces translated to the benchmark meshes'.
    std::vector<std::int64_t> fluid_cell_of_space_dof(space_dh.n_dofs());
    std::vector<types::global_dof_index> dof_indices(1);
    for (const auto &cell : space_dh.active_cell_iterators())
      {
        cell->get_dof_indices(dof_indices);
        std::array<std::int64_t, 3> ijk{};
        for (int d = 0; d < 3; ++d)
          ijk[d] =
            std::clamp<std::int64_t>(static_cast<std::int64_t>(
                                       std::floor(cell->center()[d] * n)),
                                     0,
                                     n - 1);
        fluid_cell_of_space_dof[dof_indices[0]] =
          ijk[0] + n * (ijk[1] + n * ijk[2]);
      }
    std::vector<std::int64_t> node_of_immersed_dof(immersed_dh.n_dofs());
    for (const auto &cell : immersed_dh.active_cell_iterators())
      for (const unsigned int v : cell->vertex_indices())
        node_of_immersed_dof[cell->vertex_dof_index(v, 0)] =
          cell->vertex_index(v);

    std::cerr << "  exact operator (transfer_lib)" << std::endl;
    transfer::ProjectionOptions options;
    options.threads          = 2;
    const KeyedEntries exact = keyed_entries(
      transfer::L2Projection::nodal_to_cellwise(solid, fluid, options)
        .coupling_matrix());
    const double threshold = 1e-12 / (static_cast<double>(n) * n * n);

    transfer::bench::JsonLine line;
    line.add("case", "rotated_tet_cube_m" + std::to_string(m))
      .add("dealii_solid_mesh",
           "same tetrahedra: FE_SimplexP<3>(1), MappingFE, QGaussSimplex<3>")
      .add("dealii_space", "FE_DGQ<3>(0) on subdivided_hyper_cube")
      .add("dealii_threads", 1)
      .add("dealii_load_average", transfer::bench::one_minute_load_average())
      .add("dealii_n_solid",
           static_cast<std::int64_t>(immersed_triangulation.n_active_cells()))
      .add("dealii_n_fluid",
           static_cast<std::int64_t>(space_triangulation.n_active_cells()));

    for (const unsigned int degree : {2u, 3u})
      {
        const QGaussSimplex<3> quadrature(degree);
        const std::string      q = "q" + std::to_string(degree);

        SparsityPattern                sparsity;
        const transfer::bench::RunTime sparsity_time = best_of(
          settings.repeats,
          [] {},
          [&] {
            DynamicSparsityPattern dynamic_sparsity(space_dh.n_dofs(),
                                                    immersed_dh.n_dofs());
            NonMatching::create_coupling_sparsity_pattern(
              space_dh,
              immersed_dh,
              quadrature,
              dynamic_sparsity,
              AffineConstraints<double>(),
              ComponentMask(),
              ComponentMask(),
              StaticMappingQ1<3>::mapping,
              immersed_mapping);
            sparsity.copy_from(dynamic_sparsity);
          });
        std::cerr << "  QGaussSimplex(" << degree << ") sparsity "
                  << sparsity_time.wall << " s (cpu " << sparsity_time.cpu
                  << " s)" << std::endl;

        SparseMatrix<double>           coupling(sparsity);
        const transfer::bench::RunTime matrix_time = best_of(
          settings.repeats,
          // The function adds into the matrix; each repeat starts empty.
          [&] { coupling = 0.0; },
          [&] {
            NonMatching::create_coupling_mass_matrix(
              space_dh,
              immersed_dh,
              quadrature,
              coupling,
              AffineConstraints<double>(),
              ComponentMask(),
              ComponentMask(),
              StaticMappingQ1<3>::mapping,
              immersed_mapping);
          });
        std::cerr << "  QGaussSimplex(" << degree << ") coupling matrix "
                  << matrix_time.wall << " s (cpu " << matrix_time.cpu << " s)"
                  << std::endl;

        const PatternComparison comparison =
          compare(exact,
                  keyed_entries(coupling,
                                fluid_cell_of_space_dof,
                                node_of_immersed_dof,
                                solid.n_nodes()),
                  threshold);
        if (degree == 2)
          line.add("exact_nnz", comparison.exact_nnz);
        line
          .add("dealii_" + q + "_points",
               static_cast<std::int64_t>(quadrature.size()))
          .add("dealii_sparsity_" + q + "_s", sparsity_time.wall)
          .add("dealii_sparsity_" + q + "_cpu_s", sparsity_time.cpu)
          .add("dealii_" + q + "_s", matrix_time.wall)
          .add("dealii_" + q + "_cpu_s", matrix_time.cpu)
          .add("dealii_nnz_" + q,
               static_cast<std::int64_t>(sparsity.n_nonzero_elements()))
          .add("dealii_missed_nnz_" + q, comparison.missed_nnz)
          .add("dealii_extra_nnz_" + q, comparison.extra_nnz)
          .add("dealii_" + q + "_relative_error", comparison.relative_error);
      }
    std::cout << line.str() << std::endl;
  }
} // namespace


int
main(int argc, char **argv)
{
  try
    {
      run(parse_command_line(argc, argv));
    }
  catch (const std::exception &error)
    {
      std::cerr << "fsci-dealii-coupling-bench: " << error.what() << std::endl;
      return 1;
    }
  return 0;
}
