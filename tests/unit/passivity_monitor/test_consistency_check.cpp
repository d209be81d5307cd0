// ConsistencyCheck on synthetic runs: lossless, dissipative, injecting, tank out of bounds;
// the report schedule.
#include <gtest/gtest.h>

#include <limits>

#include "passid/passivity_monitor/consistency_check.hpp"
#include "passid/passivity_monitor/report_schedule.hpp"
#include "synthetic_run.hpp"

namespace passid::passivity_monitor {
namespace {

TEST(ConsistencyCheck, PortPowerIsMinusQdotTau) {
  const double qdot[3] = {1.0, -2.0, 0.5};
  const double tau[3] = {3.0, 1.0, -4.0};
  EXPECT_DOUBLE_EQ(portPower(3, qdot, tau), -(3.0 - 2.0 - 2.0));
}

TEST(ConsistencyCheck, LosslessRunHasNoViolation) {
  testing::SyntheticRun run;
  ConsistencyCheck b;
  for (std::uint64_t k = 0; k < 5000; ++k) b.feed(run.cycle(k));
  const Totals& s = b.totals();
  EXPECT_EQ(s.samples, 5000u);
  EXPECT_EQ(s.violations, 0u);
  EXPECT_EQ(s.tank_violations, 0u);
  EXPECT_NEAR(s.worst_rate_excess, 0.0, 1e-9);
  EXPECT_LT(s.worst_port_mismatch, 1e-12);
}

TEST(ConsistencyCheck, DissipativeRunIsPassive) {
  testing::SyntheticRun run;
  run.dissipation = 0.5;  // W
  ConsistencyCheck b;
  for (std::uint64_t k = 0; k < 2001; ++k) b.feed(run.cycle(k));
  EXPECT_EQ(b.totals().violations, 0u);
  EXPECT_NEAR(b.totals().worst_rate_excess, -0.5, 1e-9);
}

TEST(ConsistencyCheck, InjectingRunIsFlaggedEveryCycle) {
  testing::SyntheticRun run;
  ConsistencyCheck b(Tolerances{1e-6, 1e-3, 1e-9});
  for (std::uint64_t k = 0; k < 1000; ++k) EXPECT_FALSE(b.feed(run.cycle(k)).violated());
  run.injection = 2.0;  // W from cycle 1000 on
  for (std::uint64_t k = 1000; k < 1006; ++k) {
    const CycleResult& r = b.feed(run.cycle(k));
    EXPECT_TRUE(r.rate_violated);
    EXPECT_NEAR(r.rate_excess, 2.0, 1e-9);
  }
  EXPECT_EQ(b.totals().violations, 6u);
  EXPECT_EQ(b.totals().rate_violations, 6u);
  EXPECT_NEAR(b.totals().worst_rate_excess, 2.0, 1e-9);
}

TEST(ConsistencyCheck, RateToleranceAbsorbsTinyExcess) {
  testing::SyntheticRun run;
  run.injection = 5e-7;  // below the 1e-6 W rate slack
  ConsistencyCheck b;
  for (std::uint64_t k = 0; k < 1000; ++k) b.feed(run.cycle(k));
  EXPECT_EQ(b.totals().violations, 0u);
}

TEST(ConsistencyCheck, TankOutOfBoundsIsCounted) {
  testing::SyntheticRun run;
  ConsistencyCheck b;
  b.feed(run.cycle(0));
  run.energy = 5.0 + 1e-10;  // within the 1e-9 J slack
  EXPECT_TRUE(b.feed(run.cycle(1)).tank_in_bounds);
  run.energy = 5.01;
  const CycleResult& high = b.feed(run.cycle(2));
  EXPECT_FALSE(high.tank_in_bounds);
  EXPECT_TRUE(high.anyViolation());
  EXPECT_FALSE(high.violated());  // the rate itself is fine
  run.energy = 0.05;
  EXPECT_FALSE(b.feed(run.cycle(3)).tank_in_bounds);
  run.energy = 1.0;
  EXPECT_TRUE(b.feed(run.cycle(4)).tank_in_bounds);
  EXPECT_EQ(b.totals().tank_violations, 2u);
  EXPECT_EQ(b.totals().violations, 0u);
}

TEST(ConsistencyCheck, NonFiniteInputIsAViolation) {
  testing::SyntheticRun run;
  ConsistencyCheck b;
  CycleInput bad = run.cycle(0);
  bad.tank.h_dot = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(b.feed(bad).non_finite);
  for (std::uint64_t k = 1; k < 100; ++k) b.feed(run.cycle(k));
  EXPECT_EQ(b.totals().violations, 1u);
  EXPECT_EQ(b.totals().samples, 100u);
}

TEST(ReportSchedule, HundredHertzOfSimTimeAndAlarmsOncePerSecond) {
  ReportSchedule sched;
  int reports = 0, alarms = 0;
  for (int k = 0; k < 3000; ++k) {  // 3 s at 1 kHz, violating from 1.5 s on
    const double t = k * 1e-3;
    const bool violation = k >= 1500;
    reports += sched.reportDue(t, violation);
    alarms += sched.alarmDue(t, violation);
  }
  EXPECT_EQ(reports, 150 + 1500);  // every 10 ms, then every violating cycle
  EXPECT_EQ(alarms, 2);            // 1.5 s, 2.5 s
}

}  // namespace
}  // namespace passid::passivity_monitor
