// The solid's nodal arrays between its MPI ranks and the coupler: every rank
// holds its own nodes (SolidCoupling's order), the coupler on rank 0 holds
// the whole solid in the global node order, which is what crosses the
// channel. Arrays have `components` interleaved values per node.
#pragma once

#include <mpi.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fsci::coupler
{
  class NodeExchange
  {
  public:
    // Collective. local_ids: the global number of each local node.
    NodeExchange(MPI_Comm                         communicator,
                 const std::vector<std::int64_t> &local_ids,
                 std::size_t                      n_global_nodes);

    // Rank 0: the whole array in global order; other ranks: empty.
    std::vector<double>
    gather(const std::vector<double> &local, int components) const;

    // The rank's part of `global` (read on rank 0 only).
    std::vector<double>
    scatter(const std::vector<double> &global, int components) const;

    // Rank 0: concatenation of every rank's `local` (e.g. their cells).
    std::vector<std::int64_t>
    concatenate(const std::vector<std::int64_t> &local) const;

    bool
    is_root() const
    {
      return rank == 0;
    }

    std::size_t
    n_global_nodes() const
    {
      return global_nodes;
    }

  private:
    MPI_Comm                  communicator;
    int                       rank = 0;
    std::size_t               global_nodes;
    std::size_t               local_nodes;
    std::vector<int>          rank_node_counts;  // rank 0
    std::vector<std::int64_t> ids_in_rank_order; // rank 0
  };
} // namespace fsci::coupler
