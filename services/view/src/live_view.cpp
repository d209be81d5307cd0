// The DDS callbacks only store the newest sample (or queue an event) under one mutex; every
// message to the pages is built on the web server's thread in a 10 ms tick, so a page's
// connect-time history and the live messages that follow it never interleave.
#include "passid/view/live_view.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <map>
#include <mutex>
#include <optional>

#include "passid/cli/param_command.hpp"
#include "passid/dds/reader.hpp"
#include "passid/dds/topics.hpp"
#include "passid/dds/writer.hpp"
#include "passid/view/robot_scene.hpp"
#include "passid/view/view_messages.hpp"
#include "passid/view/world_bodies.hpp"
#include "passid/wbc/reference_timeline.hpp"
#include "passid/wbc_messages/reference_messages.hpp"
#include "passid_msgs/EventsPubSubTypes.h"
#include "passid_msgs/ParametersPubSubTypes.h"
#include "passid_msgs/ReferencesPubSubTypes.h"
#include "passid_msgs/RobotPubSubTypes.h"
#include "passid_msgs/TelemetryPubSubTypes.h"

namespace passid::view {
namespace {

namespace topics = dds::topics;
using Clock = std::chrono::steady_clock;
using eprosima::fastdds::dds::SampleInfo;
constexpr double kLoopHz = 1000.0;  ///< the rate of the loop's topics (the plant's 1 ms step)

Clock::duration period(double hz) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / hz));
}

/// The next send time of a rate: one period after the last one (the 10 ms tick does not lower the
/// rate), or now when the stream paused for longer.
Clock::time_point nextTick(Clock::time_point last, Clock::time_point now, Clock::duration p) {
  return last + p < now ? now : last + p;
}

}  // namespace

struct LiveView::Impl {
  LiveViewOptions options;
  std::unique_ptr<dds::Participant> participant;

  // written by the DDS callbacks, read by the tick (under mutex)
  std::mutex mutex;
  std::optional<msg::RobotDescription> description;  // a new one, for the tick to build
  std::optional<msg::RobotState> state;
  bool state_new = false;
  std::optional<msg::TankState> tank;
  bool tank_new = false;
  std::optional<double> force_desired, force_measured, com_z, margin, plan_time;  // newest
  std::optional<Eigen::Vector3d> com;
  std::deque<nlohmann::json> pending;      // events, params, verdicts: in arrival order
  std::map<unsigned, int> request_client;  // request id -> the page that asked
  wbc::ReferenceTimeline timeline{4096, 256};
  std::string references_problem;

  // the tick's own (server thread)
  std::optional<RobotScene> scene;
  WorldBodies bodies;  // at the newest state's time: what the model message holds
  nlohmann::json model = nullptr;
  std::string robot_name;
  std::vector<SeriesRow> rows;
  std::vector<nlohmann::json> events;
  std::map<std::pair<std::string, std::string>, nlohmann::json> params;
  Clock::time_point next_row{}, next_pose{};
  struct OpenRequest {
    int client;
    std::string component, name;
    Clock::time_point sent;
  };
  std::map<unsigned, OpenRequest> open_requests;
  std::string last_problem;

  std::unique_ptr<dds::Reader<msg::RobotDescriptionPubSubType>> description_reader;
  std::unique_ptr<dds::Reader<msg::RobotStatePubSubType>> state_reader;
  std::unique_ptr<dds::Reader<msg::TankStatePubSubType>> tank_reader;
  std::unique_ptr<dds::Reader<msg::ControllerStatusPubSubType>> status_reader;
  std::unique_ptr<dds::Reader<msg::PassivityReportPubSubType>> report_reader;
  std::unique_ptr<dds::Reader<msg::EventPubSubType>> event_reader;
  std::unique_ptr<dds::Reader<msg::ParameterEventPubSubType>> param_reader;
  std::unique_ptr<dds::Reader<msg::ParameterVerdictPubSubType>> verdict_reader;
  std::unique_ptr<dds::Reader<msg::ReferencesPubSubType>> references_reader;
  std::unique_ptr<dds::Writer<msg::ParameterRequestPubSubType>> request_writer;
  std::string request_writer_problem;  // why this identity cannot set parameters
  std::unique_ptr<WebServer> server;   // last: stopped first

  void connect();
  void tick();
  void onOpen(int client);
  void onMessage(int client, const std::string& text);
  std::optional<Eigen::Vector3d> handTarget(double t);
};

void LiveView::Impl::connect() {
  auto& p = *participant;
  // the 1 kHz topics decimated at their writers to the faster of the two rates (in sim time):
  // the loop sends this reader one sample in `every`
  const int every = std::max(
      1, static_cast<int>(
             std::floor(kLoopHz / std::max(options.rates.plot_hz, options.rates.pose_hz))));
  description_reader = std::make_unique<dds::Reader<msg::RobotDescriptionPubSubType>>(
      p, topics::kRobotDescription, topics::kRobotDescription,
      [this](const msg::RobotDescription& d, const SampleInfo&) {
        std::lock_guard<std::mutex> l(mutex);
        description = d;
      });
  state_reader = std::make_unique<dds::Reader<msg::RobotStatePubSubType>>(
      p, topics::kRobotState, topics::kTelemetryProfile,
      [this](const msg::RobotState& s, const SampleInfo&) {
        std::lock_guard<std::mutex> l(mutex);
        state = s;
        state_new = true;
      },
      true, every);
  tank_reader = std::make_unique<dds::Reader<msg::TankStatePubSubType>>(
      p, topics::kTankState, topics::kTelemetryProfile,
      [this](const msg::TankState& s, const SampleInfo&) {
        std::lock_guard<std::mutex> l(mutex);
        tank = s;
        tank_new = true;
      },
      true, every);
  status_reader = std::make_unique<dds::Reader<msg::ControllerStatusPubSubType>>(
      p, topics::kControllerStatus, topics::kTelemetryProfile,
      [this](const msg::ControllerStatus& s, const SampleInfo&) {
        std::lock_guard<std::mutex> l(mutex);
        force_desired = s.force_desired();
        force_measured = s.force_measured();
        com = Eigen::Vector3d(s.com().x(), s.com().y(), s.com().z());
        com_z = s.com().z();
        plan_time = s.plan_time();
      },
      true, every);
  report_reader = std::make_unique<dds::Reader<msg::PassivityReportPubSubType>>(
      p, topics::kPassivityReport, topics::kPassivityReport,
      [this](const msg::PassivityReport& r, const SampleInfo&) {
        std::lock_guard<std::mutex> l(mutex);
        margin = r.independent_margin();
      });
  event_reader = std::make_unique<dds::Reader<msg::EventPubSubType>>(
      p, topics::kEvents, topics::kEvents, [this](const msg::Event& e, const SampleInfo&) {
        std::lock_guard<std::mutex> l(mutex);
        pending.push_back(eventMessage(e));
      });
  param_reader = std::make_unique<dds::Reader<msg::ParameterEventPubSubType>>(
      p, topics::kParameterEvent, topics::kParameterEvent,
      [this](const msg::ParameterEvent& e, const SampleInfo&) {
        std::lock_guard<std::mutex> l(mutex);
        pending.push_back(paramMessage(e));
      });
  verdict_reader = std::make_unique<dds::Reader<msg::ParameterVerdictPubSubType>>(
      p, topics::kParameterVerdict, topics::kParameterVerdict,
      [this](const msg::ParameterVerdict& v, const SampleInfo&) {
        std::lock_guard<std::mutex> l(mutex);
        if (request_client.erase(v.request_id()) == 0) return;  // another tool's request
        pending.push_back(verdictMessage(v));
      });
  references_reader = std::make_unique<dds::Reader<msg::ReferencesPubSubType>>(
      p, topics::kReferences, topics::kReferences,
      [this](const msg::References& r, const SampleInfo&) {
        std::lock_guard<std::mutex> l(mutex);
        if (r.replace() && r.part() == 0) timeline.clear();
        try {
          references_problem = wbc_messages::appendMessage(r, timeline);
        } catch (const std::exception& e) {  // a full timeline
          references_problem = e.what();
        }
      });
  try {
    request_writer = std::make_unique<dds::Writer<msg::ParameterRequestPubSubType>>(
        p, topics::kParameterRequest, topics::kParameterRequest);
  } catch (const std::exception& e) {
    // with DDS-Security, an identity without the right to ask (the observer) views read-only
    request_writer_problem = e.what();
  }
}

std::optional<Eigen::Vector3d> LiveView::Impl::handTarget(double t) {
  wbc::SegmentSample sample;
  if (!timeline.evaluate(options.hand_task, t, sample) || sample.dim < 3) return std::nullopt;
  return Eigen::Vector3d(sample.x[0], sample.x[1], sample.x[2]);
}

void LiveView::Impl::tick() {
  const auto now = Clock::now();
  std::optional<msg::RobotDescription> new_description;
  std::deque<nlohmann::json> messages;
  std::optional<SeriesRow> row;
  std::optional<msg::RobotState> pose_state;
  std::optional<Eigen::Vector3d> target, com_now;
  {
    std::lock_guard<std::mutex> l(mutex);
    new_description.swap(description);
    messages.swap(pending);
    if (tank_new && now >= next_row) {
      tank_new = false;
      next_row = nextTick(next_row, now, period(options.rates.plot_hz));
      SeriesRow r;
      r.t = tank->t();
      r.seq = tank->seq();
      r.energy = tank->energy();
      r.e_min = tank->e_min();
      r.e_max = tank->e_max();
      r.alpha = tank->alpha();
      r.beta = tank->beta();
      r.gamma = tank->gamma();
      r.force_desired = force_desired;
      r.force_measured = force_measured;
      r.margin = margin;
      r.com_z = com_z;
      if (state) r.base_z = state->base_position().z();
      row = r;
    }
    if (state_new && now >= next_pose) {
      state_new = false;
      next_pose = nextTick(next_pose, now, period(options.rates.pose_hz));
      pose_state = state;
      target = handTarget(plan_time.value_or(state->t()));
      com_now = com;
    }
  }
  // a box added or removed (the force scenario's block at 32.3 s): the model again
  if (pose_state && !bodies.empty() && bodies.at(pose_state->t()) && scene) {
    model["bodies"] = bodies.json();
    server->broadcast(model.dump());
  }
  if (new_description) {
    try {
      scene.emplace(RobotScene::fromDescription(*new_description));
      robot_name = new_description->robot_name().to_string();
      model = scene->modelMessage(robot_name);
      model["bodies"] = bodies.json();
      server->broadcast(model.dump());
    } catch (const std::exception& e) {
      scene.reset();
      server->broadcast(statusMessage(e.what()).dump());
    }
  }
  for (auto& m : messages) {
    const std::string type = m["type"];
    if (type == "event") {
      events.push_back(m);
      server->broadcast(m.dump());
    } else if (type == "param") {
      params[{m["component"], m["name"]}] = m;
      server->broadcast(m.dump());
    } else if (type == "verdict") {
      const unsigned id = m["request_id"];
      if (const auto it = open_requests.find(id); it != open_requests.end()) {
        server->send(it->second.client, m.dump());
        open_requests.erase(it);
      }
    }
  }
  for (auto it = open_requests.begin(); it != open_requests.end();) {
    if (now - it->second.sent > std::chrono::duration<double>(options.request_timeout_s)) {
      server->send(it->second.client,
                   verdictMessage(it->first, it->second.component, it->second.name, "no_answer",
                                  "no verdict within " + std::to_string(options.request_timeout_s) +
                                      " s (is the component running?)")
                       .dump());
      it = open_requests.erase(it);
    } else {
      ++it;
    }
  }
  if (row && !rows.empty() && row->t < rows.back().t) {
    // a new run on the domain (its clock started again): the charts start over with it; the
    // event list keeps both runs' events
    rows.clear();
    server->broadcast(nlohmann::json{{"type", "reset"}}.dump());
    if (!model.is_null()) server->broadcast(model.dump());
    for (const auto& e : events) server->broadcast(e.dump());
  }
  if (row) {
    rows.push_back(*row);
    if (rows.size() > options.history_rows)
      rows.erase(rows.begin(), rows.begin() + static_cast<long>(rows.size() / 10));
    server->broadcast(seriesMessage(rows, rows.size() - 1).dump());
  }
  if (pose_state && scene && server->clients() > 0) {  // a newcomer's first pose: onOpen
    nlohmann::json pose;
    std::string why;
    if (scene->poseMessage(*pose_state, target, com_now, pose, why)) {
      server->broadcast(pose.dump(), true);
    } else if (why != last_problem) {
      server->broadcast(statusMessage("a robot_state the viewer cannot draw: " + why).dump());
    }
    last_problem = why;
  }
}

void LiveView::Impl::onOpen(int client) {
  const auto& o = options.dds;
  server->send(client, helloMessage("live", "domain " + std::to_string(o.domain) + " " + o.ns,
                                    options.rates.plot_hz, options.rates.pose_hz, std::nullopt)
                           .dump());
  if (!model.is_null()) server->send(client, model.dump());
  for (const auto& [key, m] : params) server->send(client, m.dump());
  for (const auto& e : events) server->send(client, e.dump());
  if (!rows.empty()) server->send(client, seriesMessage(rows).dump());
  if (scene) {  // the pose of the newest state, now
    std::optional<msg::RobotState> s;
    std::optional<Eigen::Vector3d> c, target;
    {
      std::lock_guard<std::mutex> l(mutex);
      s = state;
      c = com;
      if (s) target = handTarget(plan_time.value_or(s->t()));
    }
    nlohmann::json pose;
    std::string why;
    if (s && scene->poseMessage(*s, target, c, pose, why)) server->send(client, pose.dump());
  }
  if (!request_writer_problem.empty())
    server->send(client, statusMessage("read-only: " + request_writer_problem).dump());
}

void LiveView::Impl::onMessage(int client, const std::string& text) {
  const auto m = nlohmann::json::parse(text, nullptr, false);
  if (m.is_discarded() || !m.is_object() || !m.contains("type") || !m["type"].is_string()) {
    server->send(client, statusMessage("passid view: not a JSON message with a type").dump());
    return;
  }
  const std::string type = m["type"];
  if (type != "set_param") {
    server->send(client, statusMessage("passid view: '" + type + "' is for a replay").dump());
    return;
  }
  const std::string component = m.value("component", ""), name = m.value("name", "");
  const auto refuse = [&](const std::string& why) {
    server->send(client, verdictMessage(0, component, name, "invalid", why).dump());
  };
  if (component.empty() || name.empty()) return refuse("set_param needs a component and a name");
  if (component.size() > 63 || name.size() > 127) return refuse("component or name too long");
  msg::ParameterRequest request;
  if (m.contains("values")) {
    if (!m["values"].is_array() || m["values"].size() > 64)
      return refuse("values must be an array of at most 64 numbers");
    std::vector<double> values;
    for (const auto& v : m["values"]) {
      if (!v.is_number()) return refuse("values must be numbers (" + v.dump() + " is not)");
      values.push_back(v.get<double>());  // non-finite cannot come through JSON
    }
    request.values(values);
  }
  if (m.contains("text")) {
    if (!m["text"].is_string() || m["text"].get<std::string>().size() > 63)
      return refuse("text must be a string of at most 63 characters");
    request.text(m["text"].get<std::string>());
  }
  if (!request_writer) return refuse("read-only: " + request_writer_problem);
  request.request_id(cli::freshRequestId());
  request.requester(cli::requesterName(options.dds));
  request.component_name(component);
  request.name(name);
  {
    std::lock_guard<std::mutex> l(mutex);
    request_client[request.request_id()] = client;
  }
  open_requests[request.request_id()] = {client, component, name, Clock::now()};
  if (!request_writer->write(request)) return refuse("the request could not be written");
}

LiveView::LiveView(LiveViewOptions options, WebServerOptions server)
    : impl_(std::make_unique<Impl>()) {
  impl_->options = std::move(options);
  if (impl_->options.dds.name.empty()) impl_->options.dds.name = "view";
  if (!impl_->options.scenario_file.empty()) {
    impl_->bodies = WorldBodies::fromScenario(impl_->options.scenario_file);
    impl_->bodies.at(0.0);
  }
  impl_->participant = std::make_unique<dds::Participant>(impl_->options.dds);
  impl_->connect();
  impl_->server = serveSource(std::move(server), impl_.get());
}

LiveView::~LiveView() = default;

unsigned short LiveView::port() const {
  return impl_->server->port();
}

}  // namespace passid::view
