// BatchSlots (components/dds/batch_slots.hpp): a batch message's sequence filled one sample per
// cycle and emptied, in order, and with no heap allocation once each pooled element has held a
// sample as large (the controller's ControllerStatus batch, whose task names are vectors).
#include <gtest/gtest.h>

#include "../allocation_counter.hpp"
#include "passid/dds/batch_slots.hpp"
#include "passid_msgs/BatchesPubSubTypes.h"

namespace pd = passid::dds;
namespace pm = passid::msg;

namespace {

pm::ControllerStatus status(std::uint64_t seq) {
  pm::ControllerStatus s;
  s.seq(seq);
  s.active_tasks({"com", "posture", "left_foot", "right_foot", "hand_motion"});
  s.active_contacts({"left_foot", "right_foot"});
  return s;
}

}  // namespace

TEST(BatchSlots, FillsInOrderUpToItsCapacityAndEmptiesAgain) {
  pm::ControllerBatch batch;
  pd::BatchSlots<pm::ControllerStatus> slots(batch.statuses(), 10, pm::ControllerStatus{});
  for (std::uint64_t k = 0; k < 10; ++k) EXPECT_TRUE(slots.append(status(k)));
  EXPECT_TRUE(slots.full());
  EXPECT_FALSE(slots.append(status(10)));  // full: nothing done
  ASSERT_EQ(batch.statuses().size(), 10u);
  for (std::uint64_t k = 0; k < 10; ++k) {
    EXPECT_EQ(batch.statuses()[k].seq(), k);
    EXPECT_EQ(batch.statuses()[k].active_tasks().size(), 5u);
    EXPECT_EQ(batch.statuses()[k].active_contacts()[1].to_string(), "right_foot");
  }
  slots.clear();
  EXPECT_EQ(slots.size(), 0u);
  EXPECT_TRUE(batch.statuses().empty());
  EXPECT_TRUE(slots.append(status(42)));
  EXPECT_EQ(batch.statuses()[0].seq(), 42u);
  EXPECT_EQ(batch.statuses()[0].active_tasks()[4].to_string(), "hand_motion");
}

TEST(BatchSlots, AppendAndClearAllocateNothingOnceWarm) {
  pm::ControllerBatch batch;
  pd::BatchSlots<pm::ControllerStatus> statuses(batch.statuses(), 10, pm::ControllerStatus{});
  pm::RobotStateBatch state_batch;
  pd::BatchSlots<pm::RobotState> states(state_batch.states(), 10, pm::RobotState{});
  const pm::ControllerStatus sample = status(7);
  const pm::RobotState state;
  for (int k = 0; k < 10; ++k) statuses.append(sample);  // each pooled element gets its buffers
  statuses.clear();
  long allocations = 0;
  {
    passid::testing::AllocationWindow window;
    for (int round = 0; round < 100; ++round) {
      for (int k = 0; k < 10; ++k) {
        statuses.append(sample);
        states.append(state);
      }
      statuses.clear();
      states.clear();
    }
    allocations = window.count();
  }
  EXPECT_EQ(allocations, 0);
}
