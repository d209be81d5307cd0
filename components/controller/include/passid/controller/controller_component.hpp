// The controller component: a thin DDS adapter around control::ControlCycle (RobotState +
// References in, JointCommand + TankState + ControllerStatus out), on the state's DDS thread.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "passid/control/control_cycle.hpp"
#include "passid/dds/command_line.hpp"
#include "passid/dds/component.hpp"
#include "passid/dds/parameter_server.hpp"
#include "passid/dds/ready_announcer.hpp"
#include "passid/dds/rejection_report.hpp"
#include "passid/scenario/scenario.hpp"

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
  class Port;
  friend void declareControllerParameters(ControllerComponent&, dds::ParameterServer&);
  /// The ready announcer, the parameter service, then the readers (no callback runs past
  /// them), then the writers and the participant.
  void releaseEndpoints();
  void onState(const msg::RobotState& state);
  void onReferences(const msg::References& part);
  void publish(const msg::RobotState& state, const wbc::ControllerOutput& out);
  /// Why a state ahead of the last one (or the first) cannot be the plant's ("" when it can):
  /// seq and t against the stream so far at the plant's step (README.md, "Untrusted states").
  std::string implausibleState(std::uint64_t seq, double t,
                               std::chrono::steady_clock::time_point now) const;

  ControllerOptions options_;
  scenario::Scenario scenario_;
  std::unique_ptr<control::ControlCycle> cycle_;
  std::unique_ptr<Dds> dds_;
  std::unique_ptr<Port> port_;
  std::unique_ptr<dds::ParameterServer> parameters_;
  std::unique_ptr<dds::ReadyAnnouncer> ready_;

  long last_seq_ = -1;
  double last_t_ = 0.0;
  // the stream the controller follows (state DDS thread only): the plant's step (the
  // description's), the last adopted state's t and when it came; rejected states
  double plant_dt_ = 0.0, adopted_t_ = 0.0;
  std::chrono::steady_clock::time_point adopted_at_{};
  dds::RejectionReport rejected_{"state_rejected"};  // README.md, "Untrusted states"
  std::atomic<long> cycles_{0};
  std::atomic<bool> active_{false}, have_description_{false}, have_plan_{false};
  std::atomic<unsigned> plan_id_{0};
  control::CycleTelemetry telemetry_;
  std::mutex plan_mutex_;                  // onReferences (DDS thread) vs configure
  std::unique_ptr<wbc::Plan> first_plan_;  // received before the cycle exists
  std::uint64_t first_seq_ = 0;            // the seq of the current controller's first cycle
};

}  // namespace passid::controller
