// The planner bridge component: publishes a scenario's references (its timeline as polynomial
// segments and events, ahead of time) and republishes validated external plans: generic ones
// (References on external_plan) and, in a walk scenario, walks (WalkPlanRequest on
// external_walk_plan).
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "passid/dds/command_line.hpp"
#include "passid/dds/component.hpp"
#include "passid/dds/ready_announcer.hpp"
#include "passid/scenario/scenario.hpp"

namespace passid::msg {
class References;
class WalkPlanRequest;
}  // namespace passid::msg

namespace passid::planner_bridge {

struct PlannerOptions {
  dds::ComponentOptions common;
  std::vector<std::string> overrides;
  double start_timeout_s = 60.0;
};

void addPlannerOptions(CLI::App& app, PlannerOptions& options);

class PlannerComponent : public dds::Component {
 public:
  explicit PlannerComponent(PlannerOptions options);
  ~PlannerComponent() override;

 protected:
  void configure() override;
  void activate() override;
  void deactivate() override;
  void shutdown() override;
  bool spinOnce() override;

 private:
  struct Dds;
  struct Walk;
  void onExternalPlan(const msg::References& part);
  void onExternalWalkPlan(const msg::WalkPlanRequest& request);
  /// Checks and publishes a walk plan request at sim time `now` (mutex_ held).
  void handleWalkPlan(const msg::WalkPlanRequest& request, double now);
  /// The sim time from a robot_state reader made for the occasion (0 when none comes within
  /// `wait`: the sim has not started): the planner does not follow the 1 kHz topic.
  double readSimTime(std::chrono::milliseconds wait);
  void publishPlan(const std::vector<msg::References>& parts);

  PlannerOptions options_;
  scenario::Scenario scenario_;
  std::unique_ptr<Dds> dds_;
  std::unique_ptr<Walk> walk_;  ///< a walk scenario's settings and initial soles, else null
  std::unique_ptr<dds::ReadyAnnouncer> ready_;
  std::vector<std::string> known_tasks_;
  unsigned next_plan_id_ = 1;
  std::mutex mutex_;  // held by publishPlan's callers once the external readers exist
  std::vector<msg::References> last_plan_;  // the plan in force, sent again until the sim starts
  std::chrono::steady_clock::time_point last_publish_;
  std::vector<msg::WalkPlanRequest> pending_walks_;  // received, handled by spinOnce (mutex_)
};

}  // namespace passid::planner_bridge
