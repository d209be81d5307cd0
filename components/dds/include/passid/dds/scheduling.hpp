// Real-time scheduling of a component process: SCHED_FIFO priority and CPU affinity (--rt-priority,
// --cpus).
#pragma once

#include <string>
#include <vector>

namespace passid::dds {

struct SchedulingOptions {
  int rt_priority = 0;    ///< SCHED_FIFO priority 1..99; 0: the default scheduler
  std::vector<int> cpus;  ///< CPUs the process may run on; empty: all
};

/// What applyScheduling did.
struct SchedulingResult {
  bool ok = true;    ///< false: the options themselves are wrong (a CPU this machine lacks)
  std::string what;  ///< "SCHED_FIFO priority 20 (applied), CPUs 0 (applied)", or why not
};

/// Applies the options to the calling process before it starts threads (the threads it starts
/// later inherit both). A setting the process is not permitted to make is reported in `what`
/// ("not permitted: ...") and the process goes on with the default; a CPU that does not exist
/// is an error (ok = false, named with the machine's count).
SchedulingResult applyScheduling(const SchedulingOptions& options);

}  // namespace passid::dds
