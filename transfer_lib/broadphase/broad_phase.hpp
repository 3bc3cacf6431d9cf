// Broad phase of the intersection: which cells of two meshes may overlap.
//
// Every cell gets its axis-aligned bounding box, enlarged by a fraction of its
// own size so that cells that only touch (shared faces, coplanar faces of two
// identical meshes) are still reported and left to the exact narrow phase.
// The search is CGAL's box_intersection_d, run on `threads` threads, each on
// a contiguous chunk of the target boxes against the source boxes that meet
// the chunk's hull. CGAL stays inside broad_phase.cpp.
#pragma once

#include "transfer_lib/mesh/mesh.hpp"

#include <vector>

namespace fsci::transfer
{
  struct BoxSet
  {
    int                 dim = 0;
    std::vector<double> lower; // dim * size()
    std::vector<double> upper; // dim * size()

    Index
    size() const
    {
      return dim == 0 ? 0 : static_cast<Index>(lower.size() / dim);
    }
  };

  // Bounding boxes of the cells, each side moved out by
  // relative_enlargement times the largest extent of the box.
  BoxSet
  bounding_boxes(const FiniteElementMesh &mesh,
                 double                   relative_enlargement,
                 int                      threads);
  BoxSet
  bounding_boxes(const PolyhedralMesh &mesh,
                 double                relative_enlargement,
                 int                   threads);

  struct CandidatePair
  {
    Index target;
    Index source;
  };

  // All pairs (t, s) whose closed boxes overlap, sorted by target, then
  // source, whatever the number of threads. Both sets must have the same
  // dimension (InputError otherwise).
  std::vector<CandidatePair>
  overlapping_boxes(const BoxSet &targets, const BoxSet &sources, int threads);
} // namespace fsci::transfer
