#include "transfer_lib/broadphase/broad_phase.hpp"

#include <CGAL/Box_intersection_d/Box_with_handle_d.h>
#include <CGAL/box_intersection_d.h>
#include <algorithm>
#include <array>
#include <exception>
#include <limits>
#include <numeric>

namespace fsci::transfer
{
  namespace
  {
    // Moves every side of box `b` out by `relative` times its largest extent.
    void
    enlarge(BoxSet &boxes, Index b, double relative)
    {
      const int dim    = boxes.dim;
      double    extent = 0.0;
      for (int d = 0; d < dim; ++d)
        extent =
          std::max(extent, boxes.upper[b * dim + d] - boxes.lower[b * dim + d]);
      for (int d = 0; d < dim; ++d)
        {
          boxes.lower[b * dim + d] -= relative * extent;
          boxes.upper[b * dim + d] += relative * extent;
        }
    }

    void
    start_box(BoxSet &boxes, Index b)
    {
      for (int d = 0; d < boxes.dim; ++d)
        {
          boxes.lower[b * boxes.dim + d] = std::numeric_limits<double>::max();
          boxes.upper[b * boxes.dim + d] = -std::numeric_limits<double>::max();
        }
    }

    void
    include_point(BoxSet &boxes, Index b, const double *point)
    {
      for (int d = 0; d < boxes.dim; ++d)
        {
          boxes.lower[b * boxes.dim + d] =
            std::min(boxes.lower[b * boxes.dim + d], point[d]);
          boxes.upper[b * boxes.dim + d] =
            std::max(boxes.upper[b * boxes.dim + d], point[d]);
        }
    }

    // The handle of a CGAL box points into an array of the box numbers, one
    // array per set, so that ids are stable while CGAL reorders the boxes
    // and never equal between the two sets.
    template <int dim>
    using CgalBox = CGAL::Box_intersection_d::Box_with_handle_d<
      double,
      dim,
      const Index *,
      CGAL::Box_intersection_d::ID_FROM_HANDLE>;

    template <int dim>
    CgalBox<dim>
    make_box(const BoxSet &boxes, const Index *number)
    {
      double lower[dim];
      double upper[dim];
      for (int d = 0; d < dim; ++d)
        {
          lower[d] = boxes.lower[*number * dim + d];
          upper[d] = boxes.upper[*number * dim + d];
        }
      return CgalBox<dim>(lower, upper, number);
    }

    template <int dim>
    std::vector<CandidatePair>
    search(const BoxSet &targets, const BoxSet &sources, int threads)
    {
      std::vector<Index> target_numbers(targets.size());
      std::vector<Index> source_numbers(sources.size());
      std::iota(target_numbers.begin(), target_numbers.end(), 0);
      std::iota(source_numbers.begin(), source_numbers.end(), 0);

      const int                               n_chunks = std::max(1, threads);
      std::vector<std::vector<CandidatePair>> found(n_chunks);

      // An exception must not leave the parallel region (bad_alloc on a huge
      // search): the first chunk's is rethrown after the loop.
      std::vector<std::exception_ptr> failures(n_chunks);

#pragma omp parallel for num_threads(threads) schedule(static, 1)
      for (int chunk = 0; chunk < n_chunks; ++chunk)
        try
          {
            const Index begin = static_cast<Index>(
              static_cast<std::int64_t>(targets.size()) * chunk / n_chunks);
            const Index end =
              static_cast<Index>(static_cast<std::int64_t>(targets.size()) *
                                 (chunk + 1) / n_chunks);
            if (begin == end)
              continue;
            std::array<double, dim> hull_lower, hull_upper;
            hull_lower.fill(std::numeric_limits<double>::max());
            hull_upper.fill(-std::numeric_limits<double>::max());
            std::vector<CgalBox<dim>> target_boxes;
            target_boxes.reserve(end - begin);
            for (Index t = begin; t < end; ++t)
              {
                target_boxes.push_back(
                  make_box<dim>(targets, &target_numbers[t]));
                for (int d = 0; d < dim; ++d)
                  {
                    hull_lower[d] =
                      std::min(hull_lower[d], targets.lower[t * dim + d]);
                    hull_upper[d] =
                      std::max(hull_upper[d], targets.upper[t * dim + d]);
                  }
              }
            std::vector<CgalBox<dim>> source_boxes;
            for (Index s = 0; s < sources.size(); ++s)
              {
                bool meets_hull = true;
                for (int d = 0; d < dim; ++d)
                  meets_hull = meets_hull &&
                               sources.lower[s * dim + d] <= hull_upper[d] &&
                               sources.upper[s * dim + d] >= hull_lower[d];
                if (meets_hull)
                  source_boxes.push_back(
                    make_box<dim>(sources, &source_numbers[s]));
              }
            std::vector<CandidatePair> unordered;
            CGAL::box_intersection_d(
              target_boxes.begin(),
              target_boxes.end(),
              source_boxes.begin(),
              source_boxes.end(),
              [&](const CgalBox<dim> &target, const CgalBox<dim> &source) {
                unordered.push_back({*target.handle(), *source.handle()});
              });
            // Counting sort by target (the chunk's targets are a contiguous
            // range), then the few sources of each target in order.
            std::vector<std::size_t> first(end - begin + 1, 0);
            for (const auto &pair : unordered)
              ++first[pair.target - begin + 1];
            std::partial_sum(first.begin(), first.end(), first.begin());
            auto &pairs = found[chunk];
            pairs.resize(unordered.size());
            std::vector<std::size_t> next(first.begin(), first.end() - 1);
            for (const auto &pair : unordered)
              pairs[next[pair.target - begin]++] = pair;
            for (Index t = begin; t < end; ++t)
              std::sort(pairs.begin() + first[t - begin],
                        pairs.begin() + first[t - begin + 1],
                        [](const CandidatePair &a, const CandidatePair &b) {
                          return a.source < b.source;
                        });
          }
        catch (...)
          {
            failures[chunk] = std::current_exception();
          }
      for (const auto &failure : failures)
        if (failure)
          std::rethrow_exception(failure);
      std::vector<std::size_t> offsets(n_chunks + 1, 0);
      for (int chunk = 0; chunk < n_chunks; ++chunk)
        offsets[chunk + 1] = offsets[chunk] + found[chunk].size();
      std::vector<CandidatePair> result(offsets.back());

#pragma omp parallel for num_threads(threads) schedule(static, 1)
      for (int chunk = 0; chunk < n_chunks; ++chunk)
        std::copy(found[chunk].begin(),
                  found[chunk].end(),
                  result.begin() + offsets[chunk]);
      return result;
    }
  } // namespace

  BoxSet
  bounding_boxes(const FiniteElementMesh &mesh,
                 double                   relative_enlargement,
                 int                      threads)
  {
    BoxSet boxes;
    boxes.dim = mesh.dim;
    boxes.lower.resize(static_cast<std::size_t>(mesh.n_cells()) * mesh.dim);
    boxes.upper.resize(boxes.lower.size());

#pragma omp parallel for num_threads(threads) schedule(static)
    for (Index cell = 0; cell < mesh.n_cells(); ++cell)
      {
        start_box(boxes, cell);
        for (Index k = mesh.cell_offsets[cell]; k < mesh.cell_offsets[cell + 1];
             ++k)
          include_point(boxes,
                        cell,
                        mesh.points.data() +
                          static_cast<std::size_t>(mesh.cell_nodes[k]) *
                            mesh.dim);
        enlarge(boxes, cell, relative_enlargement);
      }
    return boxes;
  }

  BoxSet
  bounding_boxes(const PolyhedralMesh &mesh,
                 double                relative_enlargement,
                 int                   threads)
  {
    BoxSet boxes;
    boxes.dim = mesh.dim;
    boxes.lower.resize(static_cast<std::size_t>(mesh.n_cells()) * mesh.dim);
    boxes.upper.resize(boxes.lower.size());

#pragma omp parallel for num_threads(threads) schedule(static)
    for (Index cell = 0; cell < mesh.n_cells(); ++cell)
      {
        start_box(boxes, cell);
        for (Index k = mesh.cell_offsets[cell]; k < mesh.cell_offsets[cell + 1];
             ++k)
          {
            if (mesh.dim == 2)
              {
                include_point(boxes,
                              cell,
                              mesh.points.data() + static_cast<std::size_t>(
                                                     mesh.cell_vertices[k]) *
                                                     2);
                continue;
              }
            const Index face = mesh.cell_faces[k];
            for (Index v = mesh.face_offsets[face];
                 v < mesh.face_offsets[face + 1];
                 ++v)
              include_point(boxes,
                            cell,
                            mesh.points.data() +
                              static_cast<std::size_t>(mesh.face_vertices[v]) *
                                3);
          }
        enlarge(boxes, cell, relative_enlargement);
      }
    return boxes;
  }

  std::vector<CandidatePair>
  overlapping_boxes(const BoxSet &targets, const BoxSet &sources, int threads)
  {
    if (targets.dim != sources.dim)
      throw InputError("broad phase: target boxes are " +
                       std::to_string(targets.dim) + "D, source boxes " +
                       std::to_string(sources.dim) + "D");
    if (targets.size() == 0 || sources.size() == 0)
      return {};
    threads = std::max(1, threads);
    if (targets.dim == 2)
      return search<2>(targets, sources, threads);
    if (targets.dim == 3)
      return search<3>(targets, sources, threads);
    throw InputError("broad phase: dimension " + std::to_string(targets.dim) +
                     " is not 2 or 3");
  }
} // namespace fsci::transfer
