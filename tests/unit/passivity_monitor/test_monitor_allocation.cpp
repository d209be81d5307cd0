// Feeding the matcher, the consistency and the independent checks performs no heap allocation.
#include <gtest/gtest.h>

#include <array>

#include "../allocation_counter.hpp"
#include "passid/passivity_monitor/consistency_check.hpp"
#include "passid/passivity_monitor/independent_check.hpp"
#include "passid/passivity_monitor/report_schedule.hpp"
#include "passid/passivity_monitor/sample_matcher.hpp"
#include "synthetic_run.hpp"

namespace passid::passivity_monitor {
namespace {

TEST(MonitorAllocation, FeedingMatchedAndUnmatchedPartsDoesNotAllocate) {
  SampleMatcher matcher(64);
  ConsistencyCheck balance;
  ReportSchedule schedule;
  IndependentCheck independent(64);
  testing::SyntheticRun run;
  std::array<double, kMaxJoints> q{};
  int reports = 0;
  auto sink = [&](const CycleInput& in) {
    const CycleResult& r = balance.feed(in);
    reports += schedule.reportDue(r.t, r.anyViolation());
  };
  long allocations = 0;
  {
    passid::testing::AllocationWindow window;
    for (std::uint64_t k = 0; k < 2000; ++k) {
      const CycleInput in = run.cycle(k);
      // parts out of order, every 100th TankState lost, injection in the second half
      if (k == 1000) run.injection = 1.0;
      matcher.addTank(k, in.tank, sink);
      if (k % 100 != 50) matcher.addCommand(k, in.nj, in.tau, sink);
      matcher.addState(k, in.t, in.nj, in.qdot, sink);
      // the independent check: states with a gap every 500, a declaration per cycle
      for (int i = 0; i < in.nj; ++i) q[i] += in.qdot[i] * run.dt;
      if (k % 500 != 250) independent.addState({k, in.t, in.nj, q.data(), in.tau, k % 300 != 7});
      independent.addDeclaration({k, in.tank.h, in.tank.port_power, 0.1, 3.0, 0});
    }
    independent.finish();
    matcher.finish(sink);
    allocations = window.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(matcher.missing(), 20u);
  EXPECT_EQ(balance.totals().samples, 1980u);
  EXPECT_GT(balance.totals().violations, 0u);
  EXPECT_GT(reports, 0);
  EXPECT_EQ(independent.totals().anchors, 5u);  // the start and after each of the 4 gaps
  EXPECT_GT(independent.totals().checked, 1900u);
}

}  // namespace
}  // namespace passid::passivity_monitor
