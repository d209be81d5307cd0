// Reference timeline, applier, contact-loss detector, scenario loading and
// overrides, wrist-to-contact wrench transform.
#include <gtest/gtest.h>

#include "passid/control/force_contact_supervisor.hpp"
#include "passid/dynamics/configuration.hpp"
#include "passid/dynamics/kinematics.hpp"
#include "passid/dynamics/urdf_loader.hpp"
#include "passid/planning/scenario_plan.hpp"
#include "passid/scenario/scenario.hpp"
#include "passid/wbc/contact_loss_detector.hpp"
#include "passid/wbc/controller_config.hpp"
#include "passid/wbc/reference_timeline.hpp"

namespace passid {
namespace {

const dynamics::Model& talos() {
  static const dynamics::Model model =
      dynamics::buildModelFromUrdfFile(std::string(PASSID_CONFIG_DIR) + "/robots/talos/talos.urdf");
  return model;
}
std::string scenarioFile() {
  return std::string(PASSID_CONFIG_DIR) + "/scenarios/force_contact.yaml";
}
Eigen::VectorXd standing(const dynamics::Model& m) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq);
  q[2] = 1.02;
  q[6] = 1.0;
  q[7 + *m.jointId("leg_left_4_joint")] = q[7 + *m.jointId("leg_right_4_joint")] = 0.8;
  q[7 + *m.jointId("arm_left_4_joint")] = -0.5;
  return q;
}

TEST(ReferenceTimeline, MinimumJerkEndsAtRestAndHoldsOutsideItsWindow) {
  Eigen::Vector3d a(0, 1, 2), b(1, -1, 2);
  const wbc::TaskSegment s = wbc::minimumJerk("com", 1.0, 3.0, a, b);
  wbc::SegmentSample x;
  for (double t : {0.0, 1.0, 3.0, 5.0}) {
    wbc::evaluate(s, t, x);
    const Eigen::Vector3d expect = t <= 1.0 ? a : b;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(x.x[k], expect[k], 1e-12) << t;
      EXPECT_NEAR(x.xd[k], 0.0, 1e-12);
      EXPECT_NEAR(x.xdd[k], 0.0, 1e-12);
    }
  }
  wbc::evaluate(s, 2.0, x);  // midpoint: half way, peak velocity 15/8 d / T
  EXPECT_NEAR(x.x[0], 0.5, 1e-12);
  EXPECT_NEAR(x.xd[0], 15.0 / 8.0 / 2.0, 1e-12);
  EXPECT_NEAR(x.xdd[0], 0.0, 1e-12);
  // Derivatives are consistent with the positions (central differences).
  wbc::SegmentSample lo, hi;
  wbc::evaluate(s, 1.7 - 1e-6, lo);
  wbc::evaluate(s, 1.7 + 1e-6, hi);
  wbc::evaluate(s, 1.7, x);
  EXPECT_NEAR((hi.x[1] - lo.x[1]) / 2e-6, x.xd[1], 1e-6);
  EXPECT_NEAR((hi.xd[1] - lo.xd[1]) / 2e-6, x.xdd[1], 1e-5);

  const wbc::TaskSegment r =
      wbc::linearRamp("f", 0.0, 2.0, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Constant(6, 10.0));
  wbc::evaluate(r, 0.5, x);
  EXPECT_NEAR(x.x[2], 2.5, 1e-12);
  EXPECT_NEAR(x.xd[2], 5.0, 1e-12);
  wbc::evaluate(r, 9.0, x);
  EXPECT_NEAR(x.x[2], 10.0, 1e-12);
  EXPECT_EQ(x.xd[2], 0.0);
}

TEST(ReferenceTimeline, FindsTheLatestStartedSegmentPerTask) {
  wbc::ReferenceTimeline tl(8, 4);
  tl.add(wbc::constant("b", 5.0, Eigen::VectorXd::Constant(3, 5.0)));
  tl.add(wbc::constant("a", 2.0, Eigen::VectorXd::Constant(3, 2.0)));
  tl.add(wbc::constant("b", 1.0, Eigen::VectorXd::Constant(3, 1.0)));
  tl.add(wbc::constant("b", 3.0, Eigen::VectorXd::Constant(3, 3.0)));
  wbc::SegmentSample x;
  ASSERT_TRUE(tl.evaluate("b", 0.0, x));  // before the first: the first one (clamped)
  EXPECT_EQ(x.x[0], 1.0);
  tl.evaluate("b", 3.5, x);
  EXPECT_EQ(x.x[0], 3.0);
  tl.evaluate("b", 100.0, x);
  EXPECT_EQ(x.x[0], 5.0);
  tl.evaluate("a", 100.0, x);
  EXPECT_EQ(x.x[0], 2.0);
  EXPECT_FALSE(tl.evaluate("c", 1.0, x));
  EXPECT_EQ(tl.taskNames(), (std::vector<std::string>{"a", "b"}));
  for (int k = 0; k < 4; ++k) tl.add(wbc::constant("a", 10.0 + k, Eigen::VectorXd::Zero(3)));
  EXPECT_THROW(tl.add(wbc::constant("a", 20.0, Eigen::VectorXd::Zero(3))), std::length_error);
}

TEST(ReferenceApplier, SetsReferencesFiresEventsOnceAndRejectsUnknownNames) {
  const dynamics::Model& m = talos();
  const Eigen::VectorXd q = standing(m);
  auto c =
      wbc::buildControllerFromYaml(m, std::string(PASSID_CONFIG_DIR) + "/controller/talos.yaml", q);
  wbc::ReferenceTimeline tl;
  // SE(3): R = B exp(r) with r = (0, 0, 0.3) at the end of the move.
  Eigen::VectorXd a = Eigen::VectorXd::Zero(6), b = Eigen::VectorXd::Zero(6);
  a.head<3>() << 0.2, 0.4, 0.6;
  b.head<3>() << 0.3, 0.4, 0.6;
  b[5] = 0.3;
  wbc::TaskSegment hand = wbc::minimumJerk("hand_motion", 0.0, 1.0, a, b);
  const Eigen::Quaterniond B(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()));
  hand.base_rotation = B;
  tl.add(hand);
  Eigen::VectorXd f0 = Eigen::VectorXd::Zero(6), f1 = Eigen::VectorXd::Zero(6);
  f1[2] = 30.0;
  tl.add(wbc::linearRamp("hand_force", 0.0, 2.0, f0, f1));
  tl.add(
      wbc::minimumJerk("com", 0.0, 1.0, Eigen::Vector3d(0, 0, 0.8), Eigen::Vector3d(0.01, 0, 0.8)));
  tl.add(wbc::TimelineEvent{0.5, wbc::TimelineEvent::AddContact, "hand", 0.0});
  tl.add(wbc::TimelineEvent{0.5, wbc::TimelineEvent::ActivateForceTask, "hand_force", 0.0});
  tl.add(wbc::TimelineEvent{1.5, wbc::TimelineEvent::RemoveContact, "hand", 0.2});
  tl.add(wbc::TimelineEvent{1.5, wbc::TimelineEvent::ActivateTask, "hand_motion", 0.0});

  wbc::ReferenceApplier ap;
  ap.configure(*c, tl);
  ap.apply(*c, tl, 0.25, q);
  EXPECT_EQ(ap.firedCount(), 0);
  EXPECT_EQ(c->contact("hand")->state(), wbc::Contact::State::Inactive);
  ap.apply(*c, tl, 1.0, q);
  EXPECT_EQ(ap.firedCount(), 2);
  EXPECT_EQ(c->contact("hand")->state(), wbc::Contact::State::Active);
  EXPECT_TRUE(c->forceTaskActive("hand_force"));
  EXPECT_NEAR(c->forceTask("hand_force")->reference()[2], 15.0, 1e-12);
  const auto* se3 = dynamic_cast<wbc::SE3Task*>(c->task("hand_motion"));
  const dynamics::SE3& ref = se3->referencePlacement();
  EXPECT_NEAR((ref.p - b.head<3>()).norm(), 0.0, 1e-12);
  const Eigen::Matrix3d expect =
      B.toRotationMatrix() * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_NEAR((ref.R - expect).norm(), 0.0, 1e-12);
  EXPECT_NEAR((dynamic_cast<wbc::ComTask*>(c->task("com"))->referencePosition() -
               Eigen::Vector3d(0.01, 0, 0.8))
                  .norm(),
              0.0, 1e-12);
  ap.apply(*c, tl, 1.2, q);  // events fire once
  EXPECT_EQ(ap.firedCount(), 2);
  c->setTaskActive("hand_motion", false);

  for (int k = 0; k < 100; ++k) ap.apply(*c, tl, 1.4 + 0.002 * k, q);
  EXPECT_EQ(ap.firedCount(), 4);
  EXPECT_EQ(c->contact("hand")->state(), wbc::Contact::State::Releasing);
  EXPECT_TRUE(c->taskActive("hand_motion"));

  wbc::ReferenceTimeline bad;
  bad.add(wbc::constant("no_such_task", 0.0, Eigen::VectorXd::Zero(3)));
  EXPECT_THROW(ap.configure(*c, bad), std::invalid_argument);
  wbc::ReferenceTimeline wrong_dim;
  wrong_dim.add(wbc::constant("com", 0.0, Eigen::VectorXd::Zero(6)));
  EXPECT_THROW(ap.configure(*c, wrong_dim), std::invalid_argument);
  wbc::ReferenceTimeline bad_event;
  bad_event.add(wbc::TimelineEvent{0.0, wbc::TimelineEvent::AddContact, "nose", 0.0});
  EXPECT_THROW(ap.configure(*c, bad_event), std::invalid_argument);
}

TEST(ReferenceApplier, APacedPlansReleaseRampsInThePlansTime) {
  // A release of 0.2 s (plan time) with the plan at half rate lasts 0.4 s of the controller's
  // time; a stopped plan holds the bound.
  const dynamics::Model& m = talos();
  const Eigen::VectorXd q = standing(m);
  for (double rate : {1.0, 0.5, 0.0}) {
    SCOPED_TRACE(rate);
    auto c = wbc::buildControllerFromYaml(
        m, std::string(PASSID_CONFIG_DIR) + "/controller/talos.yaml", q);
    wbc::ReferenceTimeline tl;
    tl.add(wbc::TimelineEvent{0.0, wbc::TimelineEvent::RemoveContact, "left_foot", 0.2});
    wbc::ReferenceApplier ap;
    ap.configure(*c, tl);
    wbc::Contact& foot = *c->contact("left_foot");
    const double full = foot.maxNormalForce();
    ASSERT_GT(full, 0.0);
    const double dt = 1e-3;
    double plan_t = 0.0, bound_at_0_1 = -1.0;
    for (int k = 0; k <= 400; ++k) {  // 0.4 s of the controller's time
      const double t = k * dt;
      ap.apply(*c, tl, plan_t, q, wbc::Pace{rate, t});
      foot.update(t);  // what Controller::step does first
      if (k == 100) bound_at_0_1 = foot.maxNormalForce();
      plan_t += rate * dt;
    }
    if (rate == 1.0) {
      EXPECT_NEAR(bound_at_0_1, 0.5 * full, 1e-6 * full);
      EXPECT_EQ(foot.state(), wbc::Contact::State::Inactive);
    } else if (rate == 0.5) {
      EXPECT_NEAR(bound_at_0_1, 0.75 * full, 1e-3 * full);
      EXPECT_LT(foot.maxNormalForce(), 0.01 * full);  // about done at 0.4 s
    } else {
      EXPECT_DOUBLE_EQ(foot.maxNormalForce(), full);  // held
      EXPECT_EQ(foot.state(), wbc::Contact::State::Releasing);
    }
  }
}

TEST(ContactLossDetector, DebouncedLowForceOrTravelThroughTheSurface) {
  wbc::ContactLossParameters p;
  p.min_desired_force = 5.0;
  p.force_fraction = 0.3;
  p.force_floor = 2.0;
  p.debounce = 0.05;
  p.max_normal_travel = 0.03;
  ASSERT_EQ(p.validate(), "");
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ(), x0 = Eigen::Vector3d::Zero();
  wbc::ContactLossDetector d(p);
  // Not armed below the minimum desired force, nor with the force task off.
  for (int k = 0; k < 200; ++k) EXPECT_FALSE(d.update(k * 1e-3, true, 3.0, 0.0, x0, n));
  for (int k = 0; k < 200; ++k) EXPECT_FALSE(d.update(k * 1e-3, false, 30.0, 0.0, x0, n));
  // A 40 ms dip below 9 N (= 0.3 x 30 N) is not a loss; 50 ms is (no gap in the updates).
  double t = 0.2;
  for (int k = 0; k < 40; ++k, t += 1e-3) EXPECT_FALSE(d.update(t, true, 30.0, 5.0, x0, n));
  EXPECT_FALSE(d.update(t, true, 30.0, 30.0, x0, n));
  t += 1e-3;
  const double start = t;
  while (!d.update(t, true, 30.0, 1.0, x0, n)) t += 1e-3;
  EXPECT_NEAR(t - start, 0.05, 1.5e-3);
  EXPECT_STREQ(d.reason(), "force");
  EXPECT_TRUE(d.update(t + 1.0, false, 0.0, 0.0, x0, n));  // latched
  d.reset();
  EXPECT_FALSE(d.lost());
  // Travel: 3 cm through the surface (against the normal) with the force still high.
  EXPECT_FALSE(d.update(0.0, true, 30.0, 30.0, x0, n));
  EXPECT_FALSE(d.update(0.1, true, 30.0, 30.0, -0.02 * n, n));
  EXPECT_FALSE(d.update(0.2, true, 30.0, 30.0, 0.05 * n, n));  // away from it: not a loss
  EXPECT_TRUE(d.update(0.3, true, 30.0, 30.0, -0.031 * n, n));
  EXPECT_STREQ(d.reason(), "travel");
  p.force_fraction = 1.5;
  EXPECT_NE(p.validate().find("force_fraction"), std::string::npos);
}

// Issue #20: a hole in the stream of updates (a stalled controller) is not a loss: the low-force
// count restarts and resumes gap_settle after the gap; the travel test does not wait.
TEST(ContactLossDetector, AGapInTheStreamIsNotALossTheForceCountsAgainAfterTheSettle) {
  wbc::ContactLossParameters p;  // 5 N to arm, 0.3 x desired or 2 N, 50 ms, 3 cm
  p.stream_gap = 0.02;
  p.gap_settle = 0.5;
  ASSERT_EQ(p.validate(), "");
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ(), x0 = Eigen::Vector3d::Zero();
  wbc::ContactLossDetector d(p);
  double t = 0.0;
  for (int k = 0; k < 100; ++k, t += 1e-3) EXPECT_FALSE(d.update(t, true, 10.0, 10.0, x0, n));
  EXPECT_FALSE(d.update(t, true, 10.0, 0.5, x0, n));  // low force, then 200 ms of nothing
  t += 0.2;
  const double resumed = t;
  // low force from then on: counted again only after the settle, then debounced
  while (!d.update(t, true, 10.0, 0.5, x0, n) && t < resumed + 2.0) t += 1e-3;
  EXPECT_EQ(d.gaps(), 1);
  EXPECT_STREQ(d.reason(), "force");
  EXPECT_NEAR(d.lostTime() - resumed, 0.55, 1.5e-3);
  // the travel through the surface during the settle: at once
  wbc::ContactLossDetector e(p);
  for (t = 0.0; t < 0.1; t += 1e-3) EXPECT_FALSE(e.update(t, true, 10.0, 10.0, x0, n));
  t += 0.2;
  EXPECT_FALSE(e.update(t, true, 10.0, 0.0, -0.01 * n, n));
  EXPECT_TRUE(e.settling());
  EXPECT_TRUE(e.update(t + 1e-3, true, 10.0, 0.0, -0.031 * n, n));
  EXPECT_STREQ(e.reason(), "travel");
  p.stream_gap = 0.0;
  EXPECT_NE(p.validate().find("stream_gap"), std::string::npos);
}

TEST(Scenario, LoadsWithOverridesAndMergesTheControllerSection) {
  using scenario::loadScenario;
  const auto s =
      loadScenario(scenarioFile(), {"controller.mode=classic", "controller.tank.e_init=2.5",
                                    "sim.bodies.0.remove_at=30.0", "duration=10"});
  EXPECT_EQ(s.name, "force_contact");
  EXPECT_EQ(s.mode, "classic");
  EXPECT_EQ(s.duration, 10.0);
  EXPECT_EQ(s.controller["tank"]["e_init"].number(), 2.5);
  EXPECT_EQ(s.controller["tank"]["energy_band"].number(), 0.1);  // kept from talos.yaml
  EXPECT_EQ(s.body("block").remove_at, 30.0);
  // tasks merged by name: hand_motion's weight from the scenario, its gains from talos.yaml.
  bool seen = false;
  for (const auto& t : s.controller["tasks"].items())
    if (t["name"].text() == "hand_motion") {
      seen = true;
      EXPECT_EQ(t["weight"].number(), 100.0);
      EXPECT_EQ(t["kp"].number(), 100.0);
    }
  EXPECT_TRUE(seen);
  EXPECT_EQ(s.controller["tasks"].size(), 7u);
  EXPECT_FALSE(s.controller["contact_loss"].defined());  // the scenario's own keys are not merged
  EXPECT_EQ(s.contact_loss.debounce, 0.05);
  EXPECT_NE(s.robot_yaml.find("robots/talos/talos.yaml"), std::string::npos);

  auto message = [](const std::vector<std::string>& o) {
    try {
      loadScenario(scenarioFile(), o);
    } catch (const scenario::ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({"controller.tank.nope.x=1"}).find("controller.tank.nope"), std::string::npos);
  EXPECT_NE(message({"sim.bodies.3.mass=1"}).find("no index 3"), std::string::npos);
  EXPECT_NE(message({"controller.mode=sideways"}).find("sideways"), std::string::npos);
  EXPECT_NE(message({"duration=abc"}).find("duration"), std::string::npos);
  EXPECT_NE(message({"nonsense"}).find("key.path=value"), std::string::npos);
  EXPECT_NE(
      message({"controller.contact_loss.debounce=-1"}).find("controller.contact_loss.debounce"),
      std::string::npos);
  EXPECT_NE(message({"planner.timeline.1.do=dance"}).find("no error"), std::string::npos);
}

TEST(Scenario, OverridesReachTheControllerFileAndNameListEntriesByName) {
  // controller.tasks is not in the scenario: the override reaches the referenced controller
  // file (merged), the task picked by its name; the controller built from it has the weight.
  using scenario::loadScenario;
  const auto s = loadScenario(
      scenarioFile(), {"controller.tasks.posture.weight=0.25",
                       "controller.contacts.left_foot.mu=0.5", "controller.balance_damping=50"});
  const dynamics::Model& m = talos();
  auto c = wbc::buildControllerFromConfig(m, s.controller, standing(m));
  EXPECT_DOUBLE_EQ(c->task("posture")->weight(), 0.25);
  EXPECT_DOUBLE_EQ(c->task("com")->weight(), 50.0);  // the others as talos.yaml has them
  EXPECT_DOUBLE_EQ(c->settings().balance_damping, 50.0);
  EXPECT_DOUBLE_EQ(s.controller["contacts"][0]["mu"].number(), 0.5);
  // an unknown entry is named with the names there are, in the controller file
  try {
    loadScenario(scenarioFile(), {"controller.tasks.postur.weight=1"});
    FAIL() << "no error";
  } catch (const std::exception& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("controller/talos.yaml"), std::string::npos) << w;
    EXPECT_NE(w.find("no entry named 'postur'"), std::string::npos) << w;
    EXPECT_NE(w.find("posture"), std::string::npos) << w;
  }
}

TEST(Scenario, WrenchAtTheToolTipAndTheScriptedTimeline) {
  // A pure force along the sensor's x, applied 0.2 m below it, seen at a frame there.
  dynamics::SE3 sensor, tip;
  tip.p << 0.0, 0.0, -0.2;
  tip.R = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  dynamics::Vector6 w;
  w << 1.0, 0.0, 0.0, 0.0, -0.2, 0.0;  // force 1 N along x at z = -0.2: moment (0, -0.2, 0)
  const dynamics::Vector6 at_tip = control::wrenchAtFrame(sensor, tip, w);
  EXPECT_NEAR((at_tip.head<3>() - Eigen::Vector3d(0, -1, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(at_tip.tail<3>().norm(), 0.0, 1e-12);

  const auto s = scenario::loadScenario(scenarioFile());
  const dynamics::Model& m = talos();
  const Eigen::VectorXd q = standing(m);
  auto c = wbc::buildControllerFromConfig(m, s.controller, q);
  // the planner plans, the supervisor executes what it adopts
  const planning::ScenarioPlan planned = planning::planScenario(s, m, q);
  control::ForceContactSupervisor sup(
      control::SupervisorSettings::fromScenario(s, "wrist_left_ft_link"), *c);
  ASSERT_EQ(sup.adopt(planned.plan.timeline), "");
  const auto& info = planned.info;
  ASSERT_EQ(info.plateaus.size(), 2u);
  EXPECT_EQ(info.plateaus[0].force, 10.0);
  EXPECT_EQ(info.plateaus[1].force, 30.0);
  EXPECT_EQ(info.plateaus[1].t_end, s.duration);
  EXPECT_EQ(info.contact_time, 7.0);
  // The approach ends 5 mm beyond the block's top face, along its normal.
  wbc::SegmentSample x;
  ASSERT_TRUE(sup.timeline().evaluate("hand_motion", 100.0, x));
  const auto& block = s.body("block");
  const Eigen::Vector3d goal = block.topCentre() - 0.005 * block.topNormal();
  EXPECT_NEAR((Eigen::Vector3d(x.x[0], x.x[1], x.x[2]) - goal).norm(), 0.0, 1e-12);
  ASSERT_TRUE(sup.timeline().evaluate("posture", 100.0, x));  // arm IK moves the posture
}

}  // namespace
}  // namespace passid
