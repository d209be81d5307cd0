// IndependentCheck on synthetic plant states: exact zero-order-hold work, the budget declared
// at start, injections caught, gaps reported as unchecked and re-anchored, damping steps.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include "passid/passivity_monitor/independent_check.hpp"

namespace passid::passivity_monitor {
namespace {

/// State k at t = k dt: q_i = 0.1 sin(k dt + i), the torque applied over step k-1 -> k is
/// tau_i = scale * cos(k dt + 2 i). Work of step k: tau_k^T (q_k - q_{k-1}).
struct Plant {
  int nj = 4;
  double dt = 1e-3, scale = 1.0;
  std::array<double, kMaxJoints> q{}, tau{}, q_prev{};
  double work = 0.0;  // the exact sum, computed here independently
  PlantState state(std::uint64_t k) {
    const double t = static_cast<double>(k) * dt;
    q_prev = q;
    for (int i = 0; i < nj; ++i) {
      q[i] = 0.1 * std::sin(t + i);
      tau[i] = scale * std::cos(t + 2 * i);
      if (k > 0) work += tau[i] * (q[i] - q_prev[i]);
    }
    return PlantState{k, t, nj, q.data(), tau.data(), true};
  }
};

StorageDeclaration declare(std::uint64_t seq, double h, double storage_initial = 3.0,
                           double e_min = 0.1) {
  return StorageDeclaration{seq, h, 0.0, e_min, storage_initial, 0};
}

TEST(IndependentCheck, WorkIsTheExactZeroOrderHoldSumAgainstTheDeclaredBudget) {
  Plant plant;
  IndependentCheck check(256, 1e-3);
  check.addState(plant.state(0));
  EXPECT_FALSE(check.anchored());
  check.addDeclaration(declare(0, 3.0));
  EXPECT_TRUE(check.anchored());
  for (std::uint64_t k = 1; k < 3000; ++k) {
    const IndependentResult* r = check.addState(plant.state(k));
    ASSERT_NE(r, nullptr);
    EXPECT_NEAR(r->work, plant.work, 1e-12);
    EXPECT_NEAR(r->budget, 2.9, 1e-12);
  }
  const IndependentTotals& t = check.totals();
  EXPECT_EQ(t.checked, 2999u);
  EXPECT_EQ(t.violations, 0u);
  EXPECT_EQ(t.unchecked_time, 0.0);
  EXPECT_EQ(t.anchors, 1u);
  EXPECT_NEAR(t.work, plant.work, 1e-12);
  EXPECT_LT(std::abs(plant.work), 1.0);  // a small oscillating exchange
}

TEST(IndependentCheck, DeliveringMoreThanTheBudgetIsFlaggedWhenItIsCrossed) {
  // A constant torque pushing a joint that moves: 50 N.m over 0.1 rad per second = 5 W.
  IndependentCheck check(256, 1e-3);
  std::array<double, 1> q{0.0}, tau{50.0};
  check.addState({0, 0.0, 1, q.data(), tau.data(), true});
  check.addDeclaration(declare(0, 3.0));
  std::uint64_t first = 0;
  for (std::uint64_t k = 1; k <= 1000; ++k) {
    q[0] = 1e-4 * static_cast<double>(k);  // 5 mJ per step
    const IndependentResult* r = check.addState({k, k * 1e-3, 1, q.data(), tau.data(), true});
    ASSERT_NE(r, nullptr);
    if (r->violated && first == 0) first = k;
  }
  // 2.9 J budget + 1 mJ slack: crossed at step 581 (2.905 J)
  EXPECT_EQ(first, 581u);
  EXPECT_EQ(check.totals().violations, 1000u - 580u);
  EXPECT_EQ(check.firstViolation().seq, 581u);
  EXPECT_NEAR(check.totals().margin_min, 2.9 - 5.0, 1e-9);
}

TEST(IndependentCheck, StatesBeforeTheFirstDeclarationAreCheckedOnceItArrives) {
  Plant plant;
  IndependentCheck check(256, 1e-3);
  for (std::uint64_t k = 0; k < 10; ++k) EXPECT_EQ(check.addState(plant.state(k)), nullptr);
  // the controller's first cycle was state 0: its declaration arrives late
  EXPECT_EQ(check.addDeclaration(declare(3, 2.5)), 9);
  EXPECT_NEAR(check.last().work, plant.work, 1e-12);
  EXPECT_NEAR(check.last().budget, 2.9, 1e-12);  // storage_initial, not h of cycle 3
  EXPECT_EQ(check.totals().unchecked_time, 0.0);
}

TEST(IndependentCheck, AGapIsUncheckedAndTheNextSegmentIsAnchoredOnTheController) {
  Plant plant;
  IndependentCheck check(256, 1e-3);
  check.addState(plant.state(0));
  check.addDeclaration(declare(0, 3.0));
  for (std::uint64_t k = 1; k < 100; ++k) check.addState(plant.state(k));
  const double work_before = check.last().work;
  for (std::uint64_t k = 100; k < 110; ++k) plant.state(k);  // lost
  EXPECT_EQ(check.addState(plant.state(110)), nullptr);
  EXPECT_FALSE(check.anchored());
  const double work_at_anchor = plant.work;
  // the controller's storage after cycle 110, and the energy it counted for its step
  StorageDeclaration d = declare(110, 2.0);
  d.port_power = -4.0;  // W: 4 mJ counted for step 110 over the plant's 1 ms
  EXPECT_EQ(check.addDeclaration(d), 0);
  EXPECT_TRUE(check.anchored());
  const IndependentResult* r = check.addState(plant.state(111));
  ASSERT_NE(r, nullptr);
  EXPECT_NEAR(r->budget, 2.0 + 4e-3 - 0.1, 1e-12);
  EXPECT_NEAR(r->work, plant.work - work_at_anchor, 1e-12);
  const IndependentTotals& t = check.totals();
  EXPECT_EQ(t.lost, 10u);
  EXPECT_EQ(t.anchors, 2u);
  EXPECT_EQ(t.interval_count, 1u);
  ASSERT_EQ(t.intervals.size(), 1u);
  EXPECT_DOUBLE_EQ(t.intervals[0].first, 99 * 1e-3);
  EXPECT_DOUBLE_EQ(t.intervals[0].second, 110 * 1e-3);
  EXPECT_NEAR(t.unchecked_time, 11e-3, 1e-12);
  EXPECT_NEAR(t.work, work_before + r->work, 1e-12);
  EXPECT_EQ(t.violations, 0u);  // a gap is neither a violation nor a pass
}

TEST(IndependentCheck, ANonFiniteStateIsAGapNotAViolation) {
  Plant plant;
  IndependentCheck check(256, 1e-3);
  check.addState(plant.state(0));
  check.addDeclaration(declare(0, 3.0));
  for (std::uint64_t k = 1; k < 50; ++k) check.addState(plant.state(k));
  PlantState bad = plant.state(50);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::array<double, 4> q_nan{nan, nan, nan, nan};
  bad.q = q_nan.data();
  EXPECT_EQ(check.addState(bad), nullptr);
  EXPECT_EQ(check.addState(plant.state(51)), nullptr);  // a new segment, not yet anchored
  EXPECT_EQ(check.totals().violations, 0u);
  EXPECT_EQ(check.totals().interval_count, 1u);
}

TEST(IndependentCheck, TheMonitorStartedLateAnchorsOnTheFirstDeclarationItSees) {
  Plant plant;
  IndependentCheck check(256, 1e-3);
  for (std::uint64_t k = 0; k < 500; ++k) plant.state(k);  // before the monitor
  for (std::uint64_t k = 500; k < 510; ++k) check.addState(plant.state(k));
  const double work_at = plant.work;
  StorageDeclaration d = declare(505, 1.5);
  d.first_seq = 0;  // long gone
  check.addDeclaration(d);
  ASSERT_TRUE(check.anchored());
  EXPECT_NEAR(check.last().budget, 1.4, 1e-12);
  check.addState(plant.state(510));
  // what was delivered after state 505
  Plant replay;
  for (std::uint64_t k = 0; k <= 505; ++k) replay.state(k);
  const double w505 = replay.work;
  EXPECT_NEAR(check.last().work, plant.work - w505, 1e-12);
  (void)work_at;
  // [t500, t505] could not be checked
  ASSERT_EQ(check.totals().intervals.size(), 1u);
  EXPECT_DOUBLE_EQ(check.totals().intervals[0].first, 0.5);
  EXPECT_DOUBLE_EQ(check.totals().intervals[0].second, 0.505);
}

TEST(IndependentCheck, ThePlantsOwnDampingIsNotTheControllersWork) {
  IndependentCheck check(256, 1e-3);
  std::array<double, 1> q{0.0}, tau{50.0};
  check.addState({0, 0.0, 1, q.data(), tau.data(), true});
  check.addDeclaration(declare(0, 3.0));
  for (std::uint64_t k = 1; k <= 100; ++k) {
    q[0] = 1e-4 * static_cast<double>(k);
    check.addState({k, k * 1e-3, 1, q.data(), tau.data(), k > 50});
  }
  EXPECT_NEAR(check.last().work, 50 * 5e-3, 1e-12);  // only the controller's 50 steps
}

TEST(IndependentCheck, ALoweredEminWidensTheBudgetStaleStatesAreIgnored) {
  Plant plant;
  IndependentCheck check(256, 1e-3);
  check.addState(plant.state(0));
  check.addDeclaration(declare(0, 3.0));
  check.addState(plant.state(1));
  EXPECT_NEAR(check.last().budget, 2.9, 1e-12);
  check.addDeclaration(declare(1, 3.0, 3.0, 0.05));
  check.addDeclaration(declare(2, 3.0, 3.0, 0.5));  // raised again: the lowest counts
  check.addState(plant.state(2));
  EXPECT_NEAR(check.last().budget, 2.95, 1e-12);
  EXPECT_EQ(check.addState(plant.state(1)), nullptr);
  EXPECT_EQ(check.totals().stale, 1u);
}

}  // namespace
}  // namespace passid::passivity_monitor
