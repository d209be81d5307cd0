// PlannerComponent: the scripted timeline from the plant's initial configuration, sent as plans;
// external plans (generic references, walks) validated and republished.
#include "passid/planner_bridge/planner_component.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "passid/dds/event_writer.hpp"
#include "passid/dds/participant.hpp"
#include "passid/dds/reader.hpp"
#include "passid/dds/ready_announcer.hpp"
#include "passid/dds/shutdown_signal.hpp"
#include "passid/dds/topics.hpp"
#include "passid/dds/writer.hpp"
#include "passid/dynamics/data.hpp"
#include "passid/dynamics/kinematics.hpp"
#include "passid/dynamics/urdf_loader.hpp"
#include "passid/planner_bridge/walk_plan_messages.hpp"
#include "passid/planning/scenario_plan.hpp"
#include "passid/planning/walk_posture.hpp"
#include "passid/planning/walk_timeline.hpp"
#include "passid/wbc_messages/reference_messages.hpp"
#include "passid_msgs/EventsPubSubTypes.h"
#include "passid_msgs/ReferencesPubSubTypes.h"
#include "passid_msgs/RobotPubSubTypes.h"
#include "passid_msgs/WalkPlanPubSubTypes.h"

namespace passid::planner_bridge {

namespace topics = dds::topics;
using Clock = std::chrono::steady_clock;

struct PlannerComponent::Dds {
  std::unique_ptr<dds::Participant> participant;
  std::unique_ptr<dds::Writer<msg::ReferencesPubSubType>> references;
  std::unique_ptr<dds::EventWriter> events;
  std::unique_ptr<dds::Reader<msg::RobotDescriptionPubSubType>> description;
  std::unique_ptr<dds::Reader<msg::ReferencesPubSubType>> external;
  std::unique_ptr<dds::Reader<msg::WalkPlanRequestPubSubType>> external_walk;
  std::mutex mutex;
  msg::RobotDescription description_msg;
  bool have_description = false;
  wbc_messages::PlanAssembler external_assembler;
};

// A walk scenario: what an external walk plan is checked against and starts from.
struct PlannerComponent::Walk {
  planning::WalkSettings settings;
  dynamics::SE3 left0, right0;  ///< the soles at the description's initial_q
  /// When the plan in force first releases a foot contact (+inf: never): from then on the feet
  /// may have left left0/right0, which an external walk's first steps start from.
  double feet_leave_at = std::numeric_limits<double>::infinity();
  std::unique_ptr<dynamics::Model> model;  ///< for the tank design of an external walk
  Eigen::VectorXd q0;                      ///< the description's initial_q (its posture)
  planning::SoleFrames frames;
};

namespace {

// The earliest release of either foot contact in a timeline (+inf without one).
double firstFootRelease(const planning::WalkSettings& w, const wbc::ReferenceTimeline& timeline) {
  double t = std::numeric_limits<double>::infinity();
  for (const auto& e : timeline.events())
    if (e.kind == wbc::TimelineEvent::RemoveContact &&
        (e.name == w.left_contact || e.name == w.right_contact))
      t = std::min(t, e.t);
  return t;
}

}  // namespace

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
  scenario_ = scenario::loadScenario(options_.common.config, options_.overrides);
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
  // the one plan of the scenario, with the tank it needs (a designed walk's)
  const planning::ScenarioPlan planned =
      planning::planScenario(scenario_, model, q0, next_plan_id_++);
  const wbc::ReferenceTimeline& timeline = planned.plan.timeline;
  known_tasks_ = timeline.taskNames();
  if (scenario_.walk) {
    // external walks start from the soles at q0, as the scenario's own walk does
    walk_ = std::make_unique<Walk>();
    walk_->settings = planning::parseWalkSettings(scenario_);
    const planning::SoleFrames frames = planning::soleFrames(scenario_, walk_->settings, model);
    dynamics::Data data(model);
    dynamics::forwardKinematics(model, data, q0);
    walk_->left0 = dynamics::framePlacement(model, data, frames.left);
    walk_->right0 = dynamics::framePlacement(model, data, frames.right);
    walk_->feet_leave_at = firstFootRelease(walk_->settings, timeline);
    walk_->model = std::make_unique<dynamics::Model>(model);
    walk_->q0 = q0;
    walk_->frames = frames;
  }
  publishPlan(wbc_messages::toMessages(timeline, planned.plan.id, true, planned.plan.tank));
  std::cerr << "passid-planner: plan of " << timeline.segments().size() << " segments and "
            << timeline.events().size() << " events published"
            << (planned.plan.tank
                    ? ", with its tank (E_max " + std::to_string(planned.plan.tank->e_max) +
                          " J, P_low " + std::to_string(planned.plan.tank->p_low) + " W)"
                    : std::string())
            << "\n";
}

void PlannerComponent::publishPlan(const std::vector<msg::References>& parts) {
  for (const auto& part : parts) dds_->references->write(part);
  last_plan_ = parts;
  last_publish_ = Clock::now();
}

void PlannerComponent::activate() {
  dds_->external = std::make_unique<dds::Reader<msg::ReferencesPubSubType>>(
      *dds_->participant, topics::kExternalPlan, topics::kReferences,
      [this](const msg::References& r, const eprosima::fastdds::dds::SampleInfo&) {
        onExternalPlan(r);
      });
  // as reliable and transient-local as external_plan (the references profiles)
  dds_->external_walk = std::make_unique<dds::Reader<msg::WalkPlanRequestPubSubType>>(
      *dds_->participant, topics::kExternalWalkPlan, topics::kReferences,
      [this](const msg::WalkPlanRequest& r, const eprosima::fastdds::dds::SampleInfo&) {
        onExternalWalkPlan(r);
      });
  ready_ = std::make_unique<dds::ReadyAnnouncer>(*dds_->participant, "planner");
}

double PlannerComponent::readSimTime(std::chrono::milliseconds wait) {
  std::atomic<bool> seen{false};
  std::atomic<double> t{0.0};
  {
    dds::Reader<msg::RobotStatePubSubType> state(
        *dds_->participant, topics::kRobotState, topics::kRobotState,
        [&](const msg::RobotState& s, const eprosima::fastdds::dds::SampleInfo&) {
          t.store(s.t());
          seen.store(true);
        },
        /*newest_only=*/true);
    const auto end = Clock::now() + wait;
    while (!seen.load() && Clock::now() < end)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }  // the reader (and its callbacks) end here
  return t.load();
}

bool PlannerComponent::spinOnce() {
  if (!ready_) return true;
  ready_->tick();
  std::vector<msg::WalkPlanRequest> walks;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    walks.swap(pending_walks_);
  }
  if (!walks.empty()) {
    // before the sim's start the clock is 0; after it, in lockstep a stalled sim re-sends its
    // state every 200 ms: 1 s is enough to hear it
    const double now = ready_->simStarted() ? readSimTime(std::chrono::milliseconds(1000)) : 0.0;
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& w : walks) handleWalkPlan(w, now);
  }
  // Until the sim starts, the plan in force is sent again every 0.5 s: like "ready", a
  // transient-local sample can miss a reader that matched a moment ago (a controller once
  // waited 60 s for a plan published before it; Fast DDS issue #3822 reports the same for
  // reliable transient-local late joiners); the controller ignores a plan id it holds.
  if (!ready_->simStarted() && Clock::now() - last_publish_ > std::chrono::milliseconds(500)) {
    std::lock_guard<std::mutex> lock(mutex_);
    publishPlan(std::vector<msg::References>(last_plan_));
  }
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
  // an external plan's tank budget, if it has one, travels on with it
  publishPlan(wbc_messages::toMessages(check, next_plan_id_++, true,
                                       wbc_messages::tankBudget(dds_->external_assembler.plan())));
  if (walk_) walk_->feet_leave_at = firstFootRelease(walk_->settings, check);
  dds_->events->publish(0.0, "plan_accepted", "external plan " + std::to_string(part.plan_id()));
}

void PlannerComponent::onExternalWalkPlan(const msg::WalkPlanRequest& request) {
  std::lock_guard<std::mutex> lock(mutex_);
  pending_walks_.push_back(request);  // spinOnce reads the sim time, then handles it
}

void PlannerComponent::handleWalkPlan(const msg::WalkPlanRequest& request, double now) {
  const std::string who = "external walk plan " + std::to_string(request.plan_id()) + ": ";
  auto reject = [&](const std::string& why) {
    dds_->events->publish(now, "plan_rejected", who + why);
  };
  if (!walk_)
    return reject("the scenario '" + scenario_.name + "' is not a walk (no planner.walk)");
  const planning::WalkSettings& w = walk_->settings;
  planning::WalkPlan plan;
  if (const std::string e = walkPlanFromMessage(request, walk_->left0, walk_->right0, plan);
      !e.empty())
    return reject(e);
  std::ostringstream m;
  if (plan.dt > w.com_segment + 1e-12) {
    m << "dt: " << plan.dt << " s, coarser than planner.walk.com_segment " << w.com_segment << " s";
    return reject(m.str());
  }
  if (const std::string e = planning::validateWalkPlan(w, plan); !e.empty()) return reject(e);
  // Nothing of the plan may lie in the past: its first event is the release of the stance
  // contact, release_duration before the lift-off.
  const planning::Footstep& first = plan.steps.front();
  const double release = first.t_lift - w.release_duration;
  if (release < now) {
    m << "steps[0]: lift-off at " << first.t_lift << " s (contact release from " << release
      << " s, release_duration " << w.release_duration << " s) is before the sim time " << now
      << " s";
    return reject(m.str());
  }
  if (now >= walk_->feet_leave_at) {
    m << "the plan in force released a foot at " << walk_->feet_leave_at << " s (sim time " << now
      << " s): the feet may have left the initial soles the steps start from";
    return reject(m.str());
  }
  wbc::ReferenceTimeline timeline;  // the capacity of the controller's
  try {
    planning::appendWalkTimeline(w, plan, timeline);
    if (w.posture_follows_plan)  // the posture follows it, as the scenario's own walk's
      planning::appendWalkPosture(w, plan, *walk_->model, walk_->q0, walk_->frames,
                                  scenario_.script.posture_task, timeline);
  } catch (const std::length_error& e) {
    return reject(std::string("too long for the controller's timeline (") + e.what() + ")");
  } catch (const std::invalid_argument& e) {
    return reject(e.what());
  }
  const unsigned id = next_plan_id_++;
  // its own tank design when the scenario designs the walk's tank, else none: the controller
  // keeps the tank it runs (the stated default)
  const auto tank = planning::walkTankBudget(scenario_, plan, timeline, *walk_->model);
  publishPlan(wbc_messages::toMessages(timeline, id, true, tank));
  walk_->feet_leave_at = release;
  m << who << plan.steps.size() << " steps, CoM until " << plan.t_end << " s, sent as plan " << id;
  dds_->events->publish(now, "plan_accepted", m.str(), static_cast<double>(id));
}

void PlannerComponent::deactivate() {
  if (!dds_) return;
  dds_->external_walk.reset();
  dds_->external.reset();
}

void PlannerComponent::shutdown() {
  ready_.reset();  // its endpoints live on the participant: before it
  dds_.reset();
}

}  // namespace passid::planner_bridge
