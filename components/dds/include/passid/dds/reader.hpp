// A typed DDS data reader whose samples reach a callback on the DDS listener thread.
#pragma once

#include <atomic>
#include <chrono>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <functional>
#include <string>
#include <thread>

#include "passid/dds/participant.hpp"

namespace passid::dds {

template <class PST>
class Reader {
 public:
  using Sample = typename PST::type;
  using Callback = std::function<void(const Sample&, const eprosima::fastdds::dds::SampleInfo&)>;

  /// topic is relative to the participant's namespace; profile names a data_reader profile. The
  /// callback runs on the DDS thread, one sample at a time, in order; keep it short. With
  /// newest_only, of the samples waiting at a wake-up only the newest reaches the callback (a
  /// control loop that fell behind skips stale states). every_nth > 1: only the samples whose
  /// leading seq is a multiple of it are sent to this reader, filtered at the writer
  /// (decimation_filter.hpp; topics whose type starts with its seq).
  Reader(Participant& participant, const std::string& topic, const std::string& profile,
         Callback callback, bool newest_only = false, int every_nth = 1)
      : participant_(participant), listener_(std::move(callback), newest_only) {
    eprosima::fastdds::dds::TopicDescription* t =
        every_nth > 1
            ? participant.decimatedTopic<PST>(topic, every_nth)
            : static_cast<eprosima::fastdds::dds::TopicDescription*>(participant.topic<PST>(topic));
    using eprosima::fastdds::dds::StatusMask;
    eprosima::fastdds::dds::DataReaderQos qos;
    if (participant.subscriber()->get_datareader_qos_from_profile(profile, qos) !=
        eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
      throw DdsError("dds: no data_reader profile '" + profile + "' in " +
                     participant.options().profiles_file);
    // never data sharing, whatever the profile says (Fast DDS's default is AUTOMATIC for plain
    // types): a peer killed while it held a notification mutex made the others abort
    // (components/dds/README.md); processes of one host use the shared-memory transport
    qos.data_sharing().off();
    {
      std::lock_guard<std::recursive_mutex> creating(entityCreationMutex());
      reader_ = participant.subscriber()->create_datareader(
          t, qos, &listener_,
          StatusMask::data_available()
              << StatusMask::subscription_matched() << StatusMask::liveliness_changed());
    }
    if (reader_ == nullptr)
      throw DdsError("dds: cannot create a reader on topic '" + topic + "' with profile '" +
                     profile + "' (is the profile in " + participant.options().profiles_file +
                     "?)");
  }
  ~Reader() {
    reader_->set_listener(nullptr);
    participant_.subscriber()->delete_datareader(reader_);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  int matched() const { return listener_.matched.load(); }
  /// Writers of the topic whose liveliness is asserted (liveliness QoS).
  int alive() const { return listener_.alive.load(); }
  bool waitForWriters(int n, std::chrono::milliseconds timeout) const {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (matched() < n) {
      if (std::chrono::steady_clock::now() > end) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
  }
  eprosima::fastdds::dds::DataReader* get() const { return reader_; }
  /// Samples skipped because a newer one was waiting (newest_only).
  long skipped() const { return listener_.skipped.load(); }

 private:
  struct Listener : eprosima::fastdds::dds::DataReaderListener {
    Listener(Callback cb, bool newest) : callback(std::move(cb)), newest_only(newest) {}
    void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
      eprosima::fastdds::dds::SampleInfo info;
      while (reader->take_next_sample(&sample, &info) ==
             eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        if (newest_only && reader->get_unread_count() > 0) {
          ++skipped;
          continue;
        }
        callback(sample, info);
      }
    }
    void on_subscription_matched(
        eprosima::fastdds::dds::DataReader*,
        const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override {
      matched.store(s.current_count);
    }
    void on_liveliness_changed(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::LivelinessChangedStatus& s) override {
      alive.store(s.alive_count);
    }
    Callback callback;
    bool newest_only;
    std::atomic<long> skipped{0};
    Sample sample;
    std::atomic<int> matched{0}, alive{0};
  };
  Participant& participant_;
  Listener listener_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace passid::dds
