// One recorded topic: a DDS reader (or a batch's reader) feeding a bounded ring, drained into a
// CSV file off the listener.
#pragma once

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>

#include "passid/cli/msg_csv.hpp"
#include "passid/cli/run_data.hpp"
#include "passid/cli/sample_ring.hpp"
#include "passid/cli/writer_gaps.hpp"
#include "passid/dds/reader.hpp"
#include "passid/dds/seq_gate.hpp"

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
  /// The first failed write to the topic's files ("" while none): errno's text, at once.
  virtual std::string writeError() const = 0;
};

template <class PST>
class TopicRecorder : public TopicSink {
 public:
  using Sample = typename PST::type;
  using Hook = std::function<void(const Sample&)>;

  /// Why a sample is not data (e.g. a non-finite field), or nullptr when it is.
  using Check = std::function<const char*(const Sample&)>;

  /// on_receive runs on the DDS listener thread (keep it to a few atomics); on_record on the
  /// writer thread with each sample written. `seq_of` (optional) gives the sample's seq for the
  /// gap count; `check` (optional) keeps invalid samples out of the data. Invalid and
  /// implausible samples go to <path without .csv>.rejected.csv with the reason, counted.
  TopicRecorder(dds::Participant& participant, const std::string& topic, const std::string& profile,
                const std::string& path, std::size_t capacity, const Sample& prototype,
                Hook on_receive, Hook on_record,
                std::function<std::uint64_t(const Sample&)> seq_of = {}, Check check = {})
      : TopicRecorder(topic, path, capacity, prototype, std::move(on_receive), std::move(on_record),
                      std::move(seq_of), std::move(check)) {
    reader_ = std::make_unique<dds::Reader<PST>>(
        participant, topic, profile,
        [this](const Sample& s, const eprosima::fastdds::dds::SampleInfo& info) {
          countWriterSequence(info);
          offer(s);
        });
  }
  /// The same, fed by offer() from the reader of a batch topic that carries the topic's samples
  /// (idl/Batches.idl) instead of a reader of its own.
  TopicRecorder(const std::string& topic, const std::string& path, std::size_t capacity,
                const Sample& prototype, Hook on_receive, Hook on_record,
                std::function<std::uint64_t(const Sample&)> seq_of = {}, Check check = {})
      : ring_(capacity, prototype),
        rejected_(kRejectedCapacity, Rejected{prototype, nullptr}),
        on_receive_(std::move(on_receive)),
        on_record_(std::move(on_record)),
        seq_of_(std::move(seq_of)),
        check_(std::move(check)) {
    stats_.topic = topic;
    stats_.file = path;
    rejected_path_ = path.substr(0, path.size() - (path.size() > 4 ? 4 : 0)) + ".rejected.csv";
    file_ = std::fopen(path.c_str(), "w");
    if (file_ == nullptr) throw std::runtime_error("recorder: cannot write " + path);
    std::setvbuf(file_, nullptr, _IOFBF, 1 << 20);
    line_.reserve(8192);
  }
  ~TopicRecorder() override {
    reader_.reset();
    if (file_ != nullptr) std::fclose(file_);
    if (rejected_file_ != nullptr) std::fclose(rejected_file_);
  }

  /// A received sample (the listener thread): kept out of the data if invalid or implausible,
  /// queued for the file otherwise.
  void offer(const Sample& s) {
    if (const char* why = reject(s)) {
      rejected_.push(Rejected{s, why});
      return;
    }
    if (on_receive_) on_receive_(s);
    ring_.push(s);
  }
  /// Samples a writer sent that never reached the recorder (a batch's gap: WriterGaps).
  void addLost(std::uint64_t n) { lost_.fetch_add(n); }

  std::size_t drain() override {
    rejected_.drain([this](const Rejected& r) {
      if (rejected_file_ == nullptr) {
        rejected_file_ = std::fopen(rejected_path_.c_str(), "w");
        if (rejected_file_ == nullptr) return noteError(rejected_path_);
        line_ = "reason," + csvHeader(r.sample);
        writeLine(rejected_file_, rejected_path_, line_);
      }
      line_.assign(r.why).push_back(',');
      appendCsvRow(line_, r.sample, first_ ? *first_ : r.sample);
      writeLine(rejected_file_, rejected_path_, line_);
    });
    return ring_.drain([this](const Sample& s) {
      if (!first_) {
        first_ = s;
        writeLine(file_, stats_.file, csvHeader(s));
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
      writeLine(file_, stats_.file, line_);
      ++stats_.written;
      if (on_record_) on_record_(s);
    });
  }
  void stopReading() override { reader_.reset(); }
  void close() override {
    if (file_ == nullptr) return;
    if (!first_) writeLine(file_, stats_.file, csvHeader(Sample{}));
    if (std::fclose(file_) != 0) noteError(stats_.file);
    file_ = nullptr;
    if (rejected_file_ != nullptr && std::fclose(rejected_file_) != 0) noteError(rejected_path_);
    rejected_file_ = nullptr;
  }
  TopicStats stats() const override {
    TopicStats s = stats_;
    s.received = ring_.pushed() + ring_.dropped() + rejected_.pushed() + rejected_.dropped();
    s.dropped = ring_.dropped() + rejected_.dropped();
    s.lost = lost_.load();
    s.invalid = invalid_.load();
    s.implausible = implausible_.load();
    s.rejected_file = rejected_.pushed() > 0 ? rejected_path_ : "";
    return s;
  }
  std::string writeError() const override {
    std::lock_guard<std::mutex> lock(error_mutex_);
    return write_error_;
  }

 private:
  struct Rejected {
    Sample sample;
    const char* why;
  };
  static constexpr std::size_t kRejectedCapacity = 256;

  /// Gaps in the writer's own sequence numbers (from 1): samples it wrote that never reached
  /// this reader (lost), told apart from seqs the writer never sent (a gap in the sample's seq
  /// alone); what a writer wrote before its first sample that reached this reader included (a
  /// writer that matched the reader late: Fast DDS's own lost count starts at the first sample).
  void countWriterSequence(const eprosima::fastdds::dds::SampleInfo& info) {
    const std::int64_t sn = info.sample_identity.sequence_number().to64long();
    if (sn >= 1)
      lost_.fetch_add(
          gaps_.arrived(info.sample_identity.writer_guid(), static_cast<std::uint64_t>(sn - 1), 1));
  }
  /// The reason a sample is kept out of the data (listener thread), nullptr for data.
  const char* reject(const Sample& s) {
    if (check_) {
      if (const char* why = check_(s)) {
        invalid_.fetch_add(1);
        return why;
      }
    }
    if (seq_of_ && !seq_gate_.accept(seq_of_(s))) {  // more than dds::kMaxSeqJump ahead
      implausible_.fetch_add(1);
      return "seq jump";
    }
    return nullptr;
  }
  void writeLine(std::FILE* file, const std::string& path, const std::string& text) {
    if (file == nullptr) return;
    if (std::fwrite(text.data(), 1, text.size(), file) != text.size() ||
        std::fputc('\n', file) == EOF || std::ferror(file))
      noteError(path);
  }
  void noteError(const std::string& path) {
    const int e = errno;
    std::lock_guard<std::mutex> lock(error_mutex_);
    if (write_error_.empty()) write_error_ = path + ": " + std::strerror(e);
  }

  SampleRing<Sample> ring_;
  SampleRing<Rejected> rejected_;
  Hook on_receive_, on_record_;
  std::function<std::uint64_t(const Sample&)> seq_of_;
  Check check_;
  std::unique_ptr<dds::Reader<PST>> reader_;
  std::FILE* file_ = nullptr;
  std::FILE* rejected_file_ = nullptr;
  std::string rejected_path_;
  WriterGaps gaps_;  // listener thread only
  std::atomic<std::uint64_t> lost_{0}, invalid_{0}, implausible_{0};
  dds::SeqGate seq_gate_;  // listener thread only
  mutable std::mutex error_mutex_;
  std::string write_error_;
  std::string line_;
  std::optional<Sample> first_;
  TopicStats stats_;
  std::uint64_t last_seq_ = 0;
  bool have_seq_ = false;
};

}  // namespace passid::cli
