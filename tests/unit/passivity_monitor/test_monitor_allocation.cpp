// Feeding the matcher and the balance performs no heap allocation (counting operator new).
#include <gtest/gtest.h>

#include "../allocation_counter.hpp"
#include "passid/passivity_monitor/passivity_balance.hpp"
#include "passid/passivity_monitor/report_schedule.hpp"
#include "passid/passivity_monitor/sample_matcher.hpp"
#include "synthetic_run.hpp"

namespace passid::passivity_monitor {
namespace {

TEST(MonitorAllocation, FeedingMatchedAndUnmatchedPartsDoesNotAllocate) {
  SampleMatcher matcher(64);
  PassivityBalance balance;
  ReportSchedule schedule;
  testing::SyntheticRun run;
  int reports = 0;
  auto sink = [&](const CycleInput& in) { reports += schedule.reportDue(balance.feed(in)); };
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
    }
    matcher.finish(sink);
    allocations = window.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(matcher.missing(), 20u);
  EXPECT_EQ(balance.totals().samples, 1980u);
  EXPECT_GT(balance.totals().violations, 0u);
  EXPECT_GT(reports, 0);
}

}  // namespace
}  // namespace passid::passivity_monitor
