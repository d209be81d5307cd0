// Real-time hygiene while walking: the timeline applied and the controller stepped allocate
// nothing, through lift-offs (contact releases, foot tasks on) and touch-downs (contacts added).
#include <gtest/gtest.h>

#include "../allocation_counter.hpp"
#include "passid/sim_bridge/scenario_plant_config.hpp"
#include "passid/dynamics/data.hpp"
#include "passid/dynamics/urdf_loader.hpp"
#include "passid/inprocess/run_inprocess.hpp"
#include "passid/control/scenario_controller.hpp"
#include "passid/sim_bridge/plant.hpp"

namespace passid::inprocess {
namespace {

TEST(WalkAllocation, WalkingCyclesAllocateNothing) {
  const scenario::Scenario s = scenario::loadScenario(std::string(PASSID_CONFIG_DIR) + "/scenarios/walk_20cm.yaml");
  sim_bridge::Plant plant(sim_bridge::scenarioPlantConfig(s));
  const dynamics::Model model = dynamics::buildModelFromUrdfFile(plant.config().urdf);
  const Eigen::VectorXd q0 = plant.q();
  control::ScenarioController built = control::buildScenarioController(s, model, q0, "wrist_left_ft_link");
  wbc::Controller* controller = built.controller.get();
  control::ForceContactSupervisor& supervisor = *built.supervisor;
  Eigen::VectorXd q(model.nq), v(model.nv);
  const dynamics::Vector6 no_wrench = dynamics::Vector6::Zero();
  long allocations = 0;
  int cycles = 0;
  // 5 s: the first shift, the first right step (release at 1.8 s, lift 2.0 s, touch-down
  // 3.2 s), the first left step (3.4-4.6 s) and the second right lift-off (4.8 s)
  while (plant.time() < 5.0) {
    const double t = plant.time();
    readControllerState(plant, q, v);
    {
      testing::AllocationWindow window;
      supervisor.update(t, q, v, no_wrench);
      const wbc::ControllerOutput& out = controller->step(t, q, v);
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
