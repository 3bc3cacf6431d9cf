#ifndef FSCI_SOLID_SOLID_COUPLING_H
#define FSCI_SOLID_SOLID_COUPLING_H

#include <cstddef>
#include <memory>
#include <mpi.h>
#include <string>
#include <vector>

namespace fsci::solid
{
  /** Per local node: dim positions, dim velocities, one temperature. */
  struct NodalState
  {
    std::vector<double> positions;
    std::vector<double> velocities;
    std::vector<double> temperatures;
  };

  /**
   * The solid as the coupler drives it, in plain nodal arrays (no deal.II
   * type in this header). The nodes are the vertices of the mesh owned by
   * this rank (Polynomial degree = 1), in a fixed order; arrays of vectors
   * hold the dim components of node 0, then node 1, ...
   *
   * One time step: iterate() any number of times (each Picard iteration of
   * the coupler), each starting again from the state at the start of the
   * step with the given external forces and heat, then accept_time_step().
   * The state at t = 0 is the equilibrium of the loads at t = 0, at rest.
   */
  class SolidCoupling
  {
  public:
    SolidCoupling(const std::string &parameter_file, MPI_Comm communicator);
    ~SolidCoupling();

    unsigned int
    dimension() const;

    std::size_t
    n_local_nodes() const;

    /** dim coordinates per local node, reference configuration. */
    const std::vector<double> &
    reference_positions() const;

    /** The time of the last accepted step (0 at the start). */
    double
    time() const;

    double
    time_step() const;

    /**
     * Solve the step from time() to time() + time_step() (heat, then the
     * solid) from the step's start state under nodal_forces (N, dim per
     * node) and nodal_heat (W, one per node), both added to the loads of
     * the parameter file. Returns the deformed positions, velocities and
     * temperatures at the end of the step.
     */
    NodalState
    iterate(const std::vector<double> &nodal_forces,
            const std::vector<double> &nodal_heat);

    /** The last iterate becomes the start of the next step; writes output. */
    void
    accept_time_step();

    class Implementation;

  private:
    std::unique_ptr<Implementation> implementation;
  };
} // namespace fsci::solid

#endif
