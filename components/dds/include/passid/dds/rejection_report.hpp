// Counts refused inputs of one kind and publishes them as Events without flooding the topic:
// the first at once, then at most one a second with the count since the last one.
#pragma once

#include <atomic>
#include <chrono>
#include <mutex>
#include <string>

#include "passid/dds/event_writer.hpp"

namespace passid::dds {

class RejectionReport {
 public:
  /// kind: the Event's kind ("command_rejected", "state_rejected").
  explicit RejectionReport(std::string kind) : kind_(std::move(kind)) {}

  /// Counts one refusal; publishes "<n> rejected (<total> in all), the latest: <problem>" (value:
  /// the total) when the last event is a second old or there was none. Thread-safe.
  void add(EventWriter& events, double t, const std::string& problem) {
    long unreported = 0;
    const long total = total_.fetch_add(1) + 1;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++unreported_;
      const auto now = std::chrono::steady_clock::now();
      if (total > 1 && now - reported_at_ < std::chrono::seconds(1)) return;
      reported_at_ = now;
      unreported = unreported_;
      unreported_ = 0;
    }
    events.publish(t, kind_,
                   std::to_string(unreported) + " rejected (" + std::to_string(total) +
                       " in all), the latest: " + problem,
                   static_cast<double>(total));
  }
  long total() const { return total_.load(); }  ///< refusals so far

 private:
  std::string kind_;
  std::atomic<long> total_{0};
  std::mutex mutex_;
  long unreported_ = 0;
  std::chrono::steady_clock::time_point reported_at_{};
};

}  // namespace passid::dds
