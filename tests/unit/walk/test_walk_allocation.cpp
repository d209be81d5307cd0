// Real-time hygiene while walking: the timeline applied and the controller stepped allocate
// nothing, through lift-offs (contact releases, foot tasks on) and touch-downs (contacts added).
#include <gtest/gtest.h>

#include "../allocation_counter.hpp"
#include "passid/dynamics/data.hpp"
#include "passid/dynamics/urdf_loader.hpp"
#include "passid/inprocess/run_inprocess.hpp"
#include "passid/sim_bridge/plant.hpp"
#include "passid/sim_bridge/scenario_plant_config.hpp"

namespace passid::inprocess {
namespace {

TEST(WalkAllocation, WalkingCyclesAllocateNothing) {
  const scenario::Scenario s =
      scenario::loadScenario(std::string(PASSID_CONFIG_DIR) + "/scenarios/walk_20cm.yaml");
  sim_bridge::Plant plant(sim_bridge::scenarioPlantConfig(s));
  // the control cycle of the controller component, on the plan the planner makes
  Prepared built = prepare(s, plant);
  control::ControlCycle& cycle = *built.cycle;
  wbc::Controller* controller = &cycle.controller();
  const dynamics::Model& model = cycle.model();
  control::PlantState& state = cycle.state();
  long allocations = 0;
  int cycles = 0;
  // 5 s: the first shift, the first right step (release at 1.8 s, lift 2.0 s, touch-down
  // 3.2 s), the first left step (3.4-4.6 s) and the second right lift-off (4.8 s)
  while (plant.time() < 5.0) {
    const double t = plant.time();
    state.t = t;
    readPlantState(plant, state);
    {
      testing::AllocationWindow window;
      const wbc::ControllerOutput& out = cycle.update(state);  // adoption, supervisor, step
      allocations += window.count();  // from the first cycle on (Controller::prepare)
      ASSERT_EQ(out.status, wbc::StepStatus::Ok) << "t = " << t;
      plant.step(out.tau);  // (outside the window)
    }
    ++cycles;
  }
  EXPECT_EQ(allocations, 0) << "over " << cycles << " walking cycles";
  testing::AllocationWindow window;  // the counter works: building a Data allocates
  const dynamics::Data data(model);
  EXPECT_GT(window.count(), 0);
  // the schedule ran inside the windows: at 5 s the right foot swings again (lift-off 4.8 s)
  EXPECT_EQ(controller->contact("right_foot")->state(), wbc::Contact::State::Inactive);
  EXPECT_EQ(controller->contact("left_foot")->state(), wbc::Contact::State::Active);
  EXPECT_TRUE(controller->taskActive("right_foot_motion"));
}

}  // namespace
}  // namespace passid::inprocess
