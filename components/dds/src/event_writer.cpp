// EventWriter: one Writer<Event> with the component's source name.
#include "passid/dds/event_writer.hpp"

#include <iostream>

#include "passid/dds/topics.hpp"
#include "passid/dds/writer.hpp"
#include "passid_msgs/EventsPubSubTypes.h"

namespace passid::dds {

struct EventWriter::Impl {
  Writer<msg::EventPubSubType> writer;
  Impl(Participant& p) : writer(p, topics::kEvents, topics::kEvents) {}
};

EventWriter::EventWriter(Participant& participant, std::string source, bool log)
    : source_(std::move(source)), log_(log), impl_(std::make_unique<Impl>(participant)) {}

EventWriter::~EventWriter() {
  impl_->writer.waitForAcknowledgments(std::chrono::milliseconds(500));
}

void EventWriter::publish(double t, const std::string& kind, const std::string& text,
                          double value) {
  msg::Event e;
  e.t(t);
  e.source(source_);
  e.kind(kind);
  e.text(text.substr(0, 255));
  e.value(value);
  impl_->writer.write(e);
  if (log_ && kind != "ready")
    std::cerr << "passid-" << source_ << ": t=" << t << " " << kind << (text.empty() ? "" : ": ")
              << text << "\n";
}

}  // namespace passid::dds
