// The grants table, the governance and permissions text, and the security properties.
#include "passid/dds/security.hpp"

#include <filesystem>
#include <sstream>

#include "passid/dds/participant.hpp"
#include "passid/dds/topics.hpp"

namespace passid::dds {

namespace {

// every component answers parameter requests and publishes events
std::vector<std::string> component(std::vector<std::string> own) {
  for (const char* t : {topics::kParameterVerdict, topics::kParameterEvent, topics::kEvents})
    own.emplace_back(t);
  return own;
}

// a topic under any namespace, or none: "robot_state" and "*/robot_state"
void topicPatterns(std::ostringstream& out, const std::vector<std::string>& names) {
  for (const auto& n : names)
    out << "              <topic>" << n << "</topic>\n              <topic>*/" << n << "</topic>\n";
}

// the best-effort 1 kHz topics
constexpr const char* kLoopTopics[] = {topics::kRobotState, topics::kJointCommand,
                                       topics::kTankState, topics::kControllerStatus};

}  // namespace

const std::vector<SecurityGrant>& securityGrants() {
  static const std::vector<SecurityGrant> grants{
      {"sim",
       component({topics::kRobotState, topics::kRobotStateBatch, topics::kRobotDescription})},
      {"controller", component({topics::kJointCommand, topics::kTankState,
                                topics::kControllerStatus, topics::kControllerBatch})},
      {"monitor", component({topics::kPassivityReport})},
      {"planner", component({topics::kReferences})},
      // the CLI: gains, external plans, and the recorder's ready event in passid run
      {"operator",
       {topics::kParameterRequest, topics::kExternalPlan, topics::kExternalWalkPlan,
        topics::kEvents}},
      {"observer", {}},
  };
  return grants;
}

const SecurityGrant* findGrant(const std::string& identity) {
  for (const auto& g : securityGrants())
    if (g.identity == identity) return &g;
  return nullptr;
}

std::string securitySubject(const std::string& identity) {
  return "CN=passid_" + identity;
}

std::string governanceXml() {
  // the elements in the order of the OMG schema (Fast DDS's parser requires it); the first rule
  // whose expression matches a topic applies
  std::ostringstream out;
  out << R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>232</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
)";
  auto rule = [&](const std::string& expression, const char* metadata) {
    out << "        <topic_rule>\n          <topic_expression>" << expression
        << "</topic_expression>\n"
        << "          <enable_discovery_protection>true</enable_discovery_protection>\n"
        << "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
        << "          <enable_read_access_control>true</enable_read_access_control>\n"
        << "          <enable_write_access_control>true</enable_write_access_control>\n"
        << "          <metadata_protection_kind>" << metadata << "</metadata_protection_kind>\n"
        << "          <data_protection_kind>ENCRYPT</data_protection_kind>\n"
        << "        </topic_rule>\n";
  };
  // the best-effort 1 kHz topics: their payload encrypted and authenticated (AES-GCM), their
  // submessages not (no acknowledgement state to forge; each protection costs ~55 us a round
  // trip here, BM_DdsRoundTripSecure)
  for (const char* t : kLoopTopics) rule(std::string("*") + t, "NONE");
  rule("*", "ENCRYPT");  // every other topic: submessages and payload
  out << R"(      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)";
  return out.str();
}

std::string permissionsXml(const SecurityGrant& grant, const std::string& not_before,
                           const std::string& not_after) {
  std::ostringstream out;
  out << R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="passid_)"
      << grant.identity << R"(">
      <subject_name>)"
      << securitySubject(grant.identity) << R"(</subject_name>
      <validity>
        <not_before>)"
      << not_before << "</not_before>\n        <not_after>" << not_after << R"(</not_after>
      </validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
)";
  if (!grant.publish.empty()) {
    out << "        <publish>\n          <topics>\n";
    topicPatterns(out, grant.publish);
    out << "          </topics>\n        </publish>\n";
  }
  out << R"(        <subscribe>
          <topics>
              <topic>*</topic>
          </topics>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)";
  return out.str();
}

SecurityFiles securityFiles(const std::string& dir, const std::string& identity) {
  const std::filesystem::path d = std::filesystem::absolute(dir);
  return {(d / "identity_ca.pem").string(),   (d / (identity + ".pem")).string(),
          (d / (identity + ".key")).string(), (d / "permissions_ca.pem").string(),
          (d / "governance.p7s").string(),    (d / ("permissions_" + identity + ".p7s")).string()};
}

void applySecurity(eprosima::fastdds::dds::DomainParticipantQos& qos, const std::string& dir,
                   const std::string& identity) {
  const SecurityFiles f = securityFiles(dir, identity);
  for (const std::string* file : {&f.identity_ca, &f.identity_certificate, &f.private_key,
                                  &f.permissions_ca, &f.governance, &f.permissions})
    if (!std::filesystem::exists(*file))
      throw DdsError("dds: --security " + dir + ": no " + *file + " for identity '" + identity +
                     "' (make the directory with: passid security init " + dir + ")");
  auto& p = qos.properties().properties();
  auto set = [&](const std::string& name, const std::string& value) {
    p.emplace_back(name, value);
  };
  const std::string uri = "file://";
  set("dds.sec.auth.plugin", "builtin.PKI-DH");
  set("dds.sec.auth.builtin.PKI-DH.identity_ca", uri + f.identity_ca);
  set("dds.sec.auth.builtin.PKI-DH.identity_certificate", uri + f.identity_certificate);
  set("dds.sec.auth.builtin.PKI-DH.private_key", uri + f.private_key);
  set("dds.sec.access.plugin", "builtin.Access-Permissions");
  set("dds.sec.access.builtin.Access-Permissions.permissions_ca", uri + f.permissions_ca);
  set("dds.sec.access.builtin.Access-Permissions.governance", uri + f.governance);
  set("dds.sec.access.builtin.Access-Permissions.permissions", uri + f.permissions);
  set("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace passid::dds
