// The run recorder: DDS readers of the run's topics, CSV files at full rate, progress, run end.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "passid/cli/run_data.hpp"
#include "passid/cli/writer_gaps.hpp"
#include "passid/dds/participant.hpp"
#include "passid/dds/reader.hpp"
#include "passid_msgs/BatchesPubSubTypes.h"
#include "passid_msgs/RobotPubSubTypes.h"

namespace passid::msg {
class Event;
}
namespace passid::cli {

class TopicSink;

/// What the progress line shows (atomics written by the listeners).
struct RecorderProgress {
  bool any_state = false;
  double sim_time = 0.0;     ///< t of the last robot_state
  double wall_time = 0.0;    ///< [s] since the first robot_state
  double tank_energy = 0.0;  ///< of the last tank_state
  std::uint64_t states = 0;
};

/// Records robot_state, joint_command, tank_state, controller_status (from the reliable batch
/// topics robot_state_batch and controller_batch), passivity_report and events into
/// <topics_dir>/<topic>.csv, and the robot_description into
/// robot_description.json/.urdf (robot_description_file.hpp). The DDS listeners only copy samples
/// into preallocated rings (`capacity` samples per topic); one background thread writes the files.
class Recorder {
 public:
  Recorder(const dds::ParticipantOptions& options, const std::string& topics_dir,
           std::size_t capacity = 8192);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Publishes Event{source "recorder", kind "ready"} once each batch reader (robot_state_batch,
  /// controller_batch) has matched a writer: the sim waits for it
  /// before its first step, so nothing of the run is missed. Call until it returns true.
  bool readyOnceMatched();
  RecorderProgress progress() const;
  /// The first failed write to the run folder's topic files ("" while none).
  std::string writeError() const;
  /// The sim published "scenario_end".
  bool scenarioEnded() const { return scenario_end_.load(); }
  /// The sim time of the first "fell" event (or STATE_FALLEN flag), < 0 when none.
  double fellAt() const { return fell_at_.load(); }

  /// Stops the readers, writes what is queued, closes the files; returns the run's data.
  RecordedRun finish();

 private:
  void writerLoop();
  void onEvent(const msg::Event& e);
  void markFell(double t);

  std::unique_ptr<dds::Participant> participant_;
  std::vector<std::unique_ptr<TopicSink>> sinks_;  ///< robot_state .. controller_status, then
                                                   ///< passivity_report, events
  std::unique_ptr<dds::Reader<msg::RobotStateBatchPubSubType>> state_batches_;
  std::unique_ptr<dds::Reader<msg::ControllerBatchPubSubType>> controller_batches_;
  WriterGaps state_gaps_, controller_gaps_;  // per batch writer (listener threads)
  struct EventWriter;
  std::unique_ptr<EventWriter> events_;
  bool ready_sent_ = false;
  RecordedRun run_;
  std::thread writer_;
  std::atomic<bool> stop_{false}, finished_{false}, scenario_end_{false}, clock_started_{false};
  std::atomic<double> fell_at_{-1.0}, first_t_{0.0}, last_t_{0.0}, tank_energy_{0.0};
  std::atomic<long long> first_wall_ns_{0}, last_wall_ns_{0};
  std::atomic<std::uint64_t> states_{0};
  std::unique_ptr<dds::Reader<msg::RobotDescriptionPubSubType>> description_;
  std::atomic<bool> description_written_{false};
  mutable std::mutex description_error_mutex_;
  std::string description_error_;
};

}  // namespace passid::cli
