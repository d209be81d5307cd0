// PlannerComponent: the scripted timeline from the plant's initial configuration, sent as plans.
#include "passid/planner_bridge/planner_component.hpp"

#include <chrono>
#include <cmath>
#include <iostream>
#include <thread>

#include "passid/dds/event_writer.hpp"
#include "passid/dds/participant.hpp"
#include "passid/dds/reader.hpp"
#include "passid/dds/ready_announcer.hpp"
#include "passid/dds/shutdown_signal.hpp"
#include "passid/dds/topics.hpp"
#include "passid/dds/writer.hpp"
#include "passid/dynamics/urdf_loader.hpp"
#include "passid/planner_bridge/scripted_timeline.hpp"
#include "passid/wbc_messages/reference_messages.hpp"
#include "passid_msgs/EventsPubSubTypes.h"
#include "passid_msgs/ReferencesPubSubTypes.h"
#include "passid_msgs/RobotPubSubTypes.h"

namespace passid::planner_bridge {

namespace topics = dds::topics;
using Clock = std::chrono::steady_clock;

struct PlannerComponent::Dds {
  std::unique_ptr<dds::Participant> participant;
  std::unique_ptr<dds::Writer<msg::ReferencesPubSubType>> references;
  std::unique_ptr<dds::EventWriter> events;
  std::unique_ptr<dds::Reader<msg::RobotDescriptionPubSubType>> description;
  std::unique_ptr<dds::Reader<msg::ReferencesPubSubType>> external;
  std::mutex mutex;
  msg::RobotDescription description_msg;
  bool have_description = false;
  wbc_messages::PlanAssembler external_assembler;
};

void addPlannerOptions(CLI::App& app, PlannerOptions& o) {
  dds::addComponentOptions(app, o.common);
  app.add_option("--set", o.overrides, "scenario override key=value (repeatable)");
  app.add_option("--start-timeout", o.start_timeout_s, "s to wait for the robot description")
      ->capture_default_str();
}

PlannerComponent::PlannerComponent(PlannerOptions options)
    : Component("planner"), options_(std::move(options)) {}

PlannerComponent::~PlannerComponent() {
  // endpoints that live on the participant go first
  ready_.reset();
  dds_.reset();
}

void PlannerComponent::configure() {
  scenario_ = loadScenario(options_.common.config, options_.overrides);
  dds_ = std::make_unique<Dds>();
  auto o = options_.common.dds;
  o.name = "planner";
  dds_->participant = std::make_unique<dds::Participant>(o);
  auto& p = *dds_->participant;
  dds_->events = std::make_unique<dds::EventWriter>(p, "planner");
  dds_->references = std::make_unique<dds::Writer<msg::ReferencesPubSubType>>(
      p, topics::kReferences, topics::kReferences);
  dds_->description = std::make_unique<dds::Reader<msg::RobotDescriptionPubSubType>>(
      p, topics::kRobotDescription, topics::kRobotDescription,
      [this](const msg::RobotDescription& d, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> lock(dds_->mutex);
        dds_->description_msg = d;
        dds_->have_description = true;
      });
  // The plan starts from the plant's reset configuration, which the description carries.
  const auto end = Clock::now() + std::chrono::duration<double>(options_.start_timeout_s);
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(dds_->mutex);
      if (dds_->have_description) break;
    }
    if (dds::ShutdownSignal::requested()) throw std::runtime_error("stopped while starting");
    if (Clock::now() > end)
      throw std::runtime_error("no robot_description within the start timeout");
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::string urdf;
  Eigen::VectorXd q0;
  {
    std::lock_guard<std::mutex> lock(dds_->mutex);
    urdf = dds_->description_msg.urdf();
    const auto& iq = dds_->description_msg.initial_q();
    q0 = Eigen::Map<const Eigen::VectorXd>(iq.data(), static_cast<Eigen::Index>(iq.size()));
  }
  const dynamics::Model model = dynamics::buildModelFromUrdfString(urdf);
  if (q0.size() != model.nq)
    throw std::runtime_error("robot_description: initial_q has " + std::to_string(q0.size()) +
                             " values, the model needs " + std::to_string(model.nq));
  wbc::ReferenceTimeline timeline;
  buildScriptedTimeline(scenario_, model, q0, timeline);
  known_tasks_ = timeline.taskNames();
  publishPlan(wbc_messages::toMessages(timeline, next_plan_id_++));
  std::cerr << "passid-planner: plan of " << timeline.segments().size() << " segments and "
            << timeline.events().size() << " events published\n";
}

void PlannerComponent::publishPlan(const std::vector<msg::References>& parts) {
  for (const auto& part : parts) dds_->references->write(part);
}

void PlannerComponent::activate() {
  dds_->external = std::make_unique<dds::Reader<msg::ReferencesPubSubType>>(
      *dds_->participant, topics::kExternalPlan, topics::kReferences,
      [this](const msg::References& r, const eprosima::fastdds::dds::SampleInfo&) {
        onExternalPlan(r);
      });
  ready_ = std::make_unique<dds::ReadyAnnouncer>(*dds_->participant, "planner");
}

bool PlannerComponent::spinOnce() {
  if (ready_) ready_->tick();
  return true;
}

void PlannerComponent::onExternalPlan(const msg::References& part) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!dds_->external_assembler.add(part)) return;
  // Validate the whole plan before anything of it is used: values, windows, known tasks,
  // monotonic segment starts per task and event times.
  wbc::ReferenceTimeline check;
  for (const auto& m : dds_->external_assembler.plan()) {
    if (const std::string e = wbc_messages::appendMessage(m, check); !e.empty()) {
      dds_->events->publish(0.0, "plan_rejected",
                            "external plan " + std::to_string(part.plan_id()) + ": " + e);
      return;
    }
    double last_event = -1e300;
    for (const auto& ev : m.events()) {
      if (ev.t() < last_event) {
        dds_->events->publish(0.0, "plan_rejected", "external plan: event times are not monotonic");
        return;
      }
      last_event = ev.t();
    }
  }
  for (const auto& name : check.taskNames()) {
    bool known = false;
    for (const auto& k : known_tasks_) known = known || k == name;
    if (!known) {
      dds_->events->publish(0.0, "plan_rejected",
                            "external plan: task '" + name + "' is not one the controller runs");
      return;
    }
  }
  publishPlan(wbc_messages::toMessages(check, next_plan_id_++));
  dds_->events->publish(0.0, "plan_accepted", "external plan " + std::to_string(part.plan_id()));
}

void PlannerComponent::deactivate() {
  if (dds_) dds_->external.reset();
}

void PlannerComponent::shutdown() {
  ready_.reset();  // its endpoints live on the participant: before it
  dds_.reset();
}

}  // namespace passid::planner_bridge
