// ReadyAnnouncer: its own events writer and reader.
#include "passid/dds/ready_announcer.hpp"

#include "passid/dds/event_writer.hpp"
#include "passid/dds/reader.hpp"
#include "passid/dds/topics.hpp"
#include "passid_msgs/EventsPubSubTypes.h"

namespace passid::dds {

std::optional<eprosima::fastrtps::rtps::GuidPrefix_t> recorderOf(
    const msg::Event& e, const eprosima::fastdds::dds::SampleInfo& info) {
  if (e.source().to_string() != "recorder" || e.kind().to_string() != "ready") return {};
  return info.sample_identity.writer_guid().guidPrefix;
}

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
      [this](const msg::Event& e, const eprosima::fastdds::dds::SampleInfo& info) {
        const std::string kind = e.kind().to_string();
        if (e.source().to_string() == "sim" && (kind == "started" || kind == "scenario_end"))
          started_ = true;
        if (const auto recorder = recorderOf(e, info)) {
          std::lock_guard<std::mutex> lock(recorder_mutex_);
          recorder_ = recorder;
        }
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

bool ReadyAnnouncer::trackedWritersMatchTheRecorder() {
  std::optional<eprosima::fastrtps::rtps::GuidPrefix_t> recorder;
  {
    std::lock_guard<std::mutex> lock(recorder_mutex_);
    recorder = recorder_;
  }
  if (!recorder) return false;
  for (const auto& matched : tracked_)
    if (!matched(*recorder)) return false;
  return true;
}

void ReadyAnnouncer::tick() {
  if (started_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ >= period_) announce();
  if ((!matched_sent_ || now - last_matched_ >= period_) && trackedWritersMatchTheRecorder()) {
    endpoints_->writer->publish(0.0, "recorder_matched");
    matched_sent_ = true;
    last_matched_ = now;
  }
}

}  // namespace passid::dds
