// Issue #6, runtime reconfiguration: planner + controller + sim + passivity monitor in lockstep
// over DDS. From this process a ParameterRequest writer changes controller gains while the loop
// runs: valid changes (tasks.com.kd, a Kp increase of tasks.posture.kp) are accepted, ramped and
// reported; invalid ones (unknown name, NaN, negative gain, wrong size, a change the tank cannot
// pay) are rejected with a reason and the old value is kept; a late reader gets the description
// and the current parameters (transient-local); the monitor sees no passivity violation.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <regex>
#include <sstream>
#include <thread>

#include "passid/cli/child_process.hpp"
#include "passid/dds/participant.hpp"
#include "passid/dds/reader.hpp"
#include "passid/dds/topics.hpp"
#include "passid/dds/writer.hpp"
#include "passid_msgs/EventsPubSubTypes.h"
#include "passid_msgs/ParametersPubSubTypes.h"
#include "passid_msgs/RobotPubSubTypes.h"
#include "passid_msgs/TelemetryPubSubTypes.h"

namespace pd = passid::dds;
namespace pm = passid::msg;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

namespace {

const std::string kScenario = std::string(PASSID_CONFIG_DIR) + "/scenarios/force_contact.yaml";
const std::string kServices = PASSID_SERVICES_DIR;
constexpr int kDomain = 190;
constexpr double kRamp = 0.5;  // s of sim time (--gain-ramp)

std::vector<std::string> serviceArgs(const std::string& exe) {
  return {kServices + "/" + exe, "--config", kScenario, "--domain", std::to_string(kDomain)};
}

struct Seen {
  std::mutex m;
  std::map<unsigned, pm::ParameterVerdict> answers;      // by request_id
  std::map<std::string, pm::ParameterEvent> parameters;  // latest per name
  std::vector<std::string> events;                       // source:kind: text
  double tank_t = 0.0, tank_min_margin = 1e9, s_last = 0.0;
  long tank_samples = 0, status_samples = 0, fallbacks = 0;
};

std::string slurp(const std::string& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The integer value of "key": N in a flat JSON object (-1 when absent).
long jsonInt(const std::string& json, const std::string& key) {
  std::smatch m;
  if (std::regex_search(json, m, std::regex("\"" + key + "\"\\s*:\\s*(-?[0-9]+)")))
    return std::stol(m[1]);
  return -1;
}

}  // namespace

TEST(RuntimeParameters, GainChangesRampedRejectedReportedAndPassive) {
  const std::string logs = ::testing::TempDir() + "/passid_runtime_params_";
  const std::string summary = logs + "monitor_summary.json";
  std::remove(summary.c_str());
  for (const char* who : {"planner", "controller", "monitor", "sim"})
    std::ofstream(logs + who + ".log", std::ios::trunc);  // the children append
  Seen seen;
  pd::Participant p({.name = "test_parameters", .domain = kDomain});
  pd::Reader<pm::ParameterEventPubSubType> param_events(
      p, pd::topics::kParameterEvent, pd::topics::kParameterEvent,
      [&](const pm::ParameterEvent& e, const eprosima::fastdds::dds::SampleInfo&) {
        if (e.component_name().to_string() != "controller") return;
        std::lock_guard<std::mutex> l(seen.m);
        seen.parameters[e.name().to_string()] = e;
      });
  pd::Reader<pm::ParameterVerdictPubSubType> verdicts(
      p, pd::topics::kParameterVerdict, pd::topics::kParameterVerdict,
      [&](const pm::ParameterVerdict& v, const eprosima::fastdds::dds::SampleInfo&) {
        if (v.component_name().to_string() != "controller") return;
        std::lock_guard<std::mutex> l(seen.m);
        seen.answers[v.request_id()] = v;
      });
  pd::Reader<pm::TankStatePubSubType> tank(
      p, pd::topics::kTankState, pd::topics::kTelemetryRecorderProfile,
      [&](const pm::TankState& k, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> l(seen.m);
        ++seen.tank_samples;
        seen.tank_t = std::max(seen.tank_t, k.t());
        seen.s_last = k.s();
        seen.tank_min_margin = std::min(seen.tank_min_margin, k.energy() - k.e_min());
      });
  pd::Reader<pm::ControllerStatusPubSubType> status(
      p, pd::topics::kControllerStatus, pd::topics::kTelemetryRecorderProfile,
      [&](const pm::ControllerStatus& s, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> l(seen.m);
        ++seen.status_samples;
        if (s.fallback_used()) ++seen.fallbacks;
      });
  pd::Reader<pm::EventPubSubType> events(
      p, pd::topics::kEvents, pd::topics::kEvents,
      [&](const pm::Event& e, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> l(seen.m);
        seen.events.push_back(e.source().to_string() + ":" + e.kind().to_string() + ": " +
                              e.text().to_string());
      });
  pd::Writer<pm::ParameterRequestPubSubType> requests(p, pd::topics::kParameterRequest,
                                                      pd::topics::kParameterRequest);
  pd::Writer<pm::EventPubSubType> ready(p, pd::topics::kEvents, pd::topics::kEvents);

  passid::cli::ChildProcess planner("planner", serviceArgs("passid-planner"), logs + "planner.log");
  auto controller_args = serviceArgs("passid-controller");
  controller_args.insert(controller_args.end(), {"--gain-ramp", std::to_string(kRamp)});
  passid::cli::ChildProcess controller("controller", controller_args, logs + "controller.log");
  auto monitor_args = serviceArgs("passid-monitor");
  monitor_args.insert(monitor_args.end(), {"--summary", summary});
  passid::cli::ChildProcess monitor("monitor", monitor_args, logs + "monitor.log");
  auto sim_args = serviceArgs("passid-sim");
  sim_args.insert(sim_args.end(), {"--mode", "lockstep", "--duration", "6", "--wait-for",
                                   "controller,planner,monitor,test"});
  passid::cli::ChildProcess sim("sim", sim_args, logs + "sim.log");
  auto tail = [&](const std::string& who) {
    return passid::cli::fileTail(logs + who + ".log", 25);
  };

  // The controller's parameter server is up (declared values, transient-local) and our
  // request writer is matched before the loop starts.
  // (the controller's and the monitor's parameter servers read parameter_request)
  ASSERT_TRUE(requests.waitForReaders(2, 60s)) << tail("controller") << tail("monitor");
  ASSERT_TRUE(tank.waitForWriters(1, 60s)) << tail("controller");
  ASSERT_TRUE(verdicts.waitForWriters(2, 60s)) << tail("controller") << tail("monitor");
  const auto param_end = Clock::now() + 30s;
  for (;;) {
    {
      std::lock_guard<std::mutex> l(seen.m);
      if (seen.parameters.count("tasks.posture.kp") && seen.parameters.count("tasks.com.kd") &&
          seen.parameters.count("gains.ramp_time"))
        break;
    }
    if (Clock::now() > param_end) {
      std::lock_guard<std::mutex> l(seen.m);
      std::string names;
      for (const auto& [n, e] : seen.parameters) names += n + " ";
      FAIL() << "not every declared parameter arrived (seen: " << names
             << "): parameter_event is keyed, and Fast DDS's default resource limits keep 10 "
                "instances; config/dds/passid_profiles.xml must raise max_instances for it "
                "(readers matched "
             << requests.matched() << ", writers " << param_events.matched() << ")\n"
             << tail("controller");
    }
    std::this_thread::sleep_for(20ms);
  }
  std::vector<double> kp_posture0, kd_com0, kp_com0;
  {
    std::lock_guard<std::mutex> l(seen.m);
    kp_posture0 = seen.parameters["tasks.posture.kp"].values();
    kd_com0 = seen.parameters["tasks.com.kd"].values();
    kp_com0 = seen.parameters["tasks.com.kp"].values();
    EXPECT_NEAR(seen.parameters["gains.ramp_time"].values().at(0), kRamp, 1e-12);
  }
  ASSERT_FALSE(kp_posture0.empty());
  ASSERT_EQ(kd_com0.size(), 3u);
  std::this_thread::sleep_for(300ms);
  pm::Event r;
  r.source("test");
  r.kind("ready");
  ASSERT_TRUE(ready.write(r));
  const auto wall0 = Clock::now();

  auto simTime = [&] {
    std::lock_guard<std::mutex> l(seen.m);
    return seen.tank_t;
  };
  auto waitSimTime = [&](double t) {
    const auto end = Clock::now() + 60s;
    while (simTime() < t && Clock::now() < end && sim.running() && !sim.poll())
      std::this_thread::sleep_for(2ms);
    return simTime() >= t;
  };
  unsigned next_id = 100;
  auto send = [&](const std::string& name, const std::vector<double>& values) {
    pm::ParameterRequest q;
    q.request_id(++next_id);
    q.requester("test");
    q.component_name("controller");
    q.name(name);
    q.values(values);
    EXPECT_TRUE(requests.write(q));
    return next_id;
  };
  auto answer = [&](unsigned id) {
    const auto end = Clock::now() + 20s;
    while (Clock::now() < end) {
      {
        std::lock_guard<std::mutex> l(seen.m);
        if (auto it = seen.answers.find(id); it != seen.answers.end()) return it->second;
      }
      std::this_thread::sleep_for(5ms);
    }
    ADD_FAILURE() << "no ParameterVerdict for request " << id;
    return pm::ParameterVerdict();
  };

  ASSERT_TRUE(waitSimTime(1.0)) << tail("sim");
  // ---- valid changes ----
  const std::vector<double> kd_com1 = {7.0, 7.0, 6.0};
  const unsigned id_kd = send("tasks.com.kd", kd_com1);
  std::vector<double> kp_posture1 = kp_posture0;
  for (double& k : kp_posture1) k *= 1.5;
  const unsigned id_kp = send("tasks.posture.kp", kp_posture1);
  const pm::ParameterVerdict a_kd = answer(id_kd), a_kp = answer(id_kp);
  const double t_accepted = a_kp.t();
  EXPECT_EQ(a_kd.kind(), pm::PARAM_ACCEPTED) << a_kd.reason().to_string();
  EXPECT_EQ(a_kd.values(), kd_com1);
  EXPECT_NE(a_kd.reason().to_string().find("ramped over 0.5 s"), std::string::npos)
      << a_kd.reason().to_string();
  EXPECT_EQ(a_kp.kind(), pm::PARAM_ACCEPTED) << a_kp.reason().to_string();
  EXPECT_EQ(a_kp.values(), kp_posture1);
  EXPECT_NE(a_kp.reason().to_string().find("ramped over 0.5 s"), std::string::npos)
      << a_kp.reason().to_string();
  EXPECT_GT(t_accepted, 0.99);
  std::cout << "accepted at t=" << t_accepted << ": tasks.com.kd: " << a_kd.reason().to_string()
            << "\n  tasks.posture.kp: " << a_kp.reason().to_string() << "\n";

  // ---- invalid ones: rejected with a reason, the old value kept ----
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Bad {
    std::string name;
    std::vector<double> values;
    std::string why;  // a piece of the reason
    std::vector<double> kept;
  };
  const std::vector<Bad> bad = {
      {"tasks.nope.kp", {1.0}, "unknown parameter", {}},
      {"tasks.com.kp", {nan, 50.0, 50.0}, "not finite", kp_com0},
      {"tasks.com.kd", {-1.0}, "outside", kd_com1},
      {"tasks.com.kp", {1.0, 2.0}, "values given", kp_com0},
  };
  for (const auto& b : bad) {
    const pm::ParameterVerdict e = answer(send(b.name, b.values));
    EXPECT_EQ(e.kind(), pm::PARAM_REJECTED) << b.name;
    EXPECT_NE(e.reason().to_string().find(b.why), std::string::npos)
        << b.name << ": " << e.reason().to_string();
    if (!b.kept.empty()) {
      EXPECT_EQ(e.values(), b.kept) << b.name;
    }
    std::cout << "rejected " << b.name << ": " << e.reason().to_string() << "\n";
  }
  // A Kp increase whose estimated storage increase (r - 1) S exceeds the tank: refused up front.
  double s_now = 0.0;
  {
    std::lock_guard<std::mutex> l(seen.m);
    s_now = seen.s_last;
  }
  const double factor = 2.0 * 5.0 / std::max(s_now, 1e-9) + 2.0;  // (r-1) S >= 2 E_max
  std::vector<double> kp_com_big = kp_com0;
  for (double& k : kp_com_big) k *= factor;
  if (kp_com_big[0] <= 1e5) {
    const pm::ParameterVerdict e = answer(send("tasks.com.kp", kp_com_big));
    EXPECT_EQ(e.kind(), pm::PARAM_REJECTED);
    EXPECT_NE(e.reason().to_string().find("cannot pay"), std::string::npos)
        << e.reason().to_string();
    EXPECT_EQ(e.values(), kp_com0);
    std::cout << "rejected tasks.com.kp x" << factor << " at S=" << s_now
              << " J: " << e.reason().to_string() << "\n";
  } else {
    std::cout << "S=" << s_now << " J: no affordable-test factor within the range\n";
  }

  // ---- the ramps end and are reported ----
  ASSERT_TRUE(waitSimTime(t_accepted + kRamp + 0.2)) << tail("sim");
  std::this_thread::sleep_for(100ms);
  {
    std::lock_guard<std::mutex> l(seen.m);
    int done = 0;
    for (const auto& e : seen.events)
      if (e.rfind("controller:gain_ramp_done", 0) == 0) {
        ++done;
        std::cout << e << "\n";
      }
    EXPECT_EQ(done, 2) << "expected the ramps of tasks.com and tasks.posture to end";
  }

  // ---- pricing and pausing: a ramp pauses while E_tank - E_min < gains.ramp_margin, and a
  // change whose estimated cost exceeds E_tank - E_min - margin is refused up front ----
  auto sendAccepted = [&](const std::string& name, const std::vector<double>& values) {
    const pm::ParameterVerdict e = answer(send(name, values));
    EXPECT_EQ(e.kind(), pm::PARAM_ACCEPTED) << name << ": " << e.reason().to_string();
    return e;
  };
  std::vector<double> kp_waist1;
  {
    std::lock_guard<std::mutex> l(seen.m);
    kp_waist1 = seen.parameters["tasks.waist.kp"].values();
  }
  for (double& k : kp_waist1) k *= 1.2;
  sendAccepted("tasks.waist.kp", kp_waist1);
  sendAccepted("gains.ramp_margin", {100.0});  // the tank is now "near E_min": the ramp holds
  {
    std::vector<double> kp_posture2 = kp_posture1;
    for (double& k : kp_posture2) k *= 2.0;
    const pm::ParameterVerdict e = answer(send("tasks.posture.kp", kp_posture2));
    EXPECT_EQ(e.kind(), pm::PARAM_REJECTED);
    EXPECT_NE(e.reason().to_string().find("cannot pay"), std::string::npos)
        << e.reason().to_string();
    EXPECT_EQ(e.values(), kp_posture1) << "the old value is kept";
    std::cout << "rejected tasks.posture.kp x2 with gains.ramp_margin = 100 J: "
              << e.reason().to_string() << "\n";
  }
  const double t_pause = simTime();
  ASSERT_TRUE(waitSimTime(t_pause + 0.3)) << tail("sim");
  sendAccepted("gains.ramp_margin", {0.2});
  const double t_resume = simTime();
  ASSERT_TRUE(waitSimTime(t_resume + kRamp + 0.1)) << tail("sim");
  std::this_thread::sleep_for(100ms);
  {
    std::lock_guard<std::mutex> l(seen.m);
    bool found = false;
    for (const auto& e : seen.events)
      if (e.rfind("controller:gain_ramp_done: tasks.waist", 0) == 0) {
        found = true;
        std::smatch m;
        ASSERT_TRUE(std::regex_search(e, m, std::regex("paused ([0-9]+) cycles"))) << e;
        EXPECT_GE(std::stol(m[1]), 250) << e;
        std::cout << e << "\n";
      }
    EXPECT_TRUE(found) << "the waist ramp did not end after the pause";
  }

  // ---- a late reader: description and current parameters (transient-local) ----
  {
    pd::ParticipantOptions lo;
    lo.name = "test_late_joiner";
    lo.domain = kDomain;
    pd::Participant late(lo);
    std::mutex lm;
    std::map<std::string, pm::ParameterEvent> late_params;
    std::vector<std::string> joints;
    pd::Reader<pm::RobotDescriptionPubSubType> description(
        late, pd::topics::kRobotDescription, pd::topics::kRobotDescription,
        [&](const pm::RobotDescription& d, const eprosima::fastdds::dds::SampleInfo&) {
          std::lock_guard<std::mutex> l(lm);
          joints.clear();
          for (const auto& j : d.joint_names()) joints.push_back(j.to_string());
        });
    pd::Reader<pm::ParameterEventPubSubType> params(
        late, pd::topics::kParameterEvent, pd::topics::kParameterEvent,
        [&](const pm::ParameterEvent& e, const eprosima::fastdds::dds::SampleInfo&) {
          if (e.component_name().to_string() != "controller") return;
          std::lock_guard<std::mutex> l(lm);
          late_params[e.name().to_string()] = e;
        });
    const auto end = Clock::now() + 15s;
    for (;;) {
      {
        std::lock_guard<std::mutex> l(lm);
        if (!joints.empty() && late_params.count("tasks.posture.kp") &&
            late_params.count("gains.ramp_margin") && late_params.count("tasks.waist.kp") &&
            late_params.count("tasks.com.kd") && late_params.count("tasks.com.kp"))
          break;
      }
      ASSERT_LT(Clock::now(), end) << "the late reader got no description/parameters";
      std::this_thread::sleep_for(20ms);
    }
    std::this_thread::sleep_for(300ms);  // the rest of the history
    std::lock_guard<std::mutex> l(lm);
    EXPECT_EQ(joints.size(), kp_posture0.size());  // posture: one row per joint
    EXPECT_EQ(late_params["tasks.posture.kp"].values(), kp_posture1);
    EXPECT_EQ(late_params["tasks.com.kd"].values(), kd_com1);
    EXPECT_EQ(late_params["tasks.com.kp"].values(), kp_com0);
    EXPECT_EQ(late_params["tasks.waist.kp"].values(), kp_waist1);
    ASSERT_EQ(late_params["gains.ramp_margin"].values().size(), 1u);
    EXPECT_EQ(late_params["gains.ramp_margin"].values()[0], 0.2);
    std::cout << "late reader: " << joints.size() << " joints, " << late_params.size()
              << " controller parameters\n";
  }

  ASSERT_TRUE(sim.waitFor(120s)) << tail("sim");
  const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();
  EXPECT_EQ(sim.exitCode(), 0) << tail("sim");
  std::this_thread::sleep_for(300ms);
  EXPECT_TRUE(controller.stop(5s));
  EXPECT_TRUE(planner.stop(5s));
  EXPECT_TRUE(monitor.stop(10s)) << tail("monitor");
  EXPECT_EQ(controller.exitCode(), 0) << tail("controller");
  EXPECT_EQ(monitor.exitCode(), 0) << tail("monitor");

  {
    std::lock_guard<std::mutex> l(seen.m);
    EXPECT_NEAR(seen.tank_t, 6.0, 2e-3) << "tank_state stopped before the end";
    EXPECT_GE(seen.tank_samples, 5000);  // telemetry is best-effort
    EXPECT_GE(seen.status_samples, 5000);
    EXPECT_EQ(seen.fallbacks, 0) << "the controller fell back across the gain changes";
    for (const auto& e : seen.events) {
      EXPECT_EQ(e.find("sim:fell"), std::string::npos) << e;
      EXPECT_EQ(e.find("monitor:passivity_alarm"), std::string::npos) << e;
    }
    std::cout << "tank: " << seen.tank_samples << " samples, min E_tank - E_min "
              << seen.tank_min_margin << " J; " << seen.fallbacks << " fallbacks; 6 s in " << wall
              << " s wall\n";
  }
  const std::string json = slurp(summary);
  ASSERT_FALSE(json.empty()) << "no monitor summary\n" << tail("monitor");
  std::cout << "monitor summary: " << json << "\n";
  EXPECT_GT(jsonInt(json, "consistency_samples"), 5900);
  EXPECT_EQ(jsonInt(json, "consistency_violations"), 0);
  EXPECT_EQ(jsonInt(json, "rate_violations"), 0);
  EXPECT_GT(jsonInt(json, "independent_checked"), 5900);
  EXPECT_EQ(jsonInt(json, "independent_violations"), 0);
  EXPECT_EQ(jsonInt(json, "balance_violations"), 0);
  EXPECT_EQ(jsonInt(json, "tank_violations"), 0);
}
