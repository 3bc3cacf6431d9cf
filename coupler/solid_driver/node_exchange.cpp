#include "coupler/solid_driver/node_exchange.hpp"

#include <numeric>
#include <stdexcept>
#include <string>

namespace fsci::coupler
{
  namespace
  {
    std::vector<int>
    displacements_of(const std::vector<int> &counts)
    {
      std::vector<int> offsets(counts.size(), 0);
      std::partial_sum(counts.begin(), counts.end() - 1, offsets.begin() + 1);
      return offsets;
    }

    std::vector<int>
    scaled(const std::vector<int> &counts, int factor)
    {
      std::vector<int> result(counts);
      for (int &count : result)
        count *= factor;
      return result;
    }
  } // namespace


  NodeExchange::NodeExchange(MPI_Comm                         communicator,
                             const std::vector<std::int64_t> &local_ids,
                             const std::size_t                n_global_nodes)
      : communicator(communicator)
      , global_nodes(n_global_nodes)
      , local_nodes(local_ids.size())
  {
    int size = 1;
    MPI_Comm_rank(communicator, &rank);
    MPI_Comm_size(communicator, &size);
    const int count = static_cast<int>(local_nodes);
    if (rank == 0)
      rank_node_counts.resize(size);
    MPI_Gather(&count,
               1,
               MPI_INT,
               rank_node_counts.data(),
               1,
               MPI_INT,
               0,
               communicator);
    ids_in_rank_order = concatenate(local_ids);
    if (rank == 0)
      {
        // Every node exactly once: the nodes are a partition of the solid.
        std::vector<char> seen(global_nodes, 0);
        for (const std::int64_t id : ids_in_rank_order)
          {
            if (id < 0 || static_cast<std::size_t>(id) >= global_nodes ||
                seen[id])
              throw std::logic_error("NodeExchange: node " +
                                     std::to_string(id) +
                                     " out of range or owned twice");
            seen[id] = 1;
          }
        if (ids_in_rank_order.size() != global_nodes)
          throw std::logic_error("NodeExchange: the ranks own " +
                                 std::to_string(ids_in_rank_order.size()) +
                                 " of " + std::to_string(global_nodes) +
                                 " nodes");
      }
  }


  std::vector<std::int64_t>
  NodeExchange::concatenate(const std::vector<std::int64_t> &local) const
  {
    int              size  = 1;
    const int        count = static_cast<int>(local.size());
    std::vector<int> counts;
    MPI_Comm_size(communicator, &size);
    if (rank == 0)
      counts.resize(size);
    MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, communicator);
    std::vector<std::int64_t> all;
    std::vector<int>          offsets;
    if (rank == 0)
      {
        offsets = displacements_of(counts);
        all.resize(std::accumulate(counts.begin(), counts.end(), 0));
      }
    MPI_Gatherv(local.data(),
                count,
                MPI_INT64_T,
                all.data(),
                counts.data(),
                offsets.data(),
                MPI_INT64_T,
                0,
                communicator);
    return all;
  }


  std::vector<double>
  NodeExchange::gather(const std::vector<double> &local, const int components) const
  {
    if (local.size() != local_nodes * components)
      throw std::invalid_argument("NodeExchange::gather: " +
                                  std::to_string(local.size()) +
                                  " values for " + std::to_string(local_nodes) +
                                  " nodes of " + std::to_string(components));
    std::vector<double> in_rank_order, global;
    std::vector<int>    counts, offsets;
    if (rank == 0)
      {
        counts  = scaled(rank_node_counts, components);
        offsets = displacements_of(counts);
        in_rank_order.resize(global_nodes * components);
      }
    MPI_Gatherv(local.data(),
                static_cast<int>(local.size()),
                MPI_DOUBLE,
                in_rank_order.data(),
                counts.data(),
                offsets.data(),
                MPI_DOUBLE,
                0,
                communicator);
    if (rank == 0)
      {
        global.resize(global_nodes * components);
        for (std::size_t i = 0; i < ids_in_rank_order.size(); ++i)
          for (int c = 0; c < components; ++c)
            global[ids_in_rank_order[i] * components + c] =
              in_rank_order[i * components + c];
      }
    return global;
  }


  std::vector<double>
  NodeExchange::scatter(const std::vector<double> &global, const int components) const
  {
    std::vector<double> in_rank_order, local(local_nodes * components);
    std::vector<int>    counts, offsets;
    if (rank == 0)
      {
        if (global.size() != global_nodes * components)
          throw std::invalid_argument(
            "NodeExchange::scatter: " + std::to_string(global.size()) +
            " values for " + std::to_string(global_nodes) + " nodes of " +
            std::to_string(components));
        counts  = scaled(rank_node_counts, components);
        offsets = displacements_of(counts);
        in_rank_order.resize(global.size());
        for (std::size_t i = 0; i < ids_in_rank_order.size(); ++i)
          for (int c = 0; c < components; ++c)
            in_rank_order[i * components + c] =
              global[ids_in_rank_order[i] * components + c];
      }
    MPI_Scatterv(in_rank_order.data(),
                 counts.data(),
                 offsets.data(),
                 MPI_DOUBLE,
                 local.data(),
                 static_cast<int>(local.size()),
                 MPI_DOUBLE,
                 0,
                 communicator);
    return local;
  }
} // namespace fsci::coupler
