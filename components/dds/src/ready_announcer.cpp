// ReadyAnnouncer: its own events writer and reader.
#include "passid/dds/ready_announcer.hpp"

#include "passid/dds/event_writer.hpp"
#include "passid/dds/reader.hpp"
#include "passid/dds/topics.hpp"
#include "passid_msgs/EventsPubSubTypes.h"

namespace passid::dds {

struct ReadyAnnouncer::Endpoints {
  std::unique_ptr<EventWriter> writer;
  std::unique_ptr<Reader<msg::EventPubSubType>> reader;
};

ReadyAnnouncer::ReadyAnnouncer(Participant& participant, std::string source,
                               std::chrono::milliseconds period)
    : source_(std::move(source)), period_(period), endpoints_(std::make_unique<Endpoints>()) {
  endpoints_->writer = std::make_unique<EventWriter>(participant, source_, false);
  endpoints_->reader = std::make_unique<Reader<msg::EventPubSubType>>(
      participant, topics::kEvents, topics::kEvents,
      [this](const msg::Event& e, const eprosima::fastdds::dds::SampleInfo&) {
        const std::string kind = e.kind().to_string();
        if (e.source().to_string() == "sim" && (kind == "started" || kind == "scenario_end"))
          started_ = true;
      });
  announce();
}

ReadyAnnouncer::~ReadyAnnouncer() {
  endpoints_.reset();
}

void ReadyAnnouncer::announce() {
  endpoints_->writer->publish(0.0, "ready");
  last_ = std::chrono::steady_clock::now();
}

void ReadyAnnouncer::tick() {
  if (started_) return;
  if (std::chrono::steady_clock::now() - last_ >= period_) announce();
}

}  // namespace passid::dds
