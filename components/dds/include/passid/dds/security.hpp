// DDS-Security for passid's participants: who may write which topic (the grants), the signed
// documents' text, and the participant properties that turn the builtin plugins on.
#pragma once

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <string>
#include <vector>

namespace passid::dds {

/// One identity of a secured system and the topics (relative names) it may publish; every
/// identity may subscribe to every topic.
struct SecurityGrant {
  std::string identity;  ///< sim, controller, monitor, planner, operator, observer
  std::vector<std::string> publish;
};

/// The grants, from the topics table of idl/README.md: only the sim writes robot_state and
/// robot_description, only the controller joint_command, tank_state and controller_status, only
/// the planner references, only the operator parameter_request and the external plans; the
/// components answer parameters and publish events; the observer writes nothing.
const std::vector<SecurityGrant>& securityGrants();

/// The grant of `identity`, or nullptr.
const SecurityGrant* findGrant(const std::string& identity);

/// The certificate subject of an identity: "CN=passid_<identity>".
std::string securitySubject(const std::string& identity);

/// The governance document (unsigned): domains 0..232, unauthenticated participants refused,
/// discovery and liveliness encrypted, every topic with read and write access control and its
/// data encrypted, its metadata too except on the best-effort 1 kHz topics
/// (components/dds/README.md, "Security").
std::string governanceXml();

/// The permissions document (unsigned) of one grant, valid from not_before to not_after
/// ("YYYY-MM-DDTHH:MM:SS", UTC).
std::string permissionsXml(const SecurityGrant& grant, const std::string& not_before,
                           const std::string& not_after);

/// The files of an identity in a security directory made by `passid security init`.
struct SecurityFiles {
  std::string identity_ca, identity_certificate, private_key;  ///< PKI-DH
  std::string permissions_ca, governance, permissions;         ///< Access-Permissions
};
SecurityFiles securityFiles(const std::string& dir, const std::string& identity);

/// Turns on authentication (builtin.PKI-DH), access control (builtin.Access-Permissions) and
/// encryption (builtin.AES-GCM-GMAC) with the files of `identity` in `dir`. Throws DdsError
/// naming the identity and the first missing file.
void applySecurity(eprosima::fastdds::dds::DomainParticipantQos& qos, const std::string& dir,
                   const std::string& identity);

}  // namespace passid::dds
