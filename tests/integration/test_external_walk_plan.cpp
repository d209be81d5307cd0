// External walk plans over real DDS: passid-sim and passid-planner (walk_20cm) as processes; this
// process is the outside planner. It sends WalkPlanRequests on external_walk_plan and reads the
// planner's verdicts on events and its plans on references: the scenario's own walk is accepted
// and republished as the same references the planner derived itself; a 0.8 m step, times that go
// back, a NaN in a CoM sample are rejected with the field and the value; after the sim clock
// (stepped from here in lockstep) passes the first lift-off, the same walk is rejected as late,
// and a later walk as starting from soles the feet may have left.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <thread>

#include "passid/cli/child_process.hpp"
#include "passid/dds/participant.hpp"
#include "passid/dds/reader.hpp"
#include "passid/dds/topics.hpp"
#include "passid/dds/writer.hpp"
#include "passid/dynamics/urdf_loader.hpp"
#include "passid/planner_bridge/walk_plan_messages.hpp"
#include "passid/planning/walk_timeline.hpp"
#include "passid/scenario/scenario.hpp"
#include "passid_msgs/EventsPubSubTypes.h"
#include "passid_msgs/ReferencesPubSubTypes.h"
#include "passid_msgs/RobotPubSubTypes.h"
#include "passid_msgs/WalkPlanPubSubTypes.h"

namespace pd = passid::dds;
namespace pm = passid::msg;
namespace pb = passid::planner_bridge;
namespace planning = passid::planning;
namespace scenario = passid::scenario;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

namespace {

const std::string kScenario = std::string(PASSID_CONFIG_DIR) + "/scenarios/walk_20cm.yaml";
const std::string kServices = PASSID_SERVICES_DIR;
constexpr int kDomain = 210;
constexpr auto kWait = 20s;  // every wait of the test

struct Seen {
  std::mutex m;
  bool have_description = false;
  std::string urdf;
  std::vector<double> initial_q;
  // by plan_id, then part: the planner sends its plan in force again every 0.5 s until the sim
  // starts, so a part may arrive more than once
  std::map<unsigned, std::map<unsigned, pm::References>> plans;
  std::map<unsigned, std::pair<std::string, std::string>> verdicts;  // walk plan_id: kind, text
  double state_t = 0.0;
};

std::vector<std::string> serviceArgs(const std::string& exe) {
  return {kServices + "/" + exe, "--config", kScenario, "--domain", std::to_string(kDomain)};
}

// Polls `done` (under the lock) until true or kWait.
bool waitUntil(Seen& seen, const std::function<bool()>& done) {
  const auto end = Clock::now() + kWait;
  while (Clock::now() < end) {
    {
      std::lock_guard<std::mutex> l(seen.m);
      if (done()) return true;
    }
    std::this_thread::sleep_for(5ms);
  }
  return false;
}

using PlanParts = std::map<unsigned, pm::References>;

bool planComplete(const PlanParts& parts) {
  return !parts.empty() && parts.size() == parts.begin()->second.part_count();
}

// "" or the first difference between two plans' segments and events (coefficients to 1e-9).
std::string comparePlans(const PlanParts& a, const PlanParts& b) {
  std::vector<pm::TaskSegment> sa, sb;
  std::vector<pm::ReferenceEvent> ea, eb;
  for (const auto& [part, p] : a) {
    sa.insert(sa.end(), p.segments().begin(), p.segments().end());
    ea.insert(ea.end(), p.events().begin(), p.events().end());
  }
  for (const auto& [part, p] : b) {
    sb.insert(sb.end(), p.segments().begin(), p.segments().end());
    eb.insert(eb.end(), p.events().begin(), p.events().end());
  }
  if (sa.size() != sb.size())
    return std::to_string(sa.size()) + " vs " + std::to_string(sb.size()) + " segments";
  if (ea.size() != eb.size())
    return std::to_string(ea.size()) + " vs " + std::to_string(eb.size()) + " events";
  for (size_t i = 0; i < sa.size(); ++i) {
    const auto &x = sa[i], &y = sb[i];
    if (x.task().to_string() != y.task().to_string() || x.dim() != y.dim() ||
        std::abs(x.t_start() - y.t_start()) > 1e-12 || std::abs(x.t_end() - y.t_end()) > 1e-12)
      return "segment " + std::to_string(i) + " (" + x.task().to_string() + ") differs";
    for (size_t k = 0; k < x.coeffs().size(); ++k)
      if (std::abs(x.coeffs()[k] - y.coeffs()[k]) > 1e-9)
        return "segment " + std::to_string(i) + " (" + x.task().to_string() + ") coefficient " +
               std::to_string(k) + ": " + std::to_string(x.coeffs()[k]) + " vs " +
               std::to_string(y.coeffs()[k]);
  }
  for (size_t i = 0; i < ea.size(); ++i)
    if (ea[i].kind() != eb[i].kind() || ea[i].name().to_string() != eb[i].name().to_string() ||
        std::abs(ea[i].t() - eb[i].t()) > 1e-12 ||
        std::abs(ea[i].duration() - eb[i].duration()) > 1e-12)
      return "event " + std::to_string(i) + " differs";
  return "";
}

}  // namespace

TEST(ExternalWalkPlan, ValidatedBeforeUse) {
  const auto wall0 = Clock::now();
  const std::string logs = ::testing::TempDir() + "/passid_external_walk_";
  for (const char* who : {"planner", "sim"}) std::ofstream(logs + who + ".log", std::ios::trunc);
  Seen seen;
  pd::Participant p({.name = "test_external_walk", .domain = kDomain});
  pd::Reader<pm::RobotDescriptionPubSubType> description(
      p, pd::topics::kRobotDescription, pd::topics::kRobotDescription,
      [&](const pm::RobotDescription& d, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> l(seen.m);
        seen.urdf = d.urdf();
        seen.initial_q.assign(d.initial_q().begin(), d.initial_q().end());
        seen.have_description = true;
      });
  pd::Reader<pm::ReferencesPubSubType> references(
      p, pd::topics::kReferences, pd::topics::kReferences,
      [&](const pm::References& r, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> l(seen.m);
        seen.plans[r.plan_id()][r.part()] = r;
      });
  pd::Reader<pm::EventPubSubType> events(
      p, pd::topics::kEvents, pd::topics::kEvents,
      [&](const pm::Event& e, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> l(seen.m);
        const std::string text = e.text().to_string(), kind = e.kind().to_string();
        const std::string head = "external walk plan ";
        if (e.source().to_string() == "planner" && text.rfind(head, 0) == 0)
          seen.verdicts[static_cast<unsigned>(std::stoul(text.substr(head.size())))] = {kind, text};
      });
  // this process steps the sim (zero torque) to move its clock past the first lift-off
  pd::Writer<pm::JointCommandPubSubType> command(p, pd::topics::kJointCommand,
                                                 pd::topics::kJointCommand);
  std::atomic<double> step_until{0.0};
  pd::Reader<pm::RobotStatePubSubType> states(
      p, pd::topics::kRobotState, pd::topics::kRobotState,
      [&](const pm::RobotState& s, const eprosima::fastdds::dds::SampleInfo&) {
        {
          std::lock_guard<std::mutex> l(seen.m);
          seen.state_t = std::max(seen.state_t, s.t());
        }
        if (s.t() >= step_until.load() - 1e-9) return;
        pm::JointCommand c;
        c.seq(s.seq());
        c.t(s.t());
        c.nj(s.nj());
        command.write(c);  // tau all 0
      });
  pd::Writer<pm::WalkPlanRequestPubSubType> walk(p, pd::topics::kExternalWalkPlan,
                                                 pd::topics::kReferences);
  pd::Writer<pm::EventPubSubType> ready(p, pd::topics::kEvents, pd::topics::kEvents);

  auto sim_args = serviceArgs("passid-sim");
  for (const char* a : {"--mode", "lockstep", "--wait-for", "planner,test", "--duration", "30"})
    sim_args.push_back(a);
  passid::cli::ChildProcess sim("sim", sim_args, logs + "sim.log");
  passid::cli::ChildProcess planner("planner", serviceArgs("passid-planner"), logs + "planner.log");
  auto tails = [&] {
    return "planner:\n" + passid::cli::fileTail(logs + "planner.log", 15) + "sim:\n" +
           passid::cli::fileTail(logs + "sim.log", 15);
  };

  // The planner's own walk (plan 1) and its external_walk_plan reader.
  ASSERT_TRUE(waitUntil(seen, [&] { return seen.have_description; })) << tails();
  ASSERT_TRUE(waitUntil(seen, [&] { return planComplete(seen.plans[1]); })) << tails();
  ASSERT_TRUE(walk.waitForReaders(1, kWait)) << tails();

  // The outside planner: the scenario's walk from the description's initial configuration.
  const scenario::Scenario scenario = scenario::loadScenario(kScenario, {});
  const planning::WalkSettings settings = planning::parseWalkSettings(scenario);
  planning::WalkPlan plan, far_walk;
  {
    std::lock_guard<std::mutex> l(seen.m);
    const auto model = passid::dynamics::buildModelFromUrdfString(seen.urdf);
    const Eigen::VectorXd q0 = Eigen::Map<const Eigen::VectorXd>(
        seen.initial_q.data(), static_cast<Eigen::Index>(seen.initial_q.size()));
    const planning::SupportQuery flat = [](const Eigen::Vector2d&, double, double& h,
                                           Eigen::Vector3d& n) {
      h = 0.0;
      n = Eigen::Vector3d::UnitZ();
      return true;
    };
    plan = planning::planScenarioWalk(scenario, settings, model, q0, flat);
    // a 4 m walk (41 steps), its CoM every 0.1 s: valid, but more than a timeline holds
    planning::WalkSettings four = settings;
    four.distance = 4.0;
    const planning::WalkPlan fine =
        planning::planWalk(four, planning::planFootsteps(four, plan.left0, plan.right0, flat),
                           plan.left0, plan.right0, plan.com.front());
    far_walk = fine;
    far_walk.dt = settings.com_segment;
    const auto stride = static_cast<std::size_t>(std::lround(far_walk.dt / fine.dt));
    far_walk.com.clear(), far_walk.com_vel.clear(), far_walk.com_acc.clear();
    for (std::size_t k = 0; k < fine.com.size(); k += stride) {
      far_walk.com.push_back(fine.com[k]);
      far_walk.com_vel.push_back(fine.com_vel[k]);
      far_walk.com_acc.push_back(fine.com_acc[k]);
    }
  }
  // the samples appendWalkTimeline uses: up to one CoM piece after t_end (the rest is at rest)
  const std::size_t samples = planning::comKnots(settings, plan).last + 1;
  ASSERT_LE(samples, pb::kMaxComSamples);
  const pm::WalkPlanRequest valid = pb::walkPlanToMessage(plan, 7, samples);
  ASSERT_GE(valid.steps().size(), 4u);
  std::cout << "walk_20cm: " << valid.steps().size() << " steps, first lift-off at "
            << plan.steps.front().t_lift << " s, " << samples << " CoM samples every " << plan.dt
            << " s\n";

  auto send = [&](const pm::WalkPlanRequest& r) {
    EXPECT_TRUE(walk.write(r));
    const unsigned id = r.plan_id();
    EXPECT_TRUE(waitUntil(seen, [&] { return seen.verdicts.count(id) != 0; }))
        << "no verdict on walk plan " << id << "\n"
        << tails();
    std::lock_guard<std::mutex> l(seen.m);
    auto v = seen.verdicts[id];
    std::cout << "walk plan " << id << ": " << v.first << ": " << v.second << "\n";
    return v;
  };

  // (a) the valid walk: accepted, republished (plan 2, replace) as the planner's own references
  const auto t_sent = Clock::now();
  auto v = send(valid);
  EXPECT_EQ(v.first, "plan_accepted") << v.second;
  ASSERT_TRUE(waitUntil(seen, [&] { return planComplete(seen.plans[2]); })) << tails();
  std::cout << "accepted and republished in "
            << std::chrono::duration<double>(Clock::now() - t_sent).count() << " s\n";
  {
    std::lock_guard<std::mutex> l(seen.m);
    size_t n_events = 0;
    for (const auto& [index, part] : seen.plans[2]) {
      EXPECT_TRUE(part.replace());
      n_events += part.events().size();
    }
    EXPECT_EQ(n_events, 4 * valid.steps().size());  // release, foot task on; contact, task off
    const std::string diff = comparePlans(seen.plans[1], seen.plans[2]);
    EXPECT_EQ(diff, "") << "the external walk's references differ from the planner's own";
  }

  // (b) a 0.8 m step: the left foot's first step lands 0.8 m ahead of the right (stance) foot
  pm::WalkPlanRequest far = valid;
  far.plan_id(8);
  ASSERT_EQ(far.steps()[1].side(), pm::FOOT_LEFT);
  far.steps()[1].target().position().x(far.steps()[0].target().position().x() + 0.8);
  v = send(far);
  EXPECT_EQ(v.first, "plan_rejected");
  EXPECT_NE(v.second.find("steps[1]"), std::string::npos) << v.second;
  EXPECT_NE(v.second.find("max_step_length"), std::string::npos) << v.second;
  EXPECT_NE(v.second.find("0.8"), std::string::npos) << v.second;

  // (c) times that go back: the fourth lift-off before the third landing
  pm::WalkPlanRequest back = valid;
  back.plan_id(9);
  back.steps()[3].t_lift(back.steps()[2].t_land() - 0.5);
  v = send(back);
  EXPECT_EQ(v.first, "plan_rejected");
  EXPECT_NE(v.second.find("steps[3]"), std::string::npos) << v.second;
  EXPECT_NE(v.second.find("times not increasing"), std::string::npos) << v.second;

  // (d) a NaN in a CoM sample
  pm::WalkPlanRequest nan = valid;
  nan.plan_id(10);
  nan.com()[100].velocity()[1] = std::numeric_limits<double>::quiet_NaN();
  v = send(nan);
  EXPECT_EQ(v.first, "plan_rejected");
  EXPECT_NE(v.second.find("com[100].velocity[1]"), std::string::npos) << v.second;
  EXPECT_NE(v.second.find("nan"), std::string::npos) << v.second;

  // (g) the 4 m walk: well-formed and reachable, but its 41 steps need 164 timeline events and
  // its CoM 600 pieces; the controller's timeline holds 128 events and 512 segments
  ASSERT_EQ(planning::validateWalkPlan(settings, far_walk), "");
  v = send(pb::walkPlanToMessage(far_walk, 13));
  EXPECT_EQ(v.first, "plan_rejected");
  EXPECT_NE(v.second.find("too long for the controller's timeline"), std::string::npos) << v.second;

  // (e) the sim clock past the first lift-off: the same walk is late. This process answers
  // each state with a zero torque until t = first lift-off + 0.1 s (the robot may fall: the
  // planner only reads the clock).
  const double t_past = plan.steps.front().t_lift + 0.1;
  step_until = t_past;
  pm::Event r;
  r.source("test");
  r.kind("ready");
  ASSERT_TRUE(ready.write(r));
  ASSERT_TRUE(waitUntil(seen, [&] { return seen.state_t >= t_past - 1e-9; }))
      << "the sim did not reach " << t_past << " s\n"
      << tails();
  std::this_thread::sleep_for(300ms);  // the planner's reader has the newest state too
  pm::WalkPlanRequest late = valid;
  late.plan_id(11);
  v = send(late);
  EXPECT_EQ(v.first, "plan_rejected");
  EXPECT_NE(v.second.find("before the sim time"), std::string::npos) << v.second;

  // (f) a walk 5 s later (CoM at rest meanwhile, every 10 ms): in time, but the plan in force
  // (a) has released a foot, so the initial soles its steps start from are no longer sure
  pm::WalkPlanRequest later = valid;
  later.plan_id(12);
  const double shift = 5.0, dt = 2 * plan.dt;
  for (auto& st : later.steps()) {
    st.t_lift(st.t_lift() + shift);
    st.t_land(st.t_land() + shift);
  }
  later.dt(dt);
  later.com().clear();
  const auto n_later = static_cast<long>(std::ceil((plan.t_end + shift + 0.1) / dt));
  for (long s = 0; s <= n_later; ++s) {
    const double t = static_cast<double>(s) * dt;
    const auto k = static_cast<std::size_t>(std::lround(std::max(0.0, t - shift) / plan.dt));
    pm::CoMSample c;  // before the shift: the plan's first sample, at rest
    for (int i = 0; i < 3; ++i) {
      const auto j = static_cast<std::size_t>(i);
      c.position()[j] = plan.com[k][i];
      c.velocity()[j] = plan.com_vel[k][i];
      c.acceleration()[j] = plan.com_acc[k][i];
    }
    later.com().push_back(c);
  }
  v = send(later);
  EXPECT_EQ(v.first, "plan_rejected");
  EXPECT_NE(v.second.find("released a foot"), std::string::npos) << v.second;

  // nothing rejected reached references
  std::this_thread::sleep_for(200ms);
  {
    std::lock_guard<std::mutex> l(seen.m);
    for (const auto& [id, parts] : seen.plans) EXPECT_LE(id, 2u) << "plan " << id << " published";
  }
  EXPECT_TRUE(planner.stop(5s)) << "the planner did not stop on SIGINT";
  EXPECT_EQ(planner.exitCode(), 0) << tails();
  EXPECT_TRUE(sim.stop(5s));
  std::cout << "external walk plan test: "
            << std::chrono::duration<double>(Clock::now() - wall0).count() << " s wall\n";
}

// The conversion's reasons for malformed requests (in process, no DDS).
TEST(ExternalWalkPlan, MalformedRequestsNameTheField) {
  passid::dynamics::SE3 left0, right0;
  left0.p << 0.0, 0.1, 0.0;
  right0.p << 0.0, -0.1, 0.0;
  pm::WalkPlanRequest r;
  r.plan_id(1);
  r.dt(0.01);
  pm::PlannedFootstep st;
  st.side(pm::FOOT_RIGHT);
  st.t_lift(1.0);
  st.t_land(2.0);
  st.target().position().x(0.1);
  st.target().position().y(-0.1);
  st.target().orientation().w(1.0);
  r.steps().push_back(st);
  st.side(pm::FOOT_LEFT);
  st.t_lift(2.2);
  st.t_land(3.2);
  st.target().position().y(0.1);
  r.steps().push_back(st);
  r.com().resize(321);  // 0 .. 3.2 s
  planning::WalkPlan plan;
  ASSERT_EQ(pb::walkPlanFromMessage(r, left0, right0, plan), "");
  // each step starts where the same foot stood: the initial sole, then its previous landing
  EXPECT_TRUE(plan.steps[0].from.p.isApprox(right0.p));
  EXPECT_TRUE(plan.steps[1].from.p.isApprox(left0.p));
  EXPECT_NEAR(plan.t_end, 3.2, 1e-12);
  const pm::WalkPlanRequest back = pb::walkPlanToMessage(plan, 1);
  EXPECT_EQ(back.steps().size(), 2u);
  EXPECT_EQ(back.com().size(), 321u);

  auto reason = [&](const std::function<void(pm::WalkPlanRequest&)>& spoil) {
    pm::WalkPlanRequest bad = r;
    spoil(bad);
    return pb::walkPlanFromMessage(bad, left0, right0, plan);
  };
  auto has = [](const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
  };
  std::string e = reason([](auto& b) { b.steps()[1].side(2); });
  EXPECT_TRUE(has(e, "steps[1].side: 2 is not 0 (left) or 1 (right)")) << e;
  e = reason([](auto& b) { b.steps().clear(); });
  EXPECT_TRUE(has(e, "steps: none")) << e;
  e = reason([](auto& b) { b.steps().resize(65, b.steps()[0]); });
  EXPECT_TRUE(has(e, "steps: 65 steps, more than 64")) << e;
  e = reason([](auto& b) { b.com().resize(1); });
  EXPECT_TRUE(has(e, "com: 1 samples, at least 2")) << e;
  e = reason([](auto& b) { b.com().resize(4097); });
  EXPECT_TRUE(has(e, "com: 4097 samples, more than 4096")) << e;
  e = reason([](auto& b) { b.dt(0.0); });
  EXPECT_TRUE(has(e, "dt: 0 s is not > 0")) << e;
  e = reason([](auto& b) { b.steps()[0].t_land(std::numeric_limits<double>::infinity()); });
  EXPECT_TRUE(has(e, "steps[0].t_land: inf is not finite")) << e;
  e = reason([](auto& b) { b.steps()[1].target().position().z(std::nan("")); });
  EXPECT_TRUE(has(e, "steps[1].target.position[2]: nan is not finite")) << e;
  e = reason([](auto& b) { b.steps()[0].target().orientation().w(0.5); });
  EXPECT_TRUE(has(e, "steps[0].target.orientation: 0.5 is the norm, not 1")) << e;
  e = reason(
      [](auto& b) { b.com()[7].acceleration()[0] = -std::numeric_limits<double>::infinity(); });
  EXPECT_TRUE(has(e, "com[7].acceleration[0]: -inf is not finite")) << e;
  e = reason([](auto& b) { b.com().resize(300); });
  EXPECT_TRUE(has(e, "before the last landing (steps[1].t_land 3.2 s)")) << e;
}

// A scenario without planner.walk takes no walk (another namespace of the same domain).
TEST(ExternalWalkPlan, RejectedWhenTheScenarioIsNoWalk) {
  const std::string logs = ::testing::TempDir() + "/passid_external_walk_nowalk_";
  for (const char* who : {"planner", "sim"}) std::ofstream(logs + who + ".log", std::ios::trunc);
  const std::string force = std::string(PASSID_CONFIG_DIR) + "/scenarios/force_contact.yaml";
  const std::string ns = "/talos_nowalk";
  Seen seen;
  pd::Participant p({.name = "test_external_walk_nowalk", .domain = kDomain, .ns = ns});
  pd::Reader<pm::EventPubSubType> events(
      p, pd::topics::kEvents, pd::topics::kEvents,
      [&](const pm::Event& e, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> l(seen.m);
        if (e.text().to_string().rfind("external walk plan 5:", 0) == 0)
          seen.verdicts[5] = {e.kind().to_string(), e.text().to_string()};
      });
  pd::Writer<pm::WalkPlanRequestPubSubType> walk(p, pd::topics::kExternalWalkPlan,
                                                 pd::topics::kReferences);
  auto args = [&](const std::string& exe) {
    return std::vector<std::string>{kServices + "/" + exe,   "--config",    force, "--domain",
                                    std::to_string(kDomain), "--namespace", ns};
  };
  passid::cli::ChildProcess sim("sim", args("passid-sim"), logs + "sim.log");
  passid::cli::ChildProcess planner("planner", args("passid-planner"), logs + "planner.log");
  ASSERT_TRUE(walk.waitForReaders(1, kWait)) << passid::cli::fileTail(logs + "planner.log", 15);
  pm::WalkPlanRequest r;
  r.plan_id(5);
  r.dt(0.01);
  ASSERT_TRUE(walk.write(r));
  ASSERT_TRUE(waitUntil(seen, [&] { return seen.verdicts.count(5) != 0; }))
      << passid::cli::fileTail(logs + "planner.log", 15);
  std::lock_guard<std::mutex> l(seen.m);
  EXPECT_EQ(seen.verdicts[5].first, "plan_rejected");
  EXPECT_NE(seen.verdicts[5].second.find("is not a walk (no planner.walk)"), std::string::npos)
      << seen.verdicts[5].second;
  std::cout << seen.verdicts[5].second << "\n";
}
