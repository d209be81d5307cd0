// A typed DDS data writer with its QoS from a named profile, and the readers it matched.
#pragma once

#include <fastdds/rtps/common/InstanceHandle.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "passid/dds/participant.hpp"

namespace passid::dds {

template <class PST>
class Writer {
 public:
  using Sample = typename PST::type;

  /// topic is relative to the participant's namespace; profile names a data_writer profile.
  Writer(Participant& participant, const std::string& topic, const std::string& profile)
      : participant_(participant), topic_name_(topic) {
    auto* t = participant.topic<PST>(topic);
    eprosima::fastdds::dds::DataWriterQos qos;
    if (participant.publisher()->get_datawriter_qos_from_profile(profile, qos) !=
        eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
      throw DdsError("dds: no data_writer profile '" + profile + "' in " +
                     participant.options().profiles_file);
    // never data sharing, whatever the profile says (Fast DDS's default is AUTOMATIC for plain
    // types): a peer killed while it held a notification mutex made the others abort
    // (components/dds/README.md); processes of one host use the shared-memory transport
    qos.data_sharing().off();
    {
      std::lock_guard<std::recursive_mutex> creating(entityCreationMutex());
      writer_ = participant.publisher()->create_datawriter(t, qos, &listener_, matchedMask());
    }
    if (writer_ == nullptr)
      throw DdsError(
          "dds: cannot create a writer on topic '" + topic + "' with profile '" + profile +
          "' (is the profile in " + participant.options().profiles_file + "?" +
          (participant.options().security_dir.empty()
               ? ""
               : " May identity '" +
                     (participant.options().identity.empty() ? participant.options().name
                                                             : participant.options().identity) +
                     "' of " + participant.options().security_dir + " publish it?") +
          ")");
  }
  ~Writer() {
    writer_->set_listener(nullptr);
    participant_.publisher()->delete_datawriter(writer_);
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// Publishes a copy of the sample; false when DDS refused it.
  bool write(const Sample& sample) { return writer_->write(const_cast<Sample*>(&sample)); }
  int matched() const { return listener_.matched.load(); }
  /// Whether this writer has matched a reader of that participant: it sends to that reader.
  /// (A reader's own match can come first: discovery's two sides finish independently.)
  bool matchedReaderOf(const eprosima::fastrtps::rtps::GuidPrefix_t& participant) const {
    std::lock_guard<std::mutex> lock(listener_.mutex);
    return std::any_of(
        listener_.readers.begin(), listener_.readers.end(),
        [&](const eprosima::fastrtps::rtps::GUID_t& g) { return g.guidPrefix == participant; });
  }
  /// Waits until at least n readers matched; false on timeout.
  bool waitForReaders(int n, std::chrono::milliseconds timeout) const {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (matched() < n) {
      if (std::chrono::steady_clock::now() > end) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
  }
  /// Waits until every matched reliable reader acknowledged what was written; false on timeout
  /// (a reader that died stays matched until its lease ends).
  bool waitForAcknowledgments(std::chrono::milliseconds timeout) const {
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(timeout).count();
    return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
               static_cast<int32_t>(ns / 1000000000), static_cast<uint32_t>(ns % 1000000000))) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }
  eprosima::fastdds::dds::DataWriter* get() const { return writer_; }
  const std::string& topic() const { return topic_name_; }

 private:
  static eprosima::fastdds::dds::StatusMask matchedMask() {
    return eprosima::fastdds::dds::StatusMask::publication_matched();
  }
  struct Listener : eprosima::fastdds::dds::DataWriterListener {
    std::atomic<int> matched{0};
    mutable std::mutex mutex;  // matches are rare: never on the write path
    std::vector<eprosima::fastrtps::rtps::GUID_t> readers;
    void on_publication_matched(
        eprosima::fastdds::dds::DataWriter*,
        const eprosima::fastdds::dds::PublicationMatchedStatus& s) override {
      const auto guid = eprosima::fastrtps::rtps::iHandle2GUID(s.last_subscription_handle);
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (s.current_count_change > 0)
          readers.push_back(guid);
        else if (s.current_count_change < 0)
          readers.erase(std::remove(readers.begin(), readers.end(), guid), readers.end());
      }
      matched.store(s.current_count);
    }
  };
  Participant& participant_;
  std::string topic_name_;
  Listener listener_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

}  // namespace passid::dds
