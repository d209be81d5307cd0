// toRunSamples, the command check and the summary JSON of a recorded run.
#include "passid/cli/run_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <unordered_map>

#include "passid/dds/topics.hpp"
#include "passid/dynamics/configuration.hpp"
#include "passid/dynamics/urdf_loader.hpp"
#include "passid/run_analysis/run_analysis.hpp"
#include "passid/sim_bridge/plant_config.hpp"
#include "passid/wbc/reference_timeline.hpp"

namespace passid::cli {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double groundHeight(const scenario::Scenario& s) {
  try {
    return sim_bridge::loadPlantConfig(s.sim_config, s.sim_overrides).ground.height;
  } catch (const std::exception&) {
    return 0.0;
  }
}

/// null for "never" (negative) and non-finite values.
json timeOrNull(double x) {
  return (x >= 0.0 && std::isfinite(x)) ? json(x) : json(nullptr);
}
json numberOrNull(double x) {
  return std::isfinite(x) ? json(x) : json(nullptr);
}

}  // namespace

planning::ScriptInfo scenarioScript(const scenario::Scenario& s) {
  const sim_bridge::PlantConfig plant = sim_bridge::loadPlantConfig(s.sim_config, s.sim_overrides);
  const dynamics::Model model = dynamics::buildModelFromUrdfFile(plant.urdf);
  // q0: the robot's half-sitting (the hand moves are solved from there, as the planner does)
  Eigen::VectorXd q0 = dynamics::neutralConfiguration(model);
  q0.head<3>() = plant.half_sitting_base_position;
  q0.segment<4>(3) = plant.half_sitting_base_quaternion_xyzw;
  for (const auto& [name, value] : plant.half_sitting_joints)
    if (const auto id = model.jointId(name)) q0[7 + *id] = value;
  wbc::ReferenceTimeline timeline;
  return planning::buildScriptedTimeline(s, model, q0, timeline);
}

run_analysis::RunSamples toRunSamples(const scenario::Scenario& s, const RecordedRun& run) {
  return toRunSamples(run, groundHeight(s));
}

run_analysis::RunSamples toRunSamples(const RecordedRun& run, double ground) {
  std::unordered_map<std::uint64_t, std::size_t> state_at, tank_at;
  for (std::size_t k = 0; k < run.states.size(); ++k) state_at.emplace(run.states[k].seq, k);
  for (std::size_t k = 0; k < run.tanks.size(); ++k) tank_at.emplace(run.tanks[k].seq, k);
  run_analysis::RunSamples r;
  const std::size_t n = run.statuses.size();  // (RunSamples::reserve lives with the plant)
  for (auto* v : {&r.t, &r.force_desired, &r.force_measured, &r.e_tank, &r.alpha, &r.beta, &r.gamma,
                  &r.base_height, &r.port_power, &r.h, &r.h_dot, &r.step_time_us, &r.s, &r.s_paper,
                  &r.lambda_kp, &r.contact_residual, &r.plan_time})
    v->reserve(n);
  for (const StatusRow& c : run.statuses) {
    const auto st = state_at.find(c.seq);
    const auto tk = tank_at.find(c.seq);
    const TankRow* tank = tk == tank_at.end() ? nullptr : &run.tanks[tk->second];
    r.t.push_back(c.t);
    r.force_desired.push_back(c.force_desired);
    r.force_measured.push_back(c.force_measured);
    r.e_tank.push_back(tank ? tank->energy : kNaN);
    r.alpha.push_back(tank ? tank->alpha : kNaN);
    r.beta.push_back(tank ? tank->beta : kNaN);
    r.gamma.push_back(tank ? tank->gamma : kNaN);
    r.base_height.push_back(st == state_at.end() ? kNaN : run.states[st->second].base_z - ground);
    r.port_power.push_back(tank ? tank->port_power : kNaN);
    r.h.push_back(tank ? tank->h : kNaN);
    r.h_dot.push_back(tank ? tank->h_dot : kNaN);
    r.s.push_back(tank ? tank->s : kNaN);
    r.lambda_kp.push_back(tank ? tank->lambda_kp_min_eig : kNaN);
    r.s_paper.push_back(tank ? tank->s_paper : kNaN);
    r.contact_residual.push_back(c.contact_residual);
    r.plan_time.push_back(c.plan_time);
    r.step_time_us.push_back(c.total_us);
    r.com.emplace_back(c.com_x, c.com_y, c.com_z);
    auto v = [](const Point3& p) { return Eigen::Vector3d(p.x, p.y, p.z); };
    r.com_reference.push_back(v(c.com_reference));
    r.left_foot.push_back(v(c.left_sole));
    r.right_foot.push_back(v(c.right_sole));
    r.left_foot_ref.push_back(v(c.left_sole_reference));
    r.right_foot_ref.push_back(v(c.right_sole_reference));
    r.base_position.push_back(st == state_at.end() ? Eigen::Vector3d::Constant(kNaN)
                                                   : v(run.states[st->second].base));
    r.tool_position.emplace_back(kNaN, kNaN, kNaN);
    // no ground truth recorded for this cycle: no error either (NaN)
    const StateRow* truth = st == state_at.end() ? nullptr : &run.states[st->second];
    run_analysis::addBaseErrors(r, truth ? truth->base_q : c.base_q,
                                truth ? truth->base_v : c.base_v, c.base_q, c.base_v,
                                c.base_estimated && truth);
    r.status.push_back(c.step_status);
  }
  return r;
}

CommandCheck checkCommandsPerState(const RecordedRun& run) {
  std::vector<std::uint64_t> states;
  states.reserve(run.states.size());
  for (const StateRow& s : run.states) states.push_back(s.seq);
  std::sort(states.begin(), states.end());
  states.erase(std::unique(states.begin(), states.end()), states.end());
  if (!states.empty()) states.pop_back();
  std::unordered_map<std::uint64_t, int> commands;
  for (std::uint64_t seq : run.command_seqs) ++commands[seq];
  std::uint64_t lost = 0;  // commands the controller wrote that the recorder never received
  for (const TopicStats& t : run.topics)
    if (t.topic == "joint_command") lost = t.lost + t.dropped;
  CommandCheck check;
  check.states = states.size();
  std::uint64_t absent = 0;
  auto inUnsentBatch = [&](std::uint64_t seq) {
    for (std::uint64_t end : run.unfinished_command_ends)
      if (seq > end && seq < end + static_cast<std::uint64_t>(dds::topics::kTelemetryBatch))
        return true;
    return false;
  };
  for (std::uint64_t seq : states) {
    const auto it = commands.find(seq);
    if (it == commands.end() && inUnsentBatch(seq))
      ++check.in_unsent_batch;
    else if (it == commands.end())
      ++absent;
    else if (it->second > 1)
      check.duplicate += static_cast<std::uint64_t>(it->second - 1);
  }
  check.lost_by_recorder = std::min(absent, lost);
  check.not_sent = absent - check.lost_by_recorder;
  return check;
}

json summaryJson(const scenario::Scenario& s, const RecordedRun& run,
                 const std::string& monitor_json, const std::string& end_reason) {
  run_analysis::RunEvents events;
  for (const EventRow& e : run.events) {
    if (e.kind == "fell" && !events.fell) {
      events.fell = true;
      events.fall_time = e.t;
      events.fall_reason = e.text;
    }
    if (e.kind == "contact_lost" && events.contact_loss_time < 0.0) {
      events.contact_loss_time = e.t;
      events.contact_loss_reason = e.text;
    }
  }
  for (const StateRow& st : run.states)
    if ((st.flags & 1) != 0 && (!events.fell || st.t < events.fall_time)) {
      events.fell = true;
      events.fall_time = st.t;
      events.fall_reason = "STATE_FALLEN";
      break;
    }
  if (events.contact_loss_time < 0.0)
    for (const StatusRow& c : run.statuses)
      if (c.contact_lost) {
        events.contact_loss_time = c.t;
        events.contact_loss_reason = "controller_status.contact_lost";
        break;
      }

  // the robot's height from every robot_state, not only where the controller published a status
  // (a stopped or killed controller publishes none while the robot goes down)
  const double ground = groundHeight(s);
  double state_min_height = std::numeric_limits<double>::infinity(), state_fall_time = -1.0;
  for (const StateRow& st : run.states) {
    const double h = st.base_z - ground;
    state_min_height = std::min(state_min_height, h);
    if (h < s.monitor.fall_height && state_fall_time < 0.0) state_fall_time = st.t;
  }
  if (state_fall_time >= 0.0 && (!events.fell || state_fall_time < events.fall_time)) {
    events.fell = true;
    events.fall_time = state_fall_time;
    events.fall_reason = "base below monitor.fall_height (robot_state)";
  }

  const run_analysis::RunSamples samples = toRunSamples(run, ground);
  run_analysis::RunSummary sum;
  sum.mode = s.mode;
  std::string analysis_error;
  try {
    sum = run_analysis::summarise(s, scenarioScript(s), samples, events);
  } catch (const std::exception& e) {  // the recorded data stays; the analysis says why not
    analysis_error = e.what();
  }

  // The monitor's verdicts: its summary file, else its last passivity_report (a lost report
  // leaves them null, never 0).
  json monitor = nullptr;
  if (!monitor_json.empty() && fs::exists(monitor_json)) {
    try {
      std::ifstream f(monitor_json);
      monitor = json::parse(f);
    } catch (const std::exception&) {
      monitor = nullptr;
    }
  }
  json independent_violations = nullptr, independent_margin_min = nullptr,
       consistency_violations = nullptr, independent_work = nullptr, unchecked_time = nullptr,
       balance_violations = nullptr, balance_max = nullptr, storage_floor_min = nullptr;
  std::string passivity_source = "none";
  if (monitor.is_object() && monitor.contains("independent_violations")) {
    independent_violations = monitor["independent_violations"];
    independent_margin_min = monitor.value("independent_margin_min", json(nullptr));
    consistency_violations = monitor.value("consistency_violations", json(nullptr));
    independent_work = monitor.value("independent_work", json(nullptr));
    unchecked_time = monitor.value("unchecked_time", json(nullptr));
    balance_violations = monitor.value("balance_violations", json(nullptr));
    balance_max = monitor.value("balance_max", json(nullptr));
    storage_floor_min = monitor.value("storage_floor_min", json(nullptr));
    passivity_source = "monitor.json";
  }
  // Without monitor.json the run was not checked to its end (the monitor stopped, or never
  // wrote its summary): the verdicts stay null; its last report is kept as what it is, partial.
  json partial_report = nullptr;
  if (passivity_source == "none" && run.last_report)
    partial_report = {{"t", run.last_report->t},
                      {"independent_violations", run.last_report->independent_violations},
                      {"consistency_violations", run.last_report->consistency_violations},
                      {"independent_checked", run.last_report->independent_checked}};

  std::uint64_t dropped = 0, lost = 0, gaps = 0, received = 0, rejected = 0;
  json topics = json::object();
  for (const TopicStats& t : run.topics) {
    dropped += t.dropped;
    lost += t.lost;
    gaps += t.seq_gaps;
    received += t.received;
    rejected += t.invalid + t.implausible;
    topics[t.topic] = {
        {"received", t.received},
        {"written", t.written},
        {"dropped", t.dropped},
        {"lost", t.lost},
        {"seq_gaps", t.seq_gaps},
        {"repeated", t.repeated},
        {"invalid", t.invalid},
        {"implausible", t.implausible},
        {"file", t.file},
        {"rejected_file", t.rejected_file.empty() ? json(nullptr) : json(t.rejected_file)}};
  }
  const CommandCheck cmd = checkCommandsPerState(run);
  double duration = 0.0;
  if (!run.states.empty()) duration = run.states.back().t - run.states.front().t;

  json j;
  j["scenario"] = s.name;
  j["scenario_file"] = s.file;
  // the mode as it was: the controller's own report of each cycle (tank_state.mode)
  json mode_changes = json::array();
  std::string mode = s.mode;
  for (std::size_t k = 0; k < run.tanks.size(); ++k) {
    const std::string m = run.tanks[k].mode == 0 ? "passive" : "classic";
    if (k == 0)
      mode = m;
    else if (m != (run.tanks[k - 1].mode == 0 ? "passive" : "classic"))
      mode_changes.push_back({{"t", run.tanks[k].t}, {"mode", m}});
  }
  j["mode"] = mode;
  j["mode_changes"] = mode_changes;
  j["end_reason"] = end_reason;
  j["complete"] = (end_reason == "scenario_end" || end_reason == "fell") && run.write_error.empty();
  j["write_error"] = run.write_error.empty() ? json(nullptr) : json(run.write_error);
  if (!analysis_error.empty()) j["analysis_error"] = analysis_error;
  // summarise() saw the events above; without a status sample it ran on nothing: the states say
  const bool fell = sum.fell || events.fell;
  const double fall_time = sum.fell && (!events.fell || sum.fall_time < events.fall_time)
                               ? sum.fall_time
                               : events.fall_time;
  j["fell"] = fell;
  j["fall_time"] = fell ? timeOrNull(fall_time) : json(nullptr);
  j["fall_reason"] = !fell                                    ? ""
                     : sum.fell && fall_time == sum.fall_time ? sum.fall_reason
                                                              : events.fall_reason;
  const double min_height =
      std::min(state_min_height, sum.cycles > 0 ? sum.min_base_height : state_min_height);
  j["min_base_height"] =
      run.states.empty() && sum.cycles == 0 ? json(nullptr) : numberOrNull(min_height);
  j["force_rms_10n"] = sum.force_rms_10n >= 0.0 ? json(sum.force_rms_10n) : json(nullptr);
  j["force_rms_30n"] = sum.force_rms_30n >= 0.0 ? json(sum.force_rms_30n) : json(nullptr);
  j["contact_loss_time"] = timeOrNull(sum.contact_loss_time);
  j["contact_loss_detect_delay"] =
      sum.contact_loss_time >= 0.0 ? json(sum.contact_loss_detect_delay) : json(nullptr);
  j["contact_loss_reason"] = sum.contact_loss_reason;
  const bool analysed = sum.cycles > 0 && analysis_error.empty();
  j["walk"] = sum.walk;
  auto walkFigure = [&](double x) {
    return sum.walk && analysed && x >= 0.0 ? json(x) : json(nullptr);
  };
  j["distance_x"] = walkFigure(sum.distance_x);
  j["com_rms"] = walkFigure(sum.com_rms);
  j["feet_rms"] = walkFigure(sum.feet_rms);
  j["beta_zero_time"] = walkFigure(sum.beta_zero_time);
  j["steps_planned"] = sum.steps_planned;
  j["tank_min"] = analysed ? json(sum.tank_min) : json(nullptr);
  j["tank_max"] = analysed ? json(sum.tank_max) : json(nullptr);
  // passivity: the monitor's independent check (plant states against the declared storage),
  // its consistency check (the controller's own rate), and the same rate from the recording
  j["independent_violations"] = independent_violations;
  j["independent_margin_min"] = independent_margin_min;
  j["independent_work"] = independent_work;
  j["unchecked_time"] = unchecked_time;
  j["balance_violations"] = balance_violations;
  j["balance_max"] = balance_max;
  j["storage_floor_min"] = storage_floor_min;
  j["consistency_violations"] = consistency_violations;
  j["passivity_source"] = passivity_source;
  j["passivity_checked"] = passivity_source == "monitor.json";
  j["passivity_partial_report"] = partial_report;
  j["recorded_consistency_violations"] = sum.consistency_violations;
  j["worst_rate_excess"] = sum.worst_rate_excess;
  j["storage_min"] = analysed ? numberOrNull(sum.storage_min) : json(nullptr);
  j["lambda_kp_min_eig"] = analysed ? numberOrNull(sum.lambda_kp_min_eig) : json(nullptr);
  j["storage_paper_min"] = analysed ? numberOrNull(sum.storage_paper_min) : json(nullptr);
  j["valve_reversals_per_s"] = analysed ? json(sum.valve_reversals_per_s) : json(nullptr);
  j["beta_min"] = analysed ? json(sum.beta_min) : json(nullptr);
  j["recovery_time"] = analysed ? timeOrNull(sum.recovery_time) : json(nullptr);
  j["com_drop_max"] = analysed ? json(sum.com_drop_max) : json(nullptr);
  auto estimateFigure = [&](double x) { return analysed && x >= 0.0 ? json(x) : json(nullptr); };
  j["base_position_error_rms"] = estimateFigure(sum.base_position_error_rms);
  j["base_orientation_error_rms"] = estimateFigure(sum.base_orientation_error_rms);
  j["base_velocity_error_rms"] = estimateFigure(sum.base_velocity_error_rms);
  j["contact_residual_max"] = analysed ? numberOrNull(sum.contact_residual_max) : json(nullptr);
  j["monitor"] = monitor;
  j["fallbacks"] = sum.fallbacks;
  j["bad_states"] = sum.bad_states;
  // the sim's own timing (event `timing`): steps taken without the command for their state,
  // and the state-to-command latency it measured; null when the run has no such event
  j["late_commands"] = nullptr;
  j["rejected_commands"] = nullptr;  // commands the sim refused (non-finite, beyond the limits)
  j["timed_cycles"] = nullptr;
  j["state_to_command_p50_us"] = nullptr;
  j["state_to_command_p99_us"] = nullptr;
  for (const EventRow& e : run.events) {
    if (e.kind != "timing") continue;
    std::istringstream fields(e.text);
    for (std::string field; fields >> field;) {
      const std::size_t eq = field.find('=');
      if (eq == std::string::npos) continue;
      const std::string key = field.substr(0, eq), value = field.substr(eq + 1);
      char* end = nullptr;
      const double x = std::strtod(value.c_str(), &end);
      if (end == value.c_str() || *end != '\0' || !std::isfinite(x)) continue;  // not a number
      if (key == "late_commands" || key == "cycles" || key == "rejected_commands")
        j[key == "cycles" ? "timed_cycles" : key] = static_cast<long long>(x);
      else if (key == "state_to_command_p50_us" || key == "state_to_command_p99_us")
        j[key] = x;
    }
  }
  j["step_time_median_us"] = analysed ? json(sum.step_time_median_us) : json(nullptr);
  j["step_time_p99_us"] = analysed ? json(sum.step_time_p99_us) : json(nullptr);
  j["real_time_factor"] = run.real_time_factor;
  j["wall_time_s"] = run.wall_time_s;
  j["duration"] = duration;
  j["samples"] = received;
  j["control_cycles"] = sum.cycles;
  // lost: what the writers wrote and the recorder never got (their DDS sequence numbers); a gap
  // in the samples' own seq may also be a state the controller skipped (seq_gaps, information)
  j["dropped_samples"] = dropped + lost;
  j["recorder_queue_drops"] = dropped;
  j["lost_samples"] = lost;
  j["seq_gaps"] = gaps;
  j["rejected_samples"] = rejected;
  j["commands_per_state"] = {
      {"states", cmd.states},
      {"not_sent", cmd.not_sent},
      {"duplicate", cmd.duplicate},
      {"lost_by_recorder", cmd.lost_by_recorder},
      {"in_unsent_batch", cmd.in_unsent_batch},
      {"ok", cmd.not_sent == 0 && cmd.in_unsent_batch == 0 && cmd.states > 0}};
  j["topics"] = topics;
  return j;
}

std::string describeSummary(const json& j) {
  auto num = [](const json& x, int precision = 3) {
    if (x.is_null()) return std::string("-");
    std::ostringstream o;
    o.precision(precision);
    o << std::fixed << x.get<double>();
    return o.str();
  };
  std::ostringstream o;
  std::string changes;
  for (const auto& c : j.value("mode_changes", json::array()))
    changes += ", " + c["mode"].get<std::string>() + " from " + num(c["t"]) + " s";
  o << "mode " << j["mode"].get<std::string>()
    << (changes.empty() ? "" : " (" + changes.substr(2) + ")") << ": "
    << j["end_reason"].get<std::string>() << (j.value("complete", true) ? "" : " (incomplete)")
    << ", " << num(j["duration"], 2) << " s sim in " << num(j["wall_time_s"], 2)
    << " s wall (real-time factor " << num(j["real_time_factor"], 2) << ")\n"
    << "  fell: " << (j["fell"].get<bool>() ? "yes at " + num(j["fall_time"]) + " s" : "no")
    << ", min base height " << num(j["min_base_height"]) << " m\n";
  if (j.value("walk", false))
    o << "  walk: " << j["steps_planned"].get<int>() << " steps, base travelled "
      << num(j["distance_x"]) << " m; CoM tracking RMS " << num(j["com_rms"], 4) << " m, feet "
      << num(j["feet_rms"], 4) << " m; beta at 0 for " << num(j["beta_zero_time"]) << " s\n";
  else
    o << "  force RMS: 10 N plateau " << num(j["force_rms_10n"]) << " N, 30 N plateau "
      << num(j["force_rms_30n"]) << " N\n"
      << "  contact loss detected " << num(j["contact_loss_detect_delay"])
      << " s after the block's removal\n";
  auto count = [](const json& x) { return x.is_null() ? std::string("-") : x.dump(); };
  if (!j.value("passivity_checked", true)) {
    o << "  passivity: NOT CHECKED to the end (no monitor.json: the monitor stopped or never "
         "wrote its summary)";
    const json& r = j["passivity_partial_report"];
    if (!r.is_null())
      o << "; its last report, at t = " << num(r["t"])
        << " s: " << count(r["independent_violations"]) << " independent violations";
    o << "\n";
  }
  o << "  passivity, independent check: " << count(j["independent_violations"])
    << " violations, margin min " << num(j["independent_margin_min"], 4) << " J, delivered "
    << num(j["independent_work"], 4) << " J, unchecked " << num(j["unchecked_time"], 3)
    << " s\n  balance against the declared storage: " << count(j["balance_violations"])
    << " violations, max " << num(j["balance_max"], 4)
    << " J; consistency check: " << count(j["consistency_violations"]) << " violations ("
    << j["passivity_source"].get<std::string>() << ")\n"
    << "  storage S min " << num(j["storage_min"], 4) << " J, min eig sym(Lambda Kp) "
    << num(j["lambda_kp_min_eig"], 4) << "; tank [" << num(j["tank_min"]) << ", "
    << num(j["tank_max"]) << "] J\n"
    << "  valves " << num(j["valve_reversals_per_s"], 2) << " reversals/s, beta min "
    << num(j["beta_min"]) << "; recovery " << num(j["recovery_time"], 2)
    << " s, CoM height error max " << num(j["com_drop_max"], 4) << " m\n";
  if (!j.value("base_position_error_rms", json(nullptr)).is_null())
    o << "  base estimate error RMS: position " << num(j["base_position_error_rms"], 4)
      << " m, orientation " << num(j["base_orientation_error_rms"], 4) << " rad, velocity "
      << num(j["base_velocity_error_rms"], 4) << " m/s\n";
  o << "  step time median " << num(j["step_time_median_us"], 1) << " us, p99 "
    << num(j["step_time_p99_us"], 1) << " us; state to command median "
    << num(j.value("state_to_command_p50_us", json(nullptr)), 1) << " us, p99 "
    << num(j.value("state_to_command_p99_us", json(nullptr)), 1) << " us; late commands "
    << count(j.value("late_commands", json(nullptr))) << " of "
    << count(j.value("timed_cycles", json(nullptr))) << "\n"
    << "  samples " << j["samples"].get<std::uint64_t>() << ", dropped "
    << j["dropped_samples"].get<std::uint64_t>() << ", rejected "
    << j.value("rejected_samples", std::uint64_t{0})
    << "; commands per state: " << j["commands_per_state"]["not_sent"].get<std::uint64_t>()
    << " not sent by the controller, "
    << j["commands_per_state"]["lost_by_recorder"].get<std::uint64_t>() << " lost by the recorder, "
    << j["commands_per_state"].value("in_unsent_batch", std::uint64_t{0})
    << " in a killed controller's unsent batch, "
    << j["commands_per_state"]["duplicate"].get<std::uint64_t>() << " duplicate of "
    << j["commands_per_state"]["states"].get<std::uint64_t>() << "\n";
  if (const json e = j.value("write_error", json(nullptr)); !e.is_null())
    o << "  the run folder is incomplete: " << e.get<std::string>() << "\n";
  return o.str();
}

json compareJson(const json& passive, const json& classic) {
  json c;
  c["passive"] = passive;
  c["classic"] = classic;
  json diff = json::object();
  for (const char* key : {"fell",
                          "fall_time",
                          "force_rms_10n",
                          "force_rms_30n",
                          "contact_loss_detect_delay",
                          "tank_min",
                          "tank_max",
                          "independent_violations",
                          "independent_margin_min",
                          "balance_violations",
                          "consistency_violations",
                          "storage_min",
                          "lambda_kp_min_eig",
                          "step_time_median_us",
                          "step_time_p99_us",
                          "real_time_factor",
                          "min_base_height",
                          "distance_x",
                          "com_rms",
                          "feet_rms",
                          "beta_zero_time",
                          "base_position_error_rms",
                          "base_velocity_error_rms"})
    diff[key] = {{"passive", passive.value(key, json(nullptr))},
                 {"classic", classic.value(key, json(nullptr))}};
  c["comparison"] = diff;
  const bool pf = passive.value("fell", false), cf = classic.value("fell", false);
  c["verdict"] = std::string("passive ") + (pf ? "fell" : "stayed up") + ", classic " +
                 (cf ? "fell" : "stayed up");
  return c;
}

std::string describeComparison(const json& c) {
  std::ostringstream o;
  o << "comparison (passive | classic): " << c["verdict"].get<std::string>() << "\n";
  for (const auto& [key, v] : c["comparison"].items())
    o << "  " << key << ": " << v["passive"].dump() << " | " << v["classic"].dump() << "\n";
  return o.str();
}

}  // namespace passid::cli
