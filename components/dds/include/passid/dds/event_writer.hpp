// Publishes one component's Events on the events topic (source fixed) and logs them to stderr.
#pragma once

#include <memory>
#include <string>

#include "passid/dds/participant.hpp"

namespace passid::dds {

class EventWriter {
 public:
  /// log: also print "passid-<source>: t=<t> <kind>: <text>" (never for "ready").
  EventWriter(Participant& participant, std::string source, bool log = true);
  /// Waits (up to 500 ms) until the matched readers acknowledged the events: a component that
  /// exits right after its last event (the sim's scenario_end) must not take it along.
  ~EventWriter();
  EventWriter(const EventWriter&) = delete;
  EventWriter& operator=(const EventWriter&) = delete;

  /// Thread-safe (DDS writes are); text is cut to the IDL bound of 255 characters.
  void publish(double t, const std::string& kind, const std::string& text = "", double value = 0.0);

 private:
  struct Impl;
  std::string source_;
  bool log_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace passid::dds
