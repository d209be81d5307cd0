// The passivity monitor as a DDS component: matched samples in, reports, alarms, summary out.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "passid/dds/command_line.hpp"
#include "passid/dds/component.hpp"
#include "passid/passivity_monitor/monitor_config.hpp"
#include "passid/passivity_monitor/passivity_balance.hpp"
#include "passid/passivity_monitor/report_schedule.hpp"
#include "passid/passivity_monitor/sample_matcher.hpp"

namespace passid::passivity_monitor {

struct MonitorOptions {
  dds::ComponentOptions common;   ///< --config (required), --domain, --namespace ...
  std::vector<std::string> sets;  ///< --set key=value (only monitor.* apply)
  std::string summary_file;       ///< --summary FILE: JSON written at shutdown ("" = none)
};

/// Reads robot_state, joint_command and tank_state; publishes passivity_report and events
/// (ready, passivity_alarm); parameters tolerance, energy_tolerance, tank_tolerance.
class MonitorComponent : public dds::Component {
 public:
  explicit MonitorComponent(MonitorOptions options);
  ~MonitorComponent() override;

 protected:
  void configure() override;
  void activate() override;
  void deactivate() override;
  void shutdown() override;
  bool spinOnce() override;

 private:
  struct Dds;
  void onCycle(const CycleInput& in);  // under mutex_
  void publishReport(const CycleResult& r);
  void publishAlarm(const CycleResult& r);
  void declareParameters();

  MonitorOptions options_;
  MonitorConfig config_;
  std::unique_ptr<Dds> dds_;
  std::unique_ptr<SampleMatcher> matcher_;
  PassivityBalance balance_;
  ReportSchedule schedule_;
  std::mutex mutex_;  // matcher_, balance_, schedule_, the writers' samples
  std::atomic<bool> active_{false};
  std::atomic<double> last_t_{0.0};
  bool summarized_ = false;
};

}  // namespace passid::passivity_monitor
