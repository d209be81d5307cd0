// Announces a component's "ready" event until the sim says it started: a transient-local sample
// can still miss a reader that matched a moment ago, so the announcement is repeated.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <string>

#include "passid/dds/participant.hpp"

namespace passid::msg {
class Event;
}

namespace passid::dds {

template <class PST>
class Reader;
template <class PST>
class Writer;

class ReadyAnnouncer {
 public:
  /// Publishes Event{source, "ready"} at once and, from tick(), every `period` until an Event
  /// {sim, started} (or {sim, scenario_end}) arrives.
  ReadyAnnouncer(Participant& participant, std::string source,
                 std::chrono::milliseconds period = std::chrono::milliseconds(500));
  ~ReadyAnnouncer();
  /// Call at a low rate (the component's spinOnce); cheap when done.
  void tick();
  bool simStarted() const { return started_.load(); }

 private:
  struct Endpoints;
  void announce();
  std::string source_;
  std::chrono::milliseconds period_;
  std::chrono::steady_clock::time_point last_;
  std::atomic<bool> started_{false};
  std::unique_ptr<Endpoints> endpoints_;
};

}  // namespace passid::dds
