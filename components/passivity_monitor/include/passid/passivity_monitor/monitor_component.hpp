// The passivity monitor as a DDS component: matched samples in, reports, alarms, summary out.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "passid/dds/command_line.hpp"
#include "passid/dds/component.hpp"
#include "passid/dds/seq_gate.hpp"
#include "passid/passivity_monitor/consistency_check.hpp"
#include "passid/passivity_monitor/independent_check.hpp"
#include "passid/passivity_monitor/monitor_config.hpp"
#include "passid/passivity_monitor/report_schedule.hpp"
#include "passid/passivity_monitor/sample_matcher.hpp"

namespace passid::msg {
class RobotState;
class JointCommand;
class TankState;
}  // namespace passid::msg
namespace passid::passivity_monitor {

struct MonitorOptions {
  dds::ComponentOptions common;   ///< --config (required), --domain, --namespace ...
  std::vector<std::string> sets;  ///< --set key=value (only monitor.* apply)
  std::string summary_file;       ///< --summary FILE: JSON written at shutdown ("" = none)
};

/// The command-line options of passid-monitor (and of the monitor in passid-container).
void addMonitorOptions(CLI::App& app, MonitorOptions& options);

/// Reads robot_state_batch (the sim's states) and controller_batch (the controller's commands
/// and tanks); publishes passivity_report and events
/// (ready, passivity_alarm); parameters tolerance, independent_tolerance, tank_tolerance.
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
  void addState(const msg::RobotState& s);                 // under mutex_
  void addCommand(const msg::JointCommand& c);             // under mutex_
  void addTank(const msg::TankState& k);                   // under mutex_
  void onCycle(const CycleInput& in);                      // under mutex_
  void afterIndependent(std::uint64_t violations_before);  // under mutex_
  void publishReport(double t, std::uint64_t seq);
  void publishAlarm(const char* check, const char* what, double t, std::uint64_t seq, double value);
  void declareParameters();

  MonitorOptions options_;
  MonitorConfig config_;
  std::unique_ptr<Dds> dds_;
  std::unique_ptr<SampleMatcher> matcher_;
  ConsistencyCheck consistency_;
  std::unique_ptr<IndependentCheck> independent_;
  ReportSchedule schedule_;              // reports; the consistency check's alarms
  ReportSchedule independent_schedule_;  // the independent check's alarms
  std::mutex mutex_;                     // matcher_, balance_, schedule_, the writers' samples
  // a state, command or tank sample far ahead of its stream (a buggy peer's) is refused before
  // it reaches the checks: adopted, it would make every real sample after it stale (under mutex_)
  dds::SeqGate state_gate_, command_gate_, tank_gate_;
  std::atomic<bool> active_{false};
  std::atomic<double> last_t_{0.0};
  bool summarized_ = false;
};

}  // namespace passid::passivity_monitor
