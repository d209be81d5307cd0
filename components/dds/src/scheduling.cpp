// applyScheduling: sched_setscheduler(SCHED_FIFO) and sched_setaffinity for a component process.
#include "passid/dds/scheduling.hpp"

#include <sched.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>

namespace passid::dds {

SchedulingResult applyScheduling(const SchedulingOptions& o) {
  SchedulingResult r;
  std::ostringstream what;
  const long online = sysconf(_SC_NPROCESSORS_ONLN);
  for (int c : o.cpus)
    if (c < 0 || c >= online || c >= CPU_SETSIZE) {
      r.ok = false;
      r.what = "--cpus: CPU " + std::to_string(c) + " does not exist (this machine has " +
               std::to_string(online) + ": 0.." + std::to_string(online - 1) + ")";
      return r;
    }
  if (o.rt_priority > 0) {
    sched_param p{};
    p.sched_priority = o.rt_priority;
    what << "SCHED_FIFO priority " << o.rt_priority;
    if (sched_setscheduler(0, SCHED_FIFO, &p) == 0)
      what << " (applied)";
    else
      what << " (not permitted: " << std::strerror(errno) << "; the default scheduler)";
  } else {
    what << "default scheduler";
  }
  if (!o.cpus.empty()) {
    cpu_set_t set;
    CPU_ZERO(&set);
    what << ", CPUs";
    for (int c : o.cpus) {
      CPU_SET(c, &set);
      what << " " << c;
    }
    if (sched_setaffinity(0, sizeof(set), &set) == 0)
      what << " (applied)";
    else
      what << " (not permitted: " << std::strerror(errno) << "; all CPUs)";
  } else {
    what << ", all CPUs";
  }
  r.what = what.str();
  return r;
}

}  // namespace passid::dds
