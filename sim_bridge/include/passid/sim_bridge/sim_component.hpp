// The sim bridge component: the Bullet plant of TALOS behind DDS (state out, command in), in
// lockstep or real-time mode, with the damping fallback on a missed command deadline.
#pragma once

#include <array>
#include <atomic>
#include <condition_variable>
#include <fastdds/rtps/common/GuidPrefix_t.hpp>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "passid/dds/command_line.hpp"
#include "passid/dds/component.hpp"
#include "passid/dds/rejection_report.hpp"
#include "passid/sim_bridge/arm_blend.hpp"
#include "passid/sim_bridge/plant.hpp"

namespace passid::sim_bridge {

using Clock = std::chrono::steady_clock;

struct SimOptions {
  dds::ComponentOptions common;
  std::vector<std::string> overrides;  ///< --set key=value (the scenario's)
  std::string mode = "lockstep";       ///< lockstep | realtime
  /// components whose "ready" event starts the loop; with "recorder" among them, also each
  /// other one's "recorder_matched" and this sim's robot_state writer matching the recorder
  std::vector<std::string> wait_for;
  double duration = -1.0;     ///< s of sim time; < 0: the scenario's
  double deadline_ms = 25.0;  ///< real time: command age that trips the damping mode
  double damping = 10.0;      ///< N.m.s/rad of the damping fallback torque
  /// real time: the controller's torque applies from the start; else the plant holds its
  /// posture until armed (parameter `armed`, `passid arm`). Lockstep runs are always armed.
  bool start_armed = false;
  double arm_ramp_s = 0.5;        ///< s of the arming blend at the start (parameter arm_ramp_s)
  double start_timeout_s = 60.0;  ///< for the ready events
  double lockstep_stall_s = 5.0;  ///< lockstep: a command this late raises deadline_missed
};

/// Adds the sim's options (common ones included) to a CLI11 app.
void addSimOptions(CLI::App& app, SimOptions& options);

class SimComponent : public dds::Component {
 public:
  explicit SimComponent(SimOptions options);
  ~SimComponent() override;

  /// Steps taken so far, and steps run in the damping mode.
  long steps() const { return steps_.load(); }

 protected:
  void configure() override;
  void activate() override;
  void deactivate() override;
  void shutdown() override;

 private:
  struct Dds;
  void declareParameters(dds::Participant& p);  // armed, arm_ramp_s
  void loop();
  bool waitForReady();
  void runLockstep();
  void runRealtime();
  void publishState(long seq);
  void afterStep();
  void onCommand(long seq, const double* tau, int nj);
  /// Why a received command cannot be applied ("" when it can): its joint count, or the first
  /// joint whose torque is non-finite or beyond the URDF effort limit (README.md).
  std::string commandProblem(long seq, const double* tau, int nj) const;
  /// Lockstep: the command for the current state arrived (on the DDS thread): step, publish.
  void lockstepStep();

  SimOptions options_;
  std::unique_ptr<Plant> plant_;
  std::unique_ptr<Dds> dds_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<long> steps_{0};
  double duration_ = 0.0;

  // the newest command (DDS thread -> loop thread)
  std::mutex command_mutex_;
  std::condition_variable command_cv_;
  long command_seq_ = -1;
  std::chrono::steady_clock::time_point command_time_{};
  Eigen::VectorXd command_tau_, tau_;
  // the hold while disarmed (PostureHold) and the posture it holds
  Eigen::VectorXd hold_tau_, hold_q_;
  ArmBlend arm_{true, 0.5};  // the loop thread's (real time) or the stepping thread's (lockstep)
  std::set<std::string> ready_, recorder_matched_;
  std::optional<eprosima::fastrtps::rtps::GuidPrefix_t> recorder_;  // its {recorder, ready}

  bool damping_ = false, fell_reported_ = false;

  // Lockstep runs on the command's DDS thread (one wake-up less per cycle than handing the
  // command to the loop thread); the loop thread starts it and watches for stalls.
  std::mutex step_mutex_;  // one step or re-publication at a time
  // the thread inside a step's or re-publication's state write (under step_mutex_): a command
  // it delivers to itself (intra-process) is taken by the loop of stepWhileCommanded
  std::atomic<std::thread::id> publishing_thread_{};
  /// Under step_mutex_: publishes state `publish_first` (>= 0) and steps while each state's
  /// command has come.
  void stepWhileCommanded(long publish_first = -1);
  bool stepOnce();  // one step if the command of lockstep_seq_ has come
  std::atomic<bool> lockstep_running_{false}, lockstep_done_{false};
  long lockstep_seq_ = 0;  // the state waiting for its command
  Clock::time_point published_at_{};
  std::vector<double> step_us_, wait_us_;  // preallocated timing records

  // Real time: when each of the last kPublishRing states was published (for the latency of the
  // command that answers it), and the steps taken without the command for the newest state.
  static constexpr int kPublishRing = 64;
  std::array<Clock::time_point, kPublishRing> publish_time_{};
  long realtime_published_ = -1;  // the newest published state (under command_mutex_)
  long late_commands_ = 0;        // real time: plant steps taken without their state's command
  // rejected commands (README.md, "Untrusted commands"), reported as command_rejected
  dds::RejectionReport rejected_{"command_rejected"};
  std::atomic<double> plant_time_{0.0};  // the plant's time after the last step (DDS thread)
  /// The run's timing as the sim saw it: an event `timing` (README.md), before scenario_end.
  void publishTiming();
  std::vector<std::pair<std::string, bool>> bodies_present_;
};

}  // namespace passid::sim_bridge
