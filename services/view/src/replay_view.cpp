// The run's series rows are built once at load (a TankState every 1/plot_hz of sim time, with the
// status, report and state values at its time); playback advances a clock in the server's 10 ms
// tick and sends what lies between the last sent time and the clock.
#include "passid/view/replay_view.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>

#include "passid/cli/robot_description_file.hpp"
#include "passid/view/csv_table.hpp"
#include "passid/view/robot_scene.hpp"
#include "passid/view/view_messages.hpp"
#include "passid/view/world_bodies.hpp"

namespace passid::view {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::optional<CsvTable> optionalTable(const fs::path& file,
                                      const std::vector<std::string>& text = {}) {
  if (!fs::exists(file)) return std::nullopt;
  return CsvTable::read(file.string(), text);
}

/// The value of `column` at the last row of `table` at or before time t (nullopt: none).
std::optional<double> valueAt(const std::optional<CsvTable>& table, const char* column, double t) {
  if (!table || !table->has(column)) return std::nullopt;
  const std::size_t row = table->lastAtOrBefore(table->column("t"), t);
  if (row == table->rows()) return std::nullopt;
  return table->at(row, table->column(column));
}

/// A RobotState from one row of robot_state.csv (the columns msg_csv writes).
msg::RobotState stateFromRow(const CsvTable& s, std::size_t row) {
  const auto v = [&](const std::string& name) { return s.at(row, s.column(name)); };
  msg::RobotState out;
  out.seq(static_cast<std::uint64_t>(v("seq")));
  out.t(v("t"));
  const int nj = static_cast<int>(v("nj"));
  out.nj(static_cast<unsigned short>(std::clamp(nj, 0, 64)));
  out.base_position().x(v("base_px"));
  out.base_position().y(v("base_py"));
  out.base_position().z(v("base_pz"));
  out.base_orientation().x(v("base_qx"));
  out.base_orientation().y(v("base_qy"));
  out.base_orientation().z(v("base_qz"));
  out.base_orientation().w(v("base_qw"));
  out.base_linear_velocity().x(v("base_vx"));
  out.base_linear_velocity().y(v("base_vy"));
  out.base_linear_velocity().z(v("base_vz"));
  out.base_angular_velocity().x(v("base_wx"));
  out.base_angular_velocity().y(v("base_wy"));
  out.base_angular_velocity().z(v("base_wz"));
  for (int i = 0; i < out.nj(); ++i) {
    const std::string k = std::to_string(i);
    out.q()[i] = v("q" + k);
    out.v()[i] = v("v" + k);
    out.tau()[i] = v("tau" + k);
  }
  int n_wrenches = 0;
  while (n_wrenches < 8 && s.has("wrench" + std::to_string(n_wrenches) + "_fx")) ++n_wrenches;
  out.n_wrenches(static_cast<unsigned short>(n_wrenches));
  for (int i = 0; i < n_wrenches; ++i) {
    const std::string k = "wrench" + std::to_string(i) + "_";
    auto& w = out.wrench()[i];
    w.force().x(v(k + "fx"));
    w.force().y(v(k + "fy"));
    w.force().z(v(k + "fz"));
    w.torque().x(v(k + "nx"));
    w.torque().y(v(k + "ny"));
    w.torque().z(v(k + "nz"));
  }
  out.imu_orientation().x(v("imu_qx"));
  out.imu_orientation().y(v("imu_qy"));
  out.imu_orientation().z(v("imu_qz"));
  out.imu_orientation().w(v("imu_qw"));
  out.imu_angular_velocity().x(v("imu_wx"));
  out.imu_angular_velocity().y(v("imu_wy"));
  out.imu_angular_velocity().z(v("imu_wz"));
  out.imu_linear_acceleration().x(v("imu_ax"));
  out.imu_linear_acceleration().y(v("imu_ay"));
  out.imu_linear_acceleration().z(v("imu_az"));
  out.flags(static_cast<std::uint8_t>(v("flags")));
  return out;
}

}  // namespace

struct ReplayView::Impl {
  ViewRates rates;
  std::string source;
  std::optional<CsvTable> states, statuses, reports, events;
  std::vector<SeriesRow> rows;
  std::optional<RobotScene> scene;
  WorldBodies bodies;  // the run's scenario's boxes (summary.json's scenario_file), at t
  nlohmann::json model = nullptr;
  std::string load_note;  // what the folder lacks, told to every page
  double duration = 0.0;

  // the shared clock (server thread)
  double t = 0.0, sent_t = -1.0, speed = 1.0;
  bool playing = true;
  Clock::time_point last_tick = Clock::now(), next_pose{}, next_replay{};
  std::unique_ptr<WebServer> server;

  void load(const fs::path& dir);
  void tick();
  void onOpen(int client);
  void onMessage(int client, const std::string& text);
  /// The model's bodies at time `at`; a change is sent to the pages when `send`.
  void updateBodies(double at, bool send) {
    if (!bodies.at(at) || model.is_null()) return;
    model["bodies"] = bodies.json();
    if (send) out(-1, model);
  }
  /// Every page starts over at time `to`: a reset, then all up to it.
  void seek(double to) {
    t = std::clamp(to, 0.0, duration);
    updateBodies(t, false);
    out(-1, {{"type", "reset"}});
    if (!model.is_null()) out(-1, model);
    sendSpan(-1, -1e300, t);
    sent_t = t;
    next_pose = Clock::now();
  }
  /// Rows, events (t in (from, to]) and the pose at `to`, to one page or all (client < 0).
  void sendSpan(int client, double from, double to);
  nlohmann::json replayMessage() const {
    return {{"type", "replay"},
            {"t", t},
            {"playing", playing},
            {"speed", speed},
            {"duration", duration}};
  }
  void out(int client, const nlohmann::json& m, bool droppable = false) {
    if (client < 0)
      server->broadcast(m.dump(), droppable);
    else
      server->send(client, m.dump(), droppable);
  }
};

void ReplayView::Impl::load(const fs::path& dir) {
  const fs::path topics = dir / "topics";
  if (!fs::is_directory(topics)) {
    std::string runs;
    for (const char* sub : {"passive", "classic"})
      if (fs::is_directory(dir / sub / "topics"))
        runs += (runs.empty() ? "" : ", ") + (dir / sub).string();
    throw std::runtime_error("passid view: " + dir.string() + " has no topics/ folder" +
                             (runs.empty() ? std::string(" (is it a run folder?)")
                                           : "; it holds the runs " + runs + ": give one"));
  }
  const auto tanks = CsvTable::read((topics / "tank_state.csv").string());
  states = optionalTable(topics / "robot_state.csv");
  statuses = optionalTable(topics / "controller_status.csv", {"active_tasks", "active_contacts"});
  reports = optionalTable(topics / "passivity_report.csv");
  events = optionalTable(topics / "events.csv", {"source", "kind", "text"});
  for (const auto* table : {&tanks})
    if (table->droppedLastLine()) load_note += table->path() + ": its last line was cut short. ";
  const int tc = tanks.column("t"), sc = tanks.column("seq");
  const int ec = tanks.column("energy"), emin = tanks.column("e_min"), emax = tanks.column("e_max");
  const int ac = tanks.column("alpha"), bc = tanks.column("beta"), gc = tanks.column("gamma");
  const double step = 1.0 / rates.plot_hz;
  double next = -1e300;
  for (std::size_t i = 0; i < tanks.rows(); ++i) {
    const double ti = tanks.at(i, tc);
    if (ti < next && i + 1 != tanks.rows()) continue;  // the last sample always comes
    next = ti + step - 1e-9;
    SeriesRow r;
    r.t = ti;
    r.seq = static_cast<std::uint64_t>(tanks.at(i, sc));
    r.energy = tanks.at(i, ec);
    r.e_min = tanks.at(i, emin);
    r.e_max = tanks.at(i, emax);
    r.alpha = tanks.at(i, ac);
    r.beta = tanks.at(i, bc);
    r.gamma = tanks.at(i, gc);
    r.force_desired = valueAt(statuses, "force_desired", ti);
    r.force_measured = valueAt(statuses, "force_measured", ti);
    r.com_z = valueAt(statuses, "com_z", ti);
    r.margin = valueAt(reports, "independent_margin", ti);
    r.base_z = valueAt(states, "base_pz", ti);
    rows.push_back(r);
  }
  duration = rows.empty() ? 0.0 : rows.back().t;
  if (states && states->rows() > 0)
    duration = std::max(duration, states->at(states->rows() - 1, states->column("t")));
  try {
    const auto description = cli::readRobotDescription(topics.string());
    scene.emplace(RobotScene::fromDescription(description));
    model = scene->modelMessage(description.robot_name().to_string());
  } catch (const std::exception& e) {
    load_note += std::string("no robot drawn: ") + e.what() + ". ";
  }
  if (!states) load_note += "no robot_state.csv: no robot drawn. ";
  try {
    std::ifstream in(dir / "summary.json");
    const auto summary = nlohmann::json::parse(in);
    bodies = WorldBodies::fromScenario(summary.at("scenario_file").get<std::string>());
  } catch (const std::exception& e) {
    load_note +=
        std::string("no world bodies drawn (the scenario of summary.json: ") + e.what() + "). ";
  }
  updateBodies(0.0, false);
  // the columns playback reads, checked now: a bad folder is said at start, not every tick
  if (events)
    for (const char* c : {"t", "source", "kind", "text", "value"}) (void)events->column(c);
  if (states && states->rows() > 0) (void)stateFromRow(*states, 0);
}

void ReplayView::Impl::sendSpan(int client, double from, double to) {
  // rows with t in (from, to]
  const auto first = std::upper_bound(rows.begin(), rows.end(), from,
                                      [](double x, const SeriesRow& r) { return x < r.t; });
  const auto last = std::upper_bound(rows.begin(), rows.end(), to,
                                     [](double x, const SeriesRow& r) { return x < r.t; });
  if (first < last) {
    nlohmann::json batch = nlohmann::json::array();
    for (auto it = first; it != last; ++it) batch.push_back(rowJson(*it));
    out(client, {{"type", "series"}, {"rows", std::move(batch)}});
  }
  if (events) {
    const int tc = events->column("t"), vc = events->column("value");
    const int src = events->column("source"), kc = events->column("kind"),
              xc = events->column("text");
    for (std::size_t i = 0; i < events->rows(); ++i) {
      const double te = events->at(i, tc);
      if (te > from && te <= to) {
        msg::Event e;
        e.t(te);
        e.source(events->text(i, src));
        e.kind(events->text(i, kc));
        e.text(events->text(i, xc));
        e.value(events->at(i, vc));
        out(client, eventMessage(e));
      }
    }
  }
}

void ReplayView::Impl::tick() {
  const auto now = Clock::now();
  const double dt = std::chrono::duration<double>(now - last_tick).count();
  last_tick = now;
  if (playing) {
    t = std::min(duration, t + dt * speed);
    if (t >= duration) playing = false;
  }
  if (t > sent_t) {
    sendSpan(-1, sent_t, t);
    sent_t = t;
    updateBodies(t, true);
  }
  if (now >= next_pose && states && scene) {
    next_pose = now + std::chrono::duration_cast<Clock::duration>(
                          std::chrono::duration<double>(1.0 / rates.pose_hz));
    const std::size_t row = states->lastAtOrBefore(states->column("t"), t);
    if (row < states->rows()) {
      const msg::RobotState s = stateFromRow(*states, row);
      std::optional<Eigen::Vector3d> com;
      if (const auto x = valueAt(statuses, "com_x", s.t())) {
        com = Eigen::Vector3d(*x, *valueAt(statuses, "com_y", s.t()),
                              *valueAt(statuses, "com_z", s.t()));
      }
      nlohmann::json pose;
      std::string why;
      if (scene->poseMessage(s, std::nullopt, com, pose, why)) out(-1, pose, true);
    }
  }
  if (now >= next_replay) {
    next_replay = now + std::chrono::milliseconds(200);
    out(-1, replayMessage());
  }
}

void ReplayView::Impl::onOpen(int client) {
  out(client, helloMessage("replay", source, rates.plot_hz, rates.pose_hz, duration));
  if (!model.is_null()) out(client, model);
  if (!load_note.empty()) out(client, statusMessage(load_note));
  sendSpan(client, -1e300, sent_t);
  out(client, replayMessage());
  next_pose = Clock::now();  // the newcomer gets a pose at once
}

void ReplayView::Impl::onMessage(int client, const std::string& text) {
  const auto m = nlohmann::json::parse(text, nullptr, false);
  if (m.is_discarded() || !m.is_object() || !m.contains("type") || !m["type"].is_string()) {
    out(client, statusMessage("passid view: not a JSON message with a type"));
    return;
  }
  const std::string type = m["type"];
  if (type == "play") {
    if (t >= duration) seek(0.0);  // from the start again
    playing = true;
  } else if (type == "pause") {
    playing = false;
  } else if (type == "seek" && m.contains("t") && m["t"].is_number()) {
    seek(m["t"].get<double>());
  } else if (type == "speed" && m.contains("value") && m["value"].is_number() &&
             m["value"].get<double>() > 0.0 && m["value"].get<double>() <= 100.0) {
    speed = m["value"].get<double>();
  } else if (type == "set_param") {
    out(client, verdictMessage(0, m.value("component", ""), m.value("name", ""), "invalid",
                               "a replay sets no parameters"));
    return;
  } else {
    out(client, statusMessage("passid view: cannot do '" + text.substr(0, 80) + "' in a replay"));
    return;
  }
  out(-1, replayMessage());
}

ReplayView::ReplayView(const std::string& run_dir, ViewRates rates, WebServerOptions server)
    : impl_(std::make_unique<Impl>()) {
  impl_->rates = rates;
  impl_->source = fs::absolute(run_dir).lexically_normal().string();
  impl_->load(run_dir);
  impl_->server = serveSource(std::move(server), impl_.get());
}

ReplayView::~ReplayView() = default;
unsigned short ReplayView::port() const {
  return impl_->server->port();
}
double ReplayView::duration() const {
  return impl_->duration;
}

}  // namespace passid::view
