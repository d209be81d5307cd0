// The names of passid's topics and of their QoS profiles (config/dds/passid_profiles.xml).
#pragma once

namespace passid::dds::topics {

// topic names, relative to the namespace (the DESIGN's contract)
inline constexpr const char* kRobotDescription = "robot_description";
inline constexpr const char* kRobotState = "robot_state";
inline constexpr const char* kJointCommand = "joint_command";
inline constexpr const char* kReferences = "references";
inline constexpr const char* kExternalPlan = "external_plan";
// an outside planner's walk (WalkPlanRequest): validated by the planner, then sent as references
inline constexpr const char* kExternalWalkPlan = "external_walk_plan";
inline constexpr const char* kTankState = "tank_state";
inline constexpr const char* kControllerStatus = "controller_status";
inline constexpr const char* kPassivityReport = "passivity_report";
inline constexpr const char* kParameterRequest = "parameter_request";
inline constexpr const char* kParameterEvent = "parameter_event";
// one ParameterVerdict per ParameterRequest (unknown names included); not kept for late joiners
inline constexpr const char* kParameterVerdict = "parameter_verdict";
inline constexpr const char* kEvents = "events";
// the 1 kHz streams in reliable batches for the recorder and the monitor (idl/Batches.idl)
inline constexpr const char* kRobotStateBatch = "robot_state_batch";
inline constexpr const char* kControllerBatch = "controller_batch";
/// Samples (cycles) per batch: 10 ms of a 1 kHz loop (at most msg::BATCH_CAPACITY)
inline constexpr int kTelemetryBatch = 10;

// QoS profile names (data_writer / data_reader profiles of the XML file)
inline constexpr const char* kTelemetryProfile = "telemetry";
inline constexpr const char* kRobotStateRecorderProfile = "robot_state_recorder";
inline constexpr const char* kJointCommandRecorderProfile = "joint_command_recorder";
inline constexpr const char* kTelemetryRecorderProfile = "telemetry_recorder";
inline constexpr const char* kTelemetryBatchProfile = "telemetry_batch";

}  // namespace passid::dds::topics
