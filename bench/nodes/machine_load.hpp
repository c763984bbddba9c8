// What a figure measured on a shared machine needs beside it: the load average when it was taken
// and the number of CPUs the benchmark may run on (taskset).
#pragma once

#include <sched.h>

#include <cstdlib>

namespace servotree::bench {

/// The 1-minute load average, or -1 when the system does not say.
inline double loadAverage1() {
  double load[1] = {-1.0};
  return getloadavg(load, 1) == 1 ? load[0] : -1.0;
}

/// CPUs in this process's affinity mask (1 under `taskset -c N`).
inline int cpusAllowed() {
  cpu_set_t set;
  CPU_ZERO(&set);
  return sched_getaffinity(0, sizeof(set), &set) == 0 ? CPU_COUNT(&set) : -1;
}

}  // namespace servotree::bench
