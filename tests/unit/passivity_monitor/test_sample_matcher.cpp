// SampleMatcher: parts in any order are matched by seq; a missing partner is counted.
#include <gtest/gtest.h>

#include <vector>

#include "passid/passivity_monitor/sample_matcher.hpp"
#include "synthetic_run.hpp"

namespace passid::passivity_monitor {
namespace {

struct Collected {
  std::vector<std::uint64_t> seqs;
  std::vector<double> tau0;
  void operator()(const CycleInput& in) {
    seqs.push_back(in.seq);
    tau0.push_back(in.tau[0]);
  }
};

void addAll(SampleMatcher& m, std::uint64_t seq, Collected& c, unsigned parts = 7) {
  const double v[2] = {0.1 * seq, 0.2};
  const double tau[2] = {static_cast<double>(seq), 1.0};
  if (parts & 1) m.addState(seq, 1e-3 * seq, 2, v, c);
  if (parts & 2) m.addCommand(seq, 2, tau, c);
  if (parts & 4) m.addTank(seq, TankSample{}, c);
}

TEST(SampleMatcher, InterleavedPartsAreMatchedInSeqOrder) {
  SampleMatcher m(16);
  Collected c;
  const double v[2] = {1.0, 2.0}, tau[2] = {3.0, 4.0};
  // seq 1 completes before seq 0: it waits for it
  m.addTank(0, TankSample{}, c);
  m.addState(1, 1e-3, 2, v, c);
  m.addCommand(1, 2, tau, c);
  m.addTank(1, TankSample{}, c);
  EXPECT_TRUE(c.seqs.empty());
  m.addCommand(0, 2, tau, c);
  m.addState(0, 0.0, 2, v, c);
  ASSERT_EQ(c.seqs.size(), 2u);
  EXPECT_EQ(c.seqs[0], 0u);
  EXPECT_EQ(c.seqs[1], 1u);
  EXPECT_EQ(m.missing(), 0u);
}

TEST(SampleMatcher, MissingPartnerIsCountedNotGuessed) {
  SampleMatcher m(8);
  Collected c;
  addAll(m, 0, c);
  addAll(m, 1, c, 1 | 2);  // no TankState for seq 1
  for (std::uint64_t s = 2; s < 20; ++s) addAll(m, s, c);
  // seq 1 blocks until the ring must make room for seq 9, then it is missing
  EXPECT_EQ(m.missing(), 1u);
  ASSERT_EQ(c.seqs.size(), 19u);
  EXPECT_EQ(c.seqs[0], 0u);
  EXPECT_EQ(c.seqs[1], 2u);
  for (std::size_t i = 0; i < c.seqs.size(); ++i)
    EXPECT_DOUBLE_EQ(c.tau0[i], static_cast<double>(c.seqs[i]));  // never another seq's torque
  // a late part of seq 1 is stale, not matched
  const double tau[2] = {1.0, 1.0};
  m.addTank(1, TankSample{}, c);
  m.addCommand(1, 2, tau, c);
  EXPECT_EQ(m.stale(), 2u);
  EXPECT_EQ(c.seqs.size(), 19u);
}

TEST(SampleMatcher, FinishSeparatesMissingFromInFlight) {
  SampleMatcher m(64);
  Collected c;
  addAll(m, 0, c);
  addAll(m, 1, c, 1);  // only the state: missing (seq 2 completed after it)
  addAll(m, 2, c);
  addAll(m, 3, c, 1 | 2);  // still in flight at the end
  EXPECT_EQ(c.seqs.size(), 1u);
  m.finish(c);
  EXPECT_EQ(c.seqs.size(), 2u);
  EXPECT_EQ(m.missing(), 1u);
  EXPECT_EQ(m.pendingAtEnd(), 1u);
}

TEST(SampleMatcher, GapsInsideTheRangeAreMissingAndSizesAreChecked) {
  SampleMatcher m(4);
  Collected c;
  addAll(m, 10, c);
  addAll(m, 12, c);  // nothing at all for 11
  EXPECT_EQ(c.seqs.size(), 1u);
  for (std::uint64_t s = 13; s < 16; ++s) addAll(m, s, c);
  EXPECT_EQ(m.missing(), 1u);
  EXPECT_EQ(c.seqs.size(), 5u);
  const double v[3] = {0.0, 0.0, 0.0};
  m.addState(16, 0.016, 2, v, c);
  m.addCommand(16, 3, v, c);  // 3 torques for 2 rates
  m.addTank(16, TankSample{}, c);
  EXPECT_EQ(m.invalid(), 1u);
  EXPECT_EQ(c.seqs.size(), 5u);
}

TEST(SampleMatcher, AnEarlierStartIsAcceptedBeforeAnythingWasMatched) {
  SampleMatcher m(16);
  Collected c;
  const double v[2] = {0.0, 0.0};
  m.addTank(5, TankSample{}, c);  // the tank of seq 5 overtakes the state of seq 4
  addAll(m, 4, c);
  addAll(m, 5, c, 1 | 2);
  ASSERT_EQ(c.seqs.size(), 2u);
  EXPECT_EQ(c.seqs[0], 4u);
  EXPECT_EQ(m.stale(), 0u);
  m.addState(3, 0.0, 2, v, c);
  EXPECT_EQ(m.stale(), 1u);
}

TEST(SampleMatcher, BadCapacityIsRefused) {
  EXPECT_THROW(SampleMatcher(1), std::invalid_argument);
}

}  // namespace
}  // namespace passid::passivity_monitor
