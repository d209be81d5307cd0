// The controller component: RobotState + References in, JointCommand + TankState + ControllerStatus
// out, one wbc::Controller step per state, on the DDS thread that delivers the state.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "passid/controller/gain_ramps.hpp"
#include "passid/dds/command_line.hpp"
#include "passid/dds/component.hpp"
#include "passid/dds/parameter_server.hpp"
#include "passid/dds/ready_announcer.hpp"
#include "passid/planner_bridge/force_contact_supervisor.hpp"
#include "passid/planner_bridge/scenario.hpp"
#include "passid/planner_bridge/scenario_controller.hpp"
#include "passid/wbc/controller.hpp"

namespace passid::msg {
class RobotState;
class References;
class RobotDescription;
}  // namespace passid::msg

namespace passid::controller {

struct ControllerOptions {
  dds::ComponentOptions common;
  std::vector<std::string> overrides;       ///< --set key=value (the scenario's)
  std::string wrist_sensor = "left_wrist";  ///< F/T sensor of the hand contact
  double start_timeout_s = 60.0;            ///< for the description and the plan
  double gain_ramp_s = 1.0;                 ///< runtime gain changes ramp over this time (passive)
};

void addControllerOptions(CLI::App& app, ControllerOptions& options);

class ControllerComponent : public dds::Component {
 public:
  explicit ControllerComponent(ControllerOptions options);
  ~ControllerComponent() override;

  long cycles() const { return cycles_.load(); }

 protected:
  void configure() override;
  void activate() override;
  void deactivate() override;
  void shutdown() override;
  bool spinOnce() override;

 private:
  struct Dds;
  friend void declareControllerParameters(ControllerComponent&, dds::ParameterServer&);
  void onState(const msg::RobotState& state);
  void onReferences(const msg::References& part);
  void build(const Eigen::VectorXd& q0);
  void adoptPlan();
  void publish(const msg::RobotState& state, const wbc::ControllerOutput& out);

  ControllerOptions options_;
  planner_bridge::Scenario scenario_;
  std::unique_ptr<dynamics::Model> model_;
  std::unique_ptr<wbc::Controller> controller_;
  std::unique_ptr<planner_bridge::ForceContactSupervisor> supervisor_;
  std::unique_ptr<Dds> dds_;
  std::unique_ptr<dds::ParameterServer> parameters_;
  std::unique_ptr<dds::ReadyAnnouncer> ready_;
  std::string wrist_frame_;
  int wrist_index_ = -1;
  std::vector<std::string> task_names_, contact_names_;
  const wbc::ComTask* com_task_ = nullptr;  // the "com" task of the current build, if any
  std::vector<const wbc::Contact*> contacts_;
  std::optional<planner_bridge::SoleTracker> soles_;  // of the current build
  GainRamps ramps_;  ///< runtime gain changes (README.md, "Runtime gain changes")

  Eigen::VectorXd q_, v_;
  long last_seq_ = -1;
  double last_t_ = -1e300;
  std::atomic<long> cycles_{0};
  std::atomic<bool> active_{false}, have_description_{false}, have_plan_{false};
  bool loss_reported_ = false;

  // plans from the planner (DDS thread) -> the control thread, adopted between cycles
  std::mutex plan_mutex_;
  std::unique_ptr<wbc::ReferenceTimeline> pending_plan_, current_plan_;
  bool adopted_ = false;  // the supervisor of the current build holds the current plan
  bool stepped_ = false;  // the current build has run a cycle (first_seq_ is its first)
  std::uint64_t first_seq_ = 0;
  Eigen::VectorXd q_initial_;
  unsigned plan_id_ = 0;
};

}  // namespace passid::controller
