// The topic table of idl/README.md, from the names in passid/dds/topics.hpp.
#include "passid/cli/topics_command.hpp"

#include <cstdio>
#include <memory>
#include <string>

#include "passid/dds/participant.hpp"
#include "passid/dds/topics.hpp"

namespace passid::cli {
namespace {

struct TopicRow {
  const char* topic;
  const char* type;
  const char* writer;
  const char* writer_profile;
  const char* reader_profiles;
};

void printTopics(const std::string& ns) {
  namespace t = dds::topics;
  const TopicRow rows[] = {
      {t::kRobotDescription, "passid::msg::RobotDescription", "sim", "robot_description",
       "robot_description"},
      {t::kRobotState, "passid::msg::RobotState", "sim", "robot_state",
       "robot_state, robot_state_recorder"},
      {t::kJointCommand, "passid::msg::JointCommand", "controller", "joint_command",
       "joint_command, joint_command_recorder"},
      {t::kReferences, "passid::msg::References", "planner", "references", "references"},
      {t::kExternalPlan, "passid::msg::References", "outside planners", "references", "references"},
      {t::kExternalWalkPlan, "passid::msg::WalkPlanRequest", "outside planners", "references",
       "references"},
      {t::kTankState, "passid::msg::TankState", "controller", "telemetry",
       "telemetry, telemetry_recorder"},
      {t::kControllerStatus, "passid::msg::ControllerStatus", "controller", "telemetry",
       "telemetry, telemetry_recorder"},
      {t::kRobotStateBatch, "passid::msg::RobotStateBatch", "sim", "telemetry_batch",
       "telemetry_batch"},
      {t::kControllerBatch, "passid::msg::ControllerBatch", "controller", "telemetry_batch",
       "telemetry_batch"},
      {t::kPassivityReport, "passid::msg::PassivityReport", "monitor", "passivity_report",
       "passivity_report"},
      {t::kParameterRequest, "passid::msg::ParameterRequest", "tools", "parameter_request",
       "parameter_request"},
      {t::kParameterEvent, "passid::msg::ParameterEvent", "every component", "parameter_event",
       "parameter_event"},
      {t::kParameterVerdict, "passid::msg::ParameterVerdict", "param servers", "parameter_verdict",
       "parameter_verdict"},
      {t::kEvents, "passid::msg::Event", "every component", "events", "events"},
  };
  std::printf("%-20s %-26s %-31s %-17s %-18s %s\n", "topic", "DDS topic", "type", "writer",
              "writer QoS", "reader QoS");
  for (const TopicRow& r : rows)
    std::printf("%-20s %-26s %-31s %-17s %-18s %s\n", r.topic, dds::topicName(ns, r.topic).c_str(),
                r.type, r.writer, r.writer_profile, r.reader_profiles);
  std::printf("QoS profiles: %s\n", dds::defaultProfilesFile().c_str());
}

}  // namespace

void addTopicsCommand(CLI::App& app) {
  auto ns = std::make_shared<std::string>("/talos");
  CLI::App* cmd = app.add_subcommand("topics", "List passid's topics, types and QoS profiles");
  cmd->add_option("--namespace", *ns, "topic namespace")->capture_default_str();
  cmd->callback([ns] { printTopics(*ns); });
}

}  // namespace passid::cli
