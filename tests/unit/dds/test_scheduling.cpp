// applyScheduling (--rt-priority, --cpus): what it applies, what it reports, and a CPU the
// machine lacks named as an error. Each case runs on its own thread: both settings act on the
// calling thread only (Linux), so the test process keeps its own.
#include <gtest/gtest.h>
#include <sched.h>
#include <unistd.h>

#include <thread>

#include "passid/dds/scheduling.hpp"

namespace passid::dds {
namespace {

SchedulingResult onThread(const SchedulingOptions& o, int* policy = nullptr,
                          bool* on_cpu0 = nullptr) {
  SchedulingResult r;
  std::thread t([&] {
    r = applyScheduling(o);
    if (policy) *policy = sched_getscheduler(0);
    if (on_cpu0) {
      cpu_set_t set;
      CPU_ZERO(&set);
      sched_getaffinity(0, sizeof(set), &set);
      *on_cpu0 = CPU_ISSET(0, &set) && CPU_COUNT(&set) == 1;
    }
  });
  t.join();
  return r;
}

TEST(Scheduling, TheDefaultChangesNothingAndSaysSo) {
  int policy = -1;
  const SchedulingResult r = onThread({}, &policy);
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.what, "default scheduler, all CPUs");
  EXPECT_EQ(policy, SCHED_OTHER);
}

TEST(Scheduling, FifoAndAffinityAreAppliedOrTheRefusalIsReported) {
  SchedulingOptions o;
  o.rt_priority = 5;
  o.cpus = {0};
  int policy = -1;
  bool on_cpu0 = false;
  const SchedulingResult r = onThread(o, &policy, &on_cpu0);
  EXPECT_TRUE(r.ok) << r.what;
  EXPECT_NE(r.what.find("SCHED_FIFO priority 5"), std::string::npos) << r.what;
  EXPECT_NE(r.what.find("CPUs 0"), std::string::npos) << r.what;
  // what it says is what the thread got
  const bool fifo_applied = r.what.find("SCHED_FIFO priority 5 (applied)") != std::string::npos;
  EXPECT_EQ(policy == SCHED_FIFO, fifo_applied) << r.what;
  if (!fifo_applied) {
    EXPECT_NE(r.what.find("not permitted"), std::string::npos) << r.what;
  }
  const bool pinned = r.what.find("CPUs 0 (applied)") != std::string::npos;
  EXPECT_EQ(on_cpu0, pinned) << r.what;
}

TEST(Scheduling, ACpuTheMachineLacksIsNamed) {
  SchedulingOptions o;
  o.cpus = {0, static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN)) + 3};
  const SchedulingResult r = onThread(o);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.what.find("--cpus: CPU " + std::to_string(o.cpus[1]) + " does not exist"),
            std::string::npos)
      << r.what;
}

}  // namespace
}  // namespace passid::dds
