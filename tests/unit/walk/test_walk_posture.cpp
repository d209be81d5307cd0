// The posture reference that follows the walk: forward kinematics of the reference joints puts
// the soles and the CoM where the plan does (an independent check of the IK); out of reach is
// named.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "passid/dynamics/centroidal.hpp"
#include "passid/dynamics/configuration.hpp"
#include "passid/dynamics/kinematics.hpp"
#include "passid/dynamics/urdf_loader.hpp"
#include "passid/inprocess/run_inprocess.hpp"
#include "passid/planning/walk_posture.hpp"
#include "passid/planning/walk_timeline.hpp"
#include "passid/scenario/scenario.hpp"
#include "passid/sim_bridge/plant.hpp"
#include "passid/sim_bridge/scenario_plant_config.hpp"

namespace passid::planning {
namespace {

struct Walk {
  scenario::Scenario s;
  dynamics::Model model;
  Eigen::VectorXd q0;
  WalkSettings w;
  SoleFrames frames;
  WalkPlan plan;
};

Walk plannedWalk(const std::string& file) {
  Walk k{scenario::loadScenario(std::string(PASSID_CONFIG_DIR) + "/scenarios/" + file),
         {},
         {},
         {},
         {},
         {}};
  sim_bridge::Plant plant(sim_bridge::scenarioPlantConfig(k.s));
  const control::RobotDescription d = inprocess::describeRobot(plant);
  k.model = dynamics::buildModelFromUrdfString(d.urdf);
  k.q0 = d.initial_q;
  k.w = parseWalkSettings(k.s);
  k.frames = soleFrames(k.s, k.w, k.model);
  k.plan = planScenarioWalk(k.s, k.w, k.model, k.q0, scenarioSupport(k.s, k.w));
  return k;
}

/// What the reference posture at t places, independently of the base's position (the base
/// keeps q0's orientation): right sole and CoM relative to the left sole.
struct Relative {
  Eigen::Vector3d right, com;
  Eigen::Matrix3d right_R;
};

Relative ofPosture(const Walk& k, const Eigen::VectorXd& joints) {
  Eigen::VectorXd q = k.q0;
  q.tail(k.model.nj) = joints;
  dynamics::Data data(k.model);
  dynamics::forwardKinematics(k.model, data, q);
  const dynamics::SE3 l = dynamics::framePlacement(k.model, data, k.frames.left);
  const dynamics::SE3 r = dynamics::framePlacement(k.model, data, k.frames.right);
  return {r.p - l.p, dynamics::centerOfMass(k.model, data) - l.p, l.R.transpose() * r.R};
}

Relative ofPlan(const Walk& k, const wbc::ReferenceTimeline& tl, double t) {
  auto sole = [&](const std::string& task) {
    wbc::SegmentSample x;
    EXPECT_TRUE(tl.evaluate(task, t, x));
    return wbc::se3Placement(*tl.find(task, t), x);
  };
  wbc::SegmentSample c;
  EXPECT_TRUE(tl.evaluate(k.w.com_task, t, c));
  const dynamics::SE3 l = sole(k.w.left_task), r = sole(k.w.right_task);
  return {r.p - l.p, Eigen::Vector3d(c.x[0], c.x[1], c.x[2]) - l.p, l.R.transpose() * r.R};
}

/// The error appendWalkPosture gives on k's plan ("no error" when there is none).
std::string postureError(const Walk& k) {
  wbc::ReferenceTimeline tl;
  appendWalkTimeline(k.w, k.plan, tl);
  try {
    appendWalkPosture(k.w, k.plan, k.model, k.q0, k.frames, "posture", tl);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(WalkPosture, TheReferencePlacesTheSolesAndTheCoMWhereThePlanDoes) {
  for (const char* file : {"walk_20cm.yaml", "walk_platform.yaml"}) {
    SCOPED_TRACE(file);
    const Walk k = plannedWalk(file);
    wbc::ReferenceTimeline tl;
    appendWalkTimeline(k.w, k.plan, tl);
    const std::size_t before = tl.segments().size();
    appendWalkPosture(k.w, k.plan, k.model, k.q0, k.frames, "posture", tl);
    EXPECT_GT(tl.segments().size(), before + 100);  // one piece per com_segment
    const Footstep& st = k.plan.steps[2];
    // knots (exact) and times between knots (quintic interpolation), in a swing and standing
    for (double t : {0.0, 1.0, 2.3, st.t_lift + 0.3, 0.5 * (st.t_lift + st.t_land), st.t_land,
                     st.t_land + 0.05, 2.35, 7.77, k.plan.t_end + 0.5}) {
      SCOPED_TRACE(t);
      wbc::SegmentSample p;
      ASSERT_TRUE(tl.evaluate("posture", t, p));
      ASSERT_EQ(p.dim, k.model.nj);
      Eigen::VectorXd joints(k.model.nj);
      for (int j = 0; j < k.model.nj; ++j) joints[j] = p.x[static_cast<std::size_t>(j)];
      const Relative got = ofPosture(k, joints), want = ofPlan(k, tl, t);
      const bool knot = std::abs(t / k.w.com_segment - std::round(t / k.w.com_segment)) < 1e-9;
      const double tol = knot ? 1e-6 : 1e-3;  // m
      EXPECT_LT((got.right - want.right).norm(), tol);
      EXPECT_LT((got.com - want.com).norm(), tol);
      EXPECT_LT(dynamics::log3(got.right_R.transpose() * want.right_R).norm(), 10 * tol);
    }
    // it starts at q0's joints
    wbc::SegmentSample p0;
    tl.evaluate("posture", 0.0, p0);
    for (int j = 0; j < k.model.nj; ++j)
      EXPECT_NEAR(p0.x[static_cast<std::size_t>(j)], k.q0[7 + j], 1e-8) << k.model.joint_names[j];
  }
}

TEST(WalkPosture, ACoMOutOfTheLegsReachIsNamedWithItsTime) {
  Walk k = plannedWalk("walk_20cm.yaml");
  for (std::size_t i = 400; i < k.plan.com.size(); ++i) k.plan.com[i].z() += 0.3;  // from 2 s
  const std::string m = postureError(k);
  EXPECT_NE(m.find("posture: the legs do not reach the plan at t = 2"), std::string::npos) << m;
}

TEST(WalkPosture, ALegJointBeyondItsLimitsIsNamedWithItsTime) {
  // a 40 cm swing apex: the legs reach it, but only past a joint's limits
  Walk k = plannedWalk("walk_20cm.yaml");
  k.w.step_height = 0.4;
  k.plan = planScenarioWalk(k.s, k.w, k.model, k.q0, scenarioSupport(k.s, k.w));
  const std::string m = postureError(k);
  EXPECT_NE(m.find("posture: the plan at t = "), std::string::npos) << m;
  EXPECT_NE(m.find("_joint at "), std::string::npos) << m;
  EXPECT_NE(m.find("beyond its limits ["), std::string::npos) << m;
}

TEST(WalkPosture, AnUnknownPostureModeIsNamed) {
  try {
    scenario::loadScenario(std::string(PASSID_CONFIG_DIR) + "/scenarios/walk_20cm.yaml",
                           {"planner.walk.posture=half_sitting"});
    FAIL() << "no error";
  } catch (const std::exception& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("posture"), std::string::npos) << m;
    EXPECT_NE(m.find("'half_sitting' is not plan or initial"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace passid::planning
