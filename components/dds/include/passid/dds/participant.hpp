// One DDS participant per component: the XML profiles, the namespace, topics, publisher,
// subscriber.
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

namespace passid::dds {

/// A DDS set-up error: the message names the profile, file, topic or value at fault.
class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ParticipantOptions {
  std::string name{};           ///< component name (participant name: passid_<name>)
  int domain = 0;               ///< DDS domain id
  std::string ns = "/talos";    ///< topic namespace
  std::string profiles_file{};  ///< empty: defaultProfilesFile()
  std::string participant_profile = "passid_localhost";
  std::string discovery_server{};  ///< "ip:port": client of this Fast DDS discovery server
  /// a directory made by `passid security init`: DDS-Security on, with the files of `identity`
  std::string security_dir{};
  std::string identity{};  ///< the security identity; empty: `name`
};

/// Held while a participant, topic, reader or writer is created: one creation at a time per
/// process. Fast DDS 2.9 has data races between entities created in parallel threads (its
/// issues #3008, #4029), which passid-container's components, started together on their own
/// threads, would hit: a container died of SIGSEGV once before any component was configured.
/// Deletions are not serialised (a reader's deletion waits for its callback); recursive, for a
/// callback that runs inside a creation (intra-process delivery) and creates in turn.
std::recursive_mutex& entityCreationMutex();

/// $PASSID_DDS_PROFILES if set, else the source tree's config/dds/passid_profiles.xml.
std::string defaultProfilesFile();
/// The DDS topic name of `topic` under namespace ns ("/talos", "robot_state" ->
/// "talos/robot_state").
std::string topicName(const std::string& ns, const std::string& topic);

class Participant {
 public:
  explicit Participant(ParticipantOptions options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  eprosima::fastdds::dds::DomainParticipant* get() const { return participant_; }
  eprosima::fastdds::dds::Publisher* publisher() const { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() const { return subscriber_; }
  const ParticipantOptions& options() const { return options_; }

  /// The topic `name` (relative to the namespace) of type PST, registering the type once.
  template <class PST>
  eprosima::fastdds::dds::Topic* topic(const std::string& name) {
    return topic(name, eprosima::fastdds::dds::TypeSupport(new PST()));
  }
  /// The topic `name` seen through the decimation filter: one sample in `every_nth` by seq.
  template <class PST>
  eprosima::fastdds::dds::ContentFilteredTopic* decimatedTopic(const std::string& name,
                                                               int every_nth) {
    return decimatedTopic(topic<PST>(name), name, every_nth);
  }

 private:
  eprosima::fastdds::dds::Topic* topic(const std::string& name,
                                       eprosima::fastdds::dds::TypeSupport type);
  eprosima::fastdds::dds::ContentFilteredTopic* decimatedTopic(eprosima::fastdds::dds::Topic* t,
                                                               const std::string& name,
                                                               int every_nth);

  ParticipantOptions options_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;  // under entityCreationMutex
  std::map<std::string, eprosima::fastdds::dds::ContentFilteredTopic*> filtered_;  // the same
};

}  // namespace passid::dds
