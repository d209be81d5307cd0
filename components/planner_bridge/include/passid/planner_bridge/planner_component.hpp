// The planner bridge component: publishes a scenario's references (its timeline as polynomial
// segments and events, ahead of time) and republishes validated external plans.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "passid/dds/command_line.hpp"
#include "passid/dds/component.hpp"
#include "passid/dds/ready_announcer.hpp"
#include "passid/planner_bridge/scenario.hpp"

namespace passid::msg {
class References;
}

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
  void onExternalPlan(const msg::References& part);
  void publishPlan(const std::vector<msg::References>& parts);

  PlannerOptions options_;
  Scenario scenario_;
  std::unique_ptr<Dds> dds_;
  std::unique_ptr<dds::ReadyAnnouncer> ready_;
  std::vector<std::string> known_tasks_;
  unsigned next_plan_id_ = 1;
  std::mutex mutex_;
};

}  // namespace passid::planner_bridge
