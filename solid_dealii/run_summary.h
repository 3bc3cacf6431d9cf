#ifndef FSCI_SOLID_RUN_SUMMARY_H
#define FSCI_SOLID_RUN_SUMMARY_H

#include <map>
#include <mpi.h>
#include <string>
#include <vector>

namespace fsci::solid
{
  /**
   * What a run of fsci-solid tells the pipeline, written as JSON to
   * `<Output/Directory>/<Output/Base name>_summary.json` at the end of the
   * run, whether it finished or stopped early:
   *
   *   {"stable": true|false, "reason": "...", "steps_completed": n,
   *    "time_reached": t, "wall_time_seconds": s,
   *    "newton_iterations": [per step], "values": {"name": number, ...}}
   *
   * `values` holds what a run measured that a study compares with a
   * reference (error norms, energies, tip displacements). No deal.II type
   * appears here, so that the pipeline's contract is readable on its own.
   */
  class RunSummary
  {
  public:
    /** Marks the run unstable; the first reason is kept. */
    void
    set_unstable(const std::string &reason);

    bool
    stable() const
    {
      return reason.empty();
    }

    /** One completed (accepted) time step. */
    void
    record_step(const double time, const unsigned int newton_iterations);

    void
    set_value(const std::string &name, const double value);

    void
    set_wall_time(const double seconds)
    {
      wall_time_seconds = seconds;
    }

    /** Rank 0 writes the file (creating its directory); a collective call. */
    void
    write(const std::string &file_name, MPI_Comm communicator) const;

    /** The JSON text of write(). */
    std::string
    to_json() const;

  private:
    std::string                   reason;
    double                        time_reached      = 0.;
    double                        wall_time_seconds = 0.;
    std::vector<unsigned int>     newton_iterations;
    std::map<std::string, double> values;
  };
} // namespace fsci::solid

#endif
