// Participant: profiles loaded once per process, participant from a named profile.
#include "passid/dds/participant.hpp"

#include "passid/dds/decimation_filter.hpp"

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastrtps/utils/IPLocator.h>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <filesystem>
#include <set>

#include "passid/config/paths.hpp"
#include "passid/dds/security.hpp"

namespace passid::dds {

using namespace eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

std::recursive_mutex& entityCreationMutex() {
  static std::recursive_mutex m;
  return m;
}

std::string defaultProfilesFile() {
  if (const char* env = std::getenv("PASSID_DDS_PROFILES"); env != nullptr && *env != '\0')
    return env;
  return config::configDir() + "/dds/passid_profiles.xml";  // installed or the source tree
}

std::string topicName(const std::string& ns, const std::string& topic) {
  std::string n = ns;
  while (!n.empty() && n.front() == '/') n.erase(n.begin());
  while (!n.empty() && n.back() == '/') n.pop_back();
  return n.empty() ? topic : n + "/" + topic;
}

namespace {

std::mutex g_profiles_mutex;
std::set<std::string> g_loaded_profiles;

void loadProfiles(const std::string& file) {
  std::lock_guard<std::mutex> lock(g_profiles_mutex);
  if (g_loaded_profiles.count(file) != 0) return;
  if (!std::filesystem::exists(file))
    throw DdsError("dds: profiles file '" + file + "' does not exist");
  if (DomainParticipantFactory::get_instance()->load_XML_profiles_file(file) !=
      ReturnCode_t::RETCODE_OK)
    throw DdsError("dds: profiles file '" + file + "' could not be parsed");
  g_loaded_profiles.insert(file);
}

// "ip:port" -> the discovery server's locator (the server's GUID prefix is Fast DDS's default
// for server id 0, as `fast-discovery-server -i 0` uses).
void addDiscoveryServer(DomainParticipantQos& qos, const std::string& address) {
  const auto colon = address.rfind(':');
  if (colon == std::string::npos)
    throw DdsError("dds: --discovery-server '" + address + "' is not ip:port");
  const std::string ip = address.substr(0, colon);
  int port = 0;
  try {
    port = std::stoi(address.substr(colon + 1));
  } catch (const std::exception&) {
    throw DdsError("dds: --discovery-server '" + address + "' has no valid port");
  }
  if (port <= 0 || port > 65535 || !eprosima::fastrtps::rtps::IPLocator::isIPv4(ip))
    throw DdsError("dds: --discovery-server '" + address + "' is not a valid ip:port");
  eprosima::fastrtps::rtps::RemoteServerAttributes server;
  eprosima::fastrtps::rtps::get_server_client_default_guidPrefix(0, server.guidPrefix);
  eprosima::fastrtps::rtps::Locator_t locator;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(locator, ip);
  locator.port = static_cast<uint32_t>(port);
  server.metatrafficUnicastLocatorList.push_back(locator);
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  discovery.discoveryProtocol = eprosima::fastrtps::rtps::DiscoveryProtocol_t::CLIENT;
  discovery.m_DiscoveryServers.push_back(server);
}

}  // namespace

Participant::Participant(ParticipantOptions options) : options_(std::move(options)) {
  if (options_.profiles_file.empty()) options_.profiles_file = defaultProfilesFile();
  loadProfiles(options_.profiles_file);
  if (options_.domain < 0 || options_.domain > 232)
    throw DdsError("dds: domain " + std::to_string(options_.domain) + " is outside 0..232");
  auto* factory = DomainParticipantFactory::get_instance();
  std::string profile = options_.participant_profile;
  if (!options_.discovery_server.empty()) profile = "passid_discovery_client";
  DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK)
    throw DdsError("dds: participant profile '" + profile + "' is not in " +
                   options_.profiles_file);
  qos.name("passid_" + options_.name);
  if (!options_.discovery_server.empty()) addDiscoveryServer(qos, options_.discovery_server);
  if (!options_.security_dir.empty())
    applySecurity(qos, options_.security_dir,
                  options_.identity.empty() ? options_.name : options_.identity);
  std::lock_guard<std::recursive_mutex> creating(entityCreationMutex());
  participant_ = factory->create_participant(options_.domain, qos);
  if (participant_ == nullptr)
    throw DdsError("dds: cannot create participant '" + options_.name + "' (profile '" + profile +
                   "', domain " + std::to_string(options_.domain) +
                   (options_.security_dir.empty()
                        ? ""
                        : ", security " + options_.security_dir +
                              ": are its certificates and permissions valid and signed by its "
                              "CAs?") +
                   ")");
  publisher_ = participant_->create_publisher(PUBLISHER_QOS_DEFAULT);
  // every participant can apply a decimated reader's filter at its writers
  if (participant_->register_content_filter_factory(kDecimationFilterClass,
                                                    &decimationFilterFactory()) !=
      eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
    throw DdsError("dds: cannot register the decimation filter in '" + options_.name + "'");
  subscriber_ = participant_->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr)
    throw DdsError("dds: cannot create the publisher/subscriber of '" + options_.name + "'");
}

Participant::~Participant() {
  if (participant_ == nullptr) return;
  participant_->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

Topic* Participant::topic(const std::string& name, TypeSupport type) {
  std::lock_guard<std::recursive_mutex> creating(entityCreationMutex());
  if (auto it = topics_.find(name); it != topics_.end()) return it->second;
  const std::string type_name = type.get_type_name();
  if (participant_->find_type(type_name).empty() &&
      type.register_type(participant_) != ReturnCode_t::RETCODE_OK)
    throw DdsError("dds: cannot register type " + type_name);
  const std::string full = topicName(options_.ns, name);
  Topic* topic = participant_->create_topic(full, type_name, TOPIC_QOS_DEFAULT);
  if (topic == nullptr)
    throw DdsError("dds: cannot create topic '" + full + "' of type " + type_name);
  topics_[name] = topic;
  return topic;
}

eprosima::fastdds::dds::ContentFilteredTopic* Participant::decimatedTopic(
    eprosima::fastdds::dds::Topic* t, const std::string& name, int every_nth) {
  std::lock_guard<std::recursive_mutex> creating(entityCreationMutex());
  const std::string filtered = t->get_name() + "_every_" + std::to_string(every_nth);
  if (auto it = filtered_.find(filtered); it != filtered_.end()) return it->second;
  auto* cft = participant_->create_contentfilteredtopic(
      filtered, t, "every", {std::to_string(every_nth)}, kDecimationFilterClass);
  if (cft == nullptr)
    throw DdsError("dds: cannot create the decimated topic '" + name + "' (one in " +
                   std::to_string(every_nth) + ")");
  filtered_[filtered] = cft;
  return cft;
}

}  // namespace passid::dds
