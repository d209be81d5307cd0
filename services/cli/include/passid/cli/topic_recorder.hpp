// One recorded topic: a DDS reader feeding a bounded ring, drained into a CSV file off the
// listener.
#pragma once

#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "passid/cli/msg_csv.hpp"
#include "passid/cli/run_data.hpp"
#include "passid/cli/sample_ring.hpp"
#include "passid/dds/reader.hpp"

namespace passid::cli {

/// The part of a recorded topic the recorder's writer thread drives.
class TopicSink {
 public:
  virtual ~TopicSink() = default;
  /// Writes every queued sample (writer thread); returns how many.
  virtual std::size_t drain() = 0;
  /// Deletes the reader: no sample arrives after this returns.
  virtual void stopReading() = 0;
  /// Writes the header if no sample came, flushes and closes the file.
  virtual void close() = 0;
  virtual TopicStats stats() const = 0;
  /// Writers the reader has matched (0 once reading stopped).
  virtual int matchedWriters() const = 0;
};

template <class PST>
class TopicRecorder : public TopicSink {
 public:
  using Sample = typename PST::type;
  using Hook = std::function<void(const Sample&)>;

  /// on_receive runs on the DDS listener thread (keep it to a few atomics); on_record on the
  /// writer thread with each sample written. `seq_of` (optional) gives the sample's seq for the
  /// gap count.
  TopicRecorder(dds::Participant& participant, const std::string& topic, const std::string& profile,
                const std::string& path, std::size_t capacity, const Sample& prototype,
                Hook on_receive, Hook on_record,
                std::function<std::uint64_t(const Sample&)> seq_of = {})
      : ring_(capacity, prototype),
        on_receive_(std::move(on_receive)),
        on_record_(std::move(on_record)),
        seq_of_(std::move(seq_of)) {
    stats_.topic = topic;
    stats_.file = path;
    file_ = std::fopen(path.c_str(), "w");
    if (file_ == nullptr) throw std::runtime_error("recorder: cannot write " + path);
    std::setvbuf(file_, nullptr, _IOFBF, 1 << 20);
    line_.reserve(8192);
    reader_ = std::make_unique<dds::Reader<PST>>(
        participant, topic, profile,
        [this](const Sample& s, const eprosima::fastdds::dds::SampleInfo&) {
          if (on_receive_) on_receive_(s);
          ring_.push(s);
        });
  }
  ~TopicRecorder() override {
    reader_.reset();
    if (file_ != nullptr) std::fclose(file_);
  }

  std::size_t drain() override {
    return ring_.drain([this](const Sample& s) {
      if (!first_) {
        first_ = s;
        writeLine(csvHeader(s));
      }
      if (seq_of_) {
        const std::uint64_t seq = seq_of_(s);
        if (have_seq_ && seq > last_seq_ + 1) stats_.seq_gaps += seq - last_seq_ - 1;
        if (have_seq_ && seq <= last_seq_) ++stats_.repeated;  // re-sent (lockstep) or stale
        if (!have_seq_ || seq > last_seq_) last_seq_ = seq;
        have_seq_ = true;
      }
      line_.clear();
      appendCsvRow(line_, s, *first_);
      writeLine(line_);
      ++stats_.written;
      if (on_record_) on_record_(s);
    });
  }
  void stopReading() override { reader_.reset(); }
  int matchedWriters() const override { return reader_ ? reader_->matched() : 0; }
  void close() override {
    if (file_ == nullptr) return;
    if (!first_) writeLine(csvHeader(Sample{}));
    std::fclose(file_);
    file_ = nullptr;
  }
  TopicStats stats() const override {
    TopicStats s = stats_;
    s.received = ring_.pushed() + ring_.dropped();
    s.dropped = ring_.dropped();
    return s;
  }

 private:
  void writeLine(const std::string& text) {
    std::fwrite(text.data(), 1, text.size(), file_);
    std::fputc('\n', file_);
  }

  SampleRing<Sample> ring_;
  Hook on_receive_, on_record_;
  std::function<std::uint64_t(const Sample&)> seq_of_;
  std::unique_ptr<dds::Reader<PST>> reader_;
  std::FILE* file_ = nullptr;
  std::string line_;
  std::optional<Sample> first_;
  TopicStats stats_;
  std::uint64_t last_seq_ = 0;
  bool have_seq_ = false;
};

}  // namespace passid::cli
