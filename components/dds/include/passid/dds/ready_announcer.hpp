// Announces a component's "ready" event until the sim says it started (a transient-local sample
// can still miss a reader that matched a moment ago, so the announcement is repeated), and its
// "recorder_matched" once its telemetry writers send to the recorder of the run.
#pragma once

#include <atomic>
#include <chrono>
#include <fastdds/rtps/common/GuidPrefix_t.hpp>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "passid/dds/participant.hpp"
#include "passid/dds/writer.hpp"

namespace passid::msg {
class Event;
}
namespace eprosima::fastdds::dds {
class SampleInfo;
}

namespace passid::dds {

template <class PST>
class Reader;

/// The participant of the run's recorder when `e` is its {recorder, ready} event (its readers
/// matched every 1 kHz writer), else nothing.
std::optional<eprosima::fastrtps::rtps::GuidPrefix_t> recorderOf(
    const msg::Event& e, const eprosima::fastdds::dds::SampleInfo& info);

class ReadyAnnouncer {
 public:
  /// Publishes Event{source, "ready"} at once and, from tick(), every `period` until an Event
  /// {sim, started} (or {sim, scenario_end}) arrives.
  ReadyAnnouncer(Participant& participant, std::string source,
                 std::chrono::milliseconds period = std::chrono::milliseconds(500));
  ~ReadyAnnouncer();
  /// A writer the recorder records: once the recorder said it is ready, tick() publishes
  /// Event{source, "recorder_matched"} (repeated like "ready") when every tracked writer has
  /// matched a reader of the recorder's participant. The recorder's readers matching the writers
  /// is not enough: a writer that learns of the recorder later drops what it writes meanwhile,
  /// so a lockstep sim given "recorder" to wait for also waits for these. The writer must
  /// outlive this announcer.
  template <class PST>
  void track(const Writer<PST>& writer) {
    tracked_.push_back([&writer](const eprosima::fastrtps::rtps::GuidPrefix_t& p) {
      return writer.matchedReaderOf(p);
    });
  }
  /// Call at a low rate (the component's spinOnce); cheap when done.
  void tick();
  bool simStarted() const { return started_.load(); }

 private:
  struct Endpoints;
  void announce();
  bool trackedWritersMatchTheRecorder();
  std::string source_;
  std::chrono::milliseconds period_;
  std::chrono::steady_clock::time_point last_, last_matched_;
  bool matched_sent_ = false;
  std::atomic<bool> started_{false};
  std::vector<std::function<bool(const eprosima::fastrtps::rtps::GuidPrefix_t&)>> tracked_;
  std::mutex recorder_mutex_;
  std::optional<eprosima::fastrtps::rtps::GuidPrefix_t> recorder_;  // from the listener thread
  std::unique_ptr<Endpoints> endpoints_;
};

}  // namespace passid::dds
