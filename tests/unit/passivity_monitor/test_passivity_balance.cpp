// PassivityBalance on synthetic runs: lossless, dissipative, injecting, tank out of bounds.
#include <gtest/gtest.h>

#include <limits>

#include "passid/passivity_monitor/passivity_balance.hpp"
#include "passid/passivity_monitor/report_schedule.hpp"
#include "synthetic_run.hpp"

namespace passid::passivity_monitor {
namespace {

TEST(PassivityBalance, PortPowerIsMinusQdotTau) {
  const double qdot[3] = {1.0, -2.0, 0.5};
  const double tau[3] = {3.0, 1.0, -4.0};
  EXPECT_DOUBLE_EQ(portPower(3, qdot, tau), -(3.0 - 2.0 - 2.0));
}

TEST(PassivityBalance, LosslessRunHasNoViolationAndZeroBalance) {
  testing::SyntheticRun run;
  PassivityBalance b;
  for (std::uint64_t k = 0; k < 5000; ++k) b.feed(run.cycle(k));
  const Totals& s = b.totals();
  EXPECT_EQ(s.samples, 5000u);
  EXPECT_EQ(s.violations, 0u);
  EXPECT_EQ(s.tank_violations, 0u);
  // the rectangle rule reproduces the explicit-Euler storage to rounding
  EXPECT_NEAR(s.final_balance, 0.0, 1e-9);
  EXPECT_NEAR(s.worst_rate_excess, 0.0, 1e-9);
  EXPECT_NEAR(b.last().margin, b.tolerances().energy, 1e-9);
  EXPECT_NEAR(s.port_energy, b.last().storage - 3.0, 1e-9);
  EXPECT_LT(s.worst_port_mismatch, 1e-12);
}

TEST(PassivityBalance, DissipativeRunIsPassiveWithGrowingMargin) {
  testing::SyntheticRun run;
  run.dissipation = 0.5;  // W
  PassivityBalance b;
  for (std::uint64_t k = 0; k < 2001; ++k) b.feed(run.cycle(k));
  EXPECT_EQ(b.totals().violations, 0u);
  EXPECT_NEAR(b.totals().final_balance, -0.5 * 2.0, 1e-9);  // 0.5 W over 2 s
  EXPECT_NEAR(b.last().margin, b.tolerances().energy + 1.0, 1e-9);
  EXPECT_NEAR(b.totals().worst_rate_excess, -0.5, 1e-9);
}

TEST(PassivityBalance, InjectingRunIsFlaggedWithTheRightMargin) {
  testing::SyntheticRun run;
  PassivityBalance b(Tolerances{1e-6, 1e-2, 1e-9});
  for (std::uint64_t k = 0; k < 1000; ++k) EXPECT_FALSE(b.feed(run.cycle(k)).violated());
  run.injection = 2.0;  // W from cycle 1000 on
  const CycleResult& first = b.feed(run.cycle(1000));
  EXPECT_TRUE(first.rate_violated);
  EXPECT_FALSE(first.balance_violated);  // 2 mJ < 10 mJ yet
  EXPECT_NEAR(first.rate_excess, 2.0, 1e-9);
  EXPECT_NEAR(first.balance, 2e-3, 1e-9);
  EXPECT_NEAR(first.margin, 1e-2 - 2e-3, 1e-9);
  std::uint64_t k = 1001;
  for (; k < 1005; ++k) EXPECT_FALSE(b.feed(run.cycle(k)).balance_violated) << k;
  // cycle 1005: 6 cycles x 2 W x 1 ms = 12 mJ > 10 mJ
  const CycleResult& r = b.feed(run.cycle(k));
  EXPECT_TRUE(r.balance_violated);
  EXPECT_NEAR(r.balance, 12e-3, 1e-9);
  EXPECT_NEAR(r.margin, -2e-3, 1e-9);
  EXPECT_EQ(b.totals().violations, 6u);
  EXPECT_EQ(b.totals().rate_violations, 6u);
  EXPECT_NEAR(b.totals().worst_balance, 12e-3, 1e-9);
  EXPECT_NEAR(b.totals().worst_rate_excess, 2.0, 1e-9);
}

TEST(PassivityBalance, RateToleranceAbsorbsTinyExcess) {
  testing::SyntheticRun run;
  run.injection = 5e-7;  // below the 1e-6 W rate slack
  PassivityBalance b;
  for (std::uint64_t k = 0; k < 1000; ++k) b.feed(run.cycle(k));
  EXPECT_EQ(b.totals().violations, 0u);
  EXPECT_NEAR(b.totals().final_balance, 5e-7 * 0.999, 1e-10);
}

TEST(PassivityBalance, TankOutOfBoundsIsCounted) {
  testing::SyntheticRun run;
  PassivityBalance b;
  b.feed(run.cycle(0));
  run.energy = 5.0 + 1e-10;  // within the 1e-9 J slack
  EXPECT_TRUE(b.feed(run.cycle(1)).tank_in_bounds);
  run.energy = 5.01;
  const CycleResult& high = b.feed(run.cycle(2));
  EXPECT_FALSE(high.tank_in_bounds);
  EXPECT_TRUE(high.anyViolation());
  EXPECT_FALSE(high.violated());  // the balance itself is fine
  run.energy = 0.05;
  EXPECT_FALSE(b.feed(run.cycle(3)).tank_in_bounds);
  run.energy = 1.0;
  EXPECT_TRUE(b.feed(run.cycle(4)).tank_in_bounds);
  EXPECT_EQ(b.totals().tank_violations, 2u);
  EXPECT_EQ(b.totals().violations, 0u);
}

TEST(PassivityBalance, NonFiniteInputIsAViolationAndKeepsTheBaseline) {
  testing::SyntheticRun run;
  PassivityBalance b;
  CycleInput bad = run.cycle(0);
  bad.tank.h = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(b.feed(bad).non_finite);
  b.feed(run.cycle(1));  // the baseline is taken here
  EXPECT_DOUBLE_EQ(b.last().storage_initial, run.h);
  for (std::uint64_t k = 2; k < 100; ++k) b.feed(run.cycle(k));
  EXPECT_EQ(b.totals().violations, 1u);
  EXPECT_EQ(b.totals().samples, 100u);
  EXPECT_NEAR(b.totals().final_balance, 0.0, 1e-9);
}

TEST(ReportSchedule, HundredHertzOfSimTimeAndAlarmsOncePerSecond) {
  ReportSchedule sched;
  CycleResult r;
  int reports = 0, alarms = 0;
  for (int k = 0; k < 3000; ++k) {  // 3 s at 1 kHz, violating from 1.5 s on
    r.t = k * 1e-3;
    r.rate_violated = k >= 1500;
    reports += sched.reportDue(r);
    alarms += sched.alarmDue(r);
  }
  EXPECT_EQ(reports, 150 + 1500);  // every 10 ms, then every violating cycle
  EXPECT_EQ(alarms, 2);            // 1.5 s, 2.5 s
}

}  // namespace
}  // namespace passid::passivity_monitor
