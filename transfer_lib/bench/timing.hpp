// Clocks of the benchmark executables. The development machine is shared
// with other jobs, so next to every wall time the benchmarks record the CPU
// time of the process and the load average: a CPU time well below wall time
// x threads means the run waited for a core, and its wall time says more
// about the neighbours than about the code.
#pragma once

#include <chrono>
#include <fstream>
#include <limits>
#include <time.h>

namespace fsci::transfer::bench
{
  using Clock = std::chrono::steady_clock;

  inline double
  seconds_since(const Clock::time_point start)
  {
    return std::chrono::duration<double>(Clock::now() - start).count();
  }

  // CPU time of all threads of the process.
  inline double
  process_cpu_seconds()
  {
    timespec now{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
    return now.tv_sec + 1e-9 * now.tv_nsec;
  }

  // NaN where /proc/loadavg does not exist.
  inline double
  one_minute_load_average()
  {
    std::ifstream stream("/proc/loadavg");
    double        load = std::numeric_limits<double>::quiet_NaN();
    stream >> load;
    return load;
  }

  // Wall and CPU time of one run.
  struct RunTime
  {
    double wall = std::numeric_limits<double>::max();
    double cpu  = 0.0;
  };

  template <typename Operation>
  RunTime
  time_run(Operation &&operation)
  {
    const double cpu_start = process_cpu_seconds();
    const auto   start     = Clock::now();
    operation();
    return {seconds_since(start), process_cpu_seconds() - cpu_start};
  }
} // namespace fsci::transfer::bench
