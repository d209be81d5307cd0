// The control step performs no heap allocation in steady state (counting operator new).
#include <gtest/gtest.h>

#include "../allocation_counter.hpp"
#include "rigid_contact_plant.hpp"
#include "test_support.hpp"

namespace passid::wbc {
namespace {

TEST(StepAllocation, ForceScenarioStepDoesNotAllocate) {
  const dynamics::Model& m = testing::talos();
  const Eigen::VectorXd q0 = testing::halfSitting();
  auto c = buildControllerFromYaml(m, testing::controllerConfig(), q0);
  c->activateContact("hand", q0);
  c->setForceTaskActive("hand_force", true);
  dynamics::Vector6 ref = dynamics::Vector6::Zero();
  ref[2] = 10.0;
  c->forceTask("hand_force")->setReference(ref);
  testing::RigidContactPlant plant(m, q0,
                                   {"left_sole_link", "right_sole_link", "left_tool_tip_link"});
  for (int k = 0; k < 20; ++k) plant.step(c->step(k * 1e-3, plant.q(), plant.v()).tau, 1e-3);

  long allocations = 0;
  for (int k = 20; k < 220; ++k) {
    c->forceTask("hand_force")->setMeasurement(plant.contactForces().segment<6>(12));
    const ControllerOutput* out = nullptr;
    {
      passid::testing::AllocationWindow window;
      out = &c->step(k * 1e-3, plant.q(), plant.v());
      allocations += window.count();
    }
    ASSERT_EQ(out->status, StepStatus::Ok);
    plant.step(out->tau, 1e-3);  // the plant allocates; not counted
  }
  EXPECT_EQ(allocations, 0) << "heap allocations in 200 control steps";
  // The counter works: building a Data allocates.
  passid::testing::AllocationWindow window;
  { dynamics::Data other(m); }
  EXPECT_GT(window.count(), 0);
}

}  // namespace
}  // namespace passid::wbc
