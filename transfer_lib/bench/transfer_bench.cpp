// fsci-transfer-bench: the figures of transfer_lib's solid -> fluid L2
// projection (assembly, intersection cost per pair, apply against the SpMV
// floor) for the rotated tetrahedral cube inside the hexahedral box.
//
//   fsci-transfer-bench --subdivisions M [--threads 1,2] [--repeats 3]
//
// M solid sub-cubes per side (6 M^3 tetrahedra), fluid cells per side chosen
// by matching_fluid_subdivisions (a fluid cell about the size of a solid
// cell's bounding box). Prints one JSON object per thread count
// on stdout; progress goes to stderr.
//
// Definitions of the figures:
//   assembly_s         wall time of L2Projection::nodal_to_cellwise (mesh
//                      validation, broad phase, narrow phase, D^-1 B), best
//                      of at least --repeats runs (more while they take less
//                      than 2 s in total); cpu_per_wall is the process CPU
//                      time of that run over its wall time (below the thread
//                      count: the run shared the cores with other jobs);
//   us_per_pair        narrow-phase wall time (statistics().
//                      intersection_seconds: clipping and integration) of that
//                      best run divided by the number of intersecting pairs;
//   us_per_pair_total  assembly_s divided by the number of intersecting pairs
//                      (us_per_pair_total_cpu: the same with the CPU time of
//                      that run, which on one thread is what the wall time
//                      would be on an idle machine);
//   apply_ns_per_nnz   best time of one y = T x (L2Projection::apply, one
//                      thread) divided by nnz(T);
//   floor_ns_per_nnz   best time of a minimal CSR loop over a matrix with T's
//                      row lengths and nnz, whose column indices run
//                      sequentially through x (ideal locality: values and
//                      indices streamed once, x read in order), divided by
//                      nnz; measured in the same run, interleaved with apply;
//   bandwidth_floor_ns_per_nnz  bytes that SpMV must move per nonzero
//                      divided by the read bandwidth measured by streaming a
//                      buffer of the matrix's size (for reference).
#include "transfer_lib/bench/benchmark_meshes.hpp"
#include "transfer_lib/bench/command_line.hpp"
#include "transfer_lib/bench/json_line.hpp"
#include "transfer_lib/bench/timing.hpp"
#include "transfer_lib/projection/l2_projection.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <memory>
#include <omp.h>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
  using namespace fsci::transfer;
  using bench::Clock;
  using bench::seconds_since;


  struct Settings
  {
    int              solid_subdivisions;
    std::vector<int> thread_counts;
    int              assembly_repeats;
  };

  Settings
  parse_command_line(const int argc, char **argv)
  {
    const bench::CommandLine command_line(
      argc, argv, {"--subdivisions", "--threads", "--repeats"});
    return {command_line.positive("--subdivisions", 16),
            command_line.positive_list("--threads", {1, 2}),
            command_line.positive("--repeats", 3)};
  }


  // The minimal CSR kernel of the floor measurement. Kept out of line so that
  // the compiler cannot fold repeated calls into one.
  __attribute__((noinline)) void
  multiply_csr(const std::vector<std::int64_t> &row_offsets,
               const std::vector<Index>        &columns,
               const std::vector<double>       &values,
               const double                    *x,
               double                          *y)
  {
    const Index n_rows = static_cast<Index>(row_offsets.size()) - 1;
    for (Index row = 0; row < n_rows; ++row)
      {
        double sum = 0.0;
        for (std::int64_t entry = row_offsets[row];
             entry < row_offsets[row + 1];
             ++entry)
          sum += values[entry] * x[columns[entry]];
        y[row] = sum;
      }
  }

  __attribute__((noinline)) double
  sum_of(const std::vector<double> &buffer)
  {
    double sum = 0.0;
    for (const double value : buffer)
      sum += value;
    return sum;
  }


  // Best wall time of `operation` over repeats that last at least
  // `minimum_seconds` in total (and at least `minimum_repeats` calls).
  template <typename Operation>
  double
  best_time(Operation  &&operation,
            const double minimum_seconds,
            const int    minimum_repeats)
  {
    double     best  = std::numeric_limits<double>::max();
    const auto start = Clock::now();
    for (int repeat = 0;
         repeat < minimum_repeats || seconds_since(start) < minimum_seconds;
         ++repeat)
      {
        const auto begin = Clock::now();
        operation();
        best = std::min(best, seconds_since(begin));
      }
    return best;
  }


  struct ApplyFigures
  {
    double apply_ns_per_nnz           = 0.0;
    double floor_ns_per_nnz           = 0.0;
    double read_bandwidth_gb_s        = 0.0;
    double bandwidth_floor_ns_per_nnz = 0.0;
    double bytes_per_nnz              = 0.0;
  };

  // Apply and floor are measured in alternating rounds so that both see the
  // same state of a machine shared with other jobs.
  ApplyFigures
  measure_apply(const L2Projection &projection)
  {
    // The apply figure is a one-thread figure: should apply() ever open an
    // OpenMP region without a thread count of its own, it gets one thread.
    omp_set_num_threads(1);
    const SparseMatrix &transfer = projection.transfer_matrix();
    const double        nnz      = static_cast<double>(transfer.nnz());

    std::vector<double> source(transfer.n_cols);
    for (Index j = 0; j < transfer.n_cols; ++j)
      source[j] = 1.0 + 1e-3 * (j % 1000);
    std::vector<double> target(transfer.n_rows);

    std::vector<Index> sequential_columns(transfer.columns.size());
    for (std::size_t entry = 0; entry < sequential_columns.size(); ++entry)
      sequential_columns[entry] = static_cast<Index>(entry % transfer.n_cols);
    std::vector<double> floor_target(transfer.n_rows);

    // Bytes per nonzero that any CSR product must move at least: value and
    // column index of each entry, plus the row offsets, the result and the
    // source vector spread over the entries.
    ApplyFigures figures;
    figures.bytes_per_nnz =
      sizeof(double) + sizeof(Index) +
      (sizeof(std::int64_t) + sizeof(double)) * transfer.n_rows / nnz +
      sizeof(double) * transfer.n_cols / nnz;
    std::vector<double> stream_buffer(
      static_cast<std::size_t>(figures.bytes_per_nnz * nnz / sizeof(double)),
      1.0);

    double best_apply  = std::numeric_limits<double>::max();
    double best_floor  = std::numeric_limits<double>::max();
    double best_stream = std::numeric_limits<double>::max();
    double checksum    = 0.0;
    for (int round = 0; round < 5; ++round)
      {
        best_apply = std::min(
          best_apply,
          best_time([&] { projection.apply(source.data(), target.data()); },
                    0.1,
                    10));
        best_floor  = std::min(best_floor,
                              best_time(
                                [&] {
                                  multiply_csr(transfer.row_offsets,
                                               sequential_columns,
                                               transfer.values,
                                               source.data(),
                                               floor_target.data());
                                },
                                0.1,
                                10));
        best_stream = std::min(
          best_stream,
          best_time([&] { checksum += sum_of(stream_buffer); }, 0.1, 10));
      }
    if (!std::isfinite(checksum + target[0] + floor_target[0]))
      throw std::runtime_error("non-finite result of the apply benchmark");

    figures.apply_ns_per_nnz = 1e9 * best_apply / nnz;
    figures.floor_ns_per_nnz = 1e9 * best_floor / nnz;
    figures.read_bandwidth_gb_s =
      1e-9 * stream_buffer.size() * sizeof(double) / best_stream;
    figures.bandwidth_floor_ns_per_nnz =
      figures.bytes_per_nnz / figures.read_bandwidth_gb_s;
    return figures;
  }


  void
  run(const Settings &settings)
  {
    const int               m     = settings.solid_subdivisions;
    const FiniteElementMesh solid = bench::make_rotated_solid_cube(m);
    const int               n     = bench::matching_fluid_subdivisions(solid);
    const PolyhedralMesh    fluid = bench::make_fluid_box(n);
    std::cerr << "fsci-transfer-bench: solid " << m << "^3 x 6 tets, fluid "
              << n << "^3 hexes" << std::endl;
    const double solid_volume = std::pow(bench::solid_cube_side, 3);
    const double fluid_cell_to_tet_box =
      (1.0 / n) / bench::mean_cell_box_size(solid);

    double one_thread_assembly     = std::numeric_limits<double>::quiet_NaN();
    double one_thread_intersection = std::numeric_limits<double>::quiet_NaN();
    for (const int threads : settings.thread_counts)
      {
        ProjectionOptions options;
        options.threads = threads;

        // Best of at least `assembly_repeats` runs, and of as many more as
        // fit in two seconds: on a machine shared with other jobs the small
        // cases need more samples to find an undisturbed one.
        double                        best_assembly     = 0.0;
        double                        best_assembly_cpu = 0.0;
        std::unique_ptr<L2Projection> projection;
        AssemblyStatistics            statistics;
        const double load_average = bench::one_minute_load_average();
        const auto   first_start  = Clock::now();
        for (int repeat = 0; repeat < settings.assembly_repeats ||
                             (seconds_since(first_start) < 2.0 && repeat < 20);
             ++repeat)
          {
            std::unique_ptr<L2Projection> candidate;
            const bench::RunTime          run = bench::time_run([&] {
              candidate = std::make_unique<L2Projection>(
                L2Projection::nodal_to_cellwise(solid, fluid, options));
            });
            std::cerr << "  threads " << threads << " assembly run "
                      << repeat + 1 << ": " << run.wall << " s (cpu " << run.cpu
                      << " s)" << std::endl;
            if (!projection || run.wall < best_assembly)
              {
                best_assembly     = run.wall;
                best_assembly_cpu = run.cpu;
                statistics        = candidate->statistics();
                projection        = std::move(candidate);
              }
          }
        if (threads == 1)
          {
            one_thread_assembly     = best_assembly;
            one_thread_intersection = statistics.intersection_seconds;
          }

        const ApplyFigures apply = measure_apply(*projection);
        const double       pairs = static_cast<double>(statistics.pairs);

        bench::JsonLine line;
        line.add("case", "rotated_tet_cube_m" + std::to_string(m))
          .add("dim", 3)
          .add("solid_subdivisions", m)
          .add("fluid_subdivisions", n)
          .add("n_solid", static_cast<std::int64_t>(solid.n_cells()))
          .add("n_solid_nodes", static_cast<std::int64_t>(solid.n_nodes()))
          .add("n_fluid", static_cast<std::int64_t>(fluid.n_cells()))
          .add("fluid_cell_to_tet_box", fluid_cell_to_tet_box)
          .add("threads", threads)
          .add("threads_used", statistics.threads)
          .add("candidates", statistics.candidates)
          .add("pairs", statistics.pairs)
          .add("assembly_s", best_assembly)
          .add("broad_phase_s", statistics.broad_phase_seconds)
          .add("intersection_s", statistics.intersection_seconds)
          .add("library_total_s", statistics.total_seconds)
          .add("us_per_pair", 1e6 * statistics.intersection_seconds / pairs)
          .add("us_per_pair_total", 1e6 * best_assembly / pairs)
          .add("us_per_pair_total_cpu", 1e6 * best_assembly_cpu / pairs)
          .add("speedup_vs_1_thread", one_thread_assembly / best_assembly)
          .add("narrow_phase_speedup_vs_1_thread",
               one_thread_intersection / statistics.intersection_seconds)
          .add("assembly_cpu_s", best_assembly_cpu)
          .add("cpu_per_wall", best_assembly_cpu / best_assembly)
          .add("load_average", load_average)
          .add("nnz", projection->transfer_matrix().nnz())
          .add("apply_ns_per_nnz", apply.apply_ns_per_nnz)
          .add("floor_ns_per_nnz", apply.floor_ns_per_nnz)
          .add("apply_over_floor",
               apply.apply_ns_per_nnz / apply.floor_ns_per_nnz)
          .add("bytes_per_nnz", apply.bytes_per_nnz)
          .add("read_bandwidth_gb_s", apply.read_bandwidth_gb_s)
          .add("bandwidth_floor_ns_per_nnz", apply.bandwidth_floor_ns_per_nnz)
          .add("overlap_relative_defect",
               std::abs(projection->overlap_measure() - solid_volume) /
                 solid_volume)
          .add("uncovered_fluid_cells",
               static_cast<std::int64_t>(projection->uncovered_target_dofs()));
        std::cout << line.str() << std::endl;
      }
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
      std::cerr << "fsci-transfer-bench: " << error.what() << std::endl;
      return 1;
    }
  return 0;
}
