// Footsteps of the 20 cm walk, the preview CoM over them, plan validation, settings errors.
#include <gtest/gtest.h>

#include <cmath>

#include "passid/planning/walk_plan.hpp"
#include "passid/planning/walk_timeline.hpp"

namespace passid::planning {
namespace {

const SupportQuery kFlat = [](const Eigen::Vector2d&, double, double& h, Eigen::Vector3d& n) {
  h = 0.0;
  n = Eigen::Vector3d::UnitZ();
  return true;
};

dynamics::SE3 sole(double y) {
  dynamics::SE3 X;
  X.R.setIdentity();
  X.p << -0.01, y, 0.0;
  return X;
}

TEST(WalkPlan, TwentyCentimetreStepsRightFootFirstTenCentimetresFirstAndLast) {
  const WalkSettings w;
  const auto steps = planFootsteps(w, sole(0.085), sole(-0.085), kFlat);
  ASSERT_EQ(steps.size(), 11u);
  EXPECT_EQ(steps.front().side, 1);  // right
  double x[2] = {-0.01, -0.01};
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const Footstep& s = steps[i];
    EXPECT_EQ(s.side, i % 2 == 0 ? 1 : 0) << i;
    const double advance = s.to.p.x() - x[s.side];
    const double expected = (i == 0 || i + 1 == steps.size()) ? 0.1 : 0.2;
    EXPECT_NEAR(advance, expected, 1e-12) << "step " << i;
    EXPECT_NEAR(s.t_land - s.t_lift, w.single_support, 1e-12);
    if (i > 0) {
      EXPECT_NEAR(s.t_lift - steps[i - 1].t_land, w.double_support, 1e-12);
    }
    EXPECT_NEAR(s.to.p.y(), s.side == 0 ? 0.085 : -0.085, 1e-12);
    x[s.side] = s.to.p.x();
  }
  EXPECT_NEAR(x[0], 0.99, 1e-12);
  EXPECT_NEAR(x[1], 0.99, 1e-12);
  EXPECT_NEAR(steps.front().t_lift, w.start_time + w.first_shift, 1e-12);
}

TEST(WalkPlan, PreviewCoMStaysOverTheSupportAndEndsBetweenTheFeet) {
  const WalkSettings w;
  const dynamics::SE3 l = sole(0.085), r = sole(-0.085);
  const WalkPlan plan =
      planWalk(w, planFootsteps(w, l, r, kFlat), l, r, Eigen::Vector3d(-0.003, 0.0, 0.87));
  EXPECT_EQ(validateWalkPlan(w, plan), "");
  // in the middle of each single support the model's ZMP is on the stance foot (sole box)
  dynamics::SE3 foot[2] = {l, r};
  for (const Footstep& s : plan.steps) {
    const auto k = static_cast<std::size_t>(std::lround(0.5 * (s.t_lift + s.t_land) / plan.dt));
    const dynamics::SE3& stance = foot[1 - s.side];
    EXPECT_NEAR(plan.zmp[k].x(), stance.p.x() + w.zmp_offset.x(), 0.03);
    EXPECT_NEAR(plan.zmp[k].y(), stance.p.y(), 0.03);
    foot[s.side] = s.to;
  }
  const auto end = static_cast<std::size_t>(std::lround((plan.t_end + 1.0) / plan.dt));
  EXPECT_NEAR(plan.com[end].x(), 0.99 + w.zmp_offset.x(), 0.01);
  EXPECT_NEAR(plan.com[end].y(), 0.0, 0.01);
  EXPECT_LT(plan.com_vel[end].norm(), 0.01);
}

TEST(WalkPlan, ModelZmpStaysInsideTheSupportPolygon) {
  // every sample: in single support inside the stance sole, in double support inside the
  // hull of both soles (the sole rectangle x in [-0.11, 0.10], y in [-0.069, 0.069]; 1 cm in)
  const WalkSettings w;
  const dynamics::SE3 l = sole(0.085), r = sole(-0.085);
  const WalkPlan plan =
      planWalk(w, planFootsteps(w, l, r, kFlat), l, r, Eigen::Vector3d(-0.003, 0.0, 0.87));
  auto inSole = [](const Eigen::Vector2d& z, const dynamics::SE3& f, double margin) {
    const Eigen::Vector2d d = z - f.p.head<2>();
    return d.x() >= -0.11 + margin && d.x() <= 0.10 - margin && std::abs(d.y()) <= 0.069 - margin;
  };
  dynamics::SE3 foot[2] = {l, r};
  std::size_t step = 0;
  int outside = 0;
  const auto end = static_cast<std::size_t>(plan.t_end / plan.dt);
  for (std::size_t k = 0; k < end; ++k) {
    const double t = static_cast<double>(k) * plan.dt;
    while (step < plan.steps.size() && plan.steps[step].t_land <= t) {
      foot[plan.steps[step].side] = plan.steps[step].to;
      ++step;
    }
    const Eigen::Vector2d& z = plan.zmp[k];
    const bool swinging = step < plan.steps.size() && t >= plan.steps[step].t_lift;
    bool ok;
    if (swinging) {
      ok = inSole(z, foot[1 - plan.steps[step].side], 0.01);
    } else {  // the hull of two parallel soles: the box between them, side to side
      const double x_lo = std::min(foot[0].p.x(), foot[1].p.x()) - 0.11 + 0.01;
      const double x_hi = std::max(foot[0].p.x(), foot[1].p.x()) + 0.10 - 0.01;
      ok = z.x() >= x_lo && z.x() <= x_hi && std::abs(z.y()) <= 0.085 + 0.069 - 0.01;
    }
    if (!ok && outside++ < 5)
      ADD_FAILURE() << "t = " << t << ": ZMP (" << z.x() << ", " << z.y() << ")"
                    << (swinging ? " in single support" : " in double support");
  }
  EXPECT_EQ(outside, 0) << "samples with the ZMP outside the support polygon";
}

TEST(WalkPlan, ValidationNamesTheStepAndTheLimit) {
  const WalkSettings w;
  const dynamics::SE3 l = sole(0.085), r = sole(-0.085);
  const WalkPlan good =
      planWalk(w, planFootsteps(w, l, r, kFlat), l, r, Eigen::Vector3d(-0.003, 0.0, 0.87));
  WalkPlan p = good;
  p.steps[3].to.p.x() += 0.6;
  EXPECT_NE(validateWalkPlan(w, p).find("steps[3]"), std::string::npos);
  EXPECT_NE(validateWalkPlan(w, p).find("max_step_length"), std::string::npos);
  p = good;
  std::swap(p.steps[4].t_lift, p.steps[4].t_land);
  EXPECT_NE(validateWalkPlan(w, p).find("not increasing"), std::string::npos);
  p = good;
  p.com[100].y() = std::nan("");
  EXPECT_NE(validateWalkPlan(w, p).find("com[100]"), std::string::npos);
  p = good;
  p.steps[2].to.p.y() = p.steps[1].to.p.y();  // onto the other foot's line
  EXPECT_NE(validateWalkPlan(w, p).find("min_step_width"), std::string::npos);
  p = good;
  p.steps[5].to.p.z() += 0.3;
  EXPECT_NE(validateWalkPlan(w, p).find("max_step_height"), std::string::npos);
}

TEST(WalkPlan, InconsistentLastStepIsRejectedWithTheNumbers) {
  WalkSettings w;
  w.last_step = 0.15;
  try {
    planFootsteps(w, sole(0.085), sole(-0.085), kFlat);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("last_step"), std::string::npos) << e.what();
  }
}

TEST(WalkTimeline, ContactScheduleAndSwingApex) {
  WalkSettings w;
  const dynamics::SE3 l = sole(0.085), r = sole(-0.085);
  const WalkPlan plan =
      planWalk(w, planFootsteps(w, l, r, kFlat), l, r, Eigen::Vector3d(-0.003, 0.0, 0.87));
  wbc::ReferenceTimeline tl;
  appendWalkTimeline(w, plan, tl);
  ASSERT_EQ(tl.events().size(), 4 * plan.steps.size());
  const Footstep& s = plan.steps[2];  // the second right step
  int removes = 0;
  for (const auto& e : tl.events())
    if (e.kind == wbc::TimelineEvent::RemoveContact && e.name == "right_foot" &&
        std::abs(e.t - (s.t_lift - w.release_duration)) < 1e-12) {
      EXPECT_DOUBLE_EQ(e.duration, w.release_duration);
      ++removes;
    }
  EXPECT_EQ(removes, 1);
  wbc::SegmentSample x;
  ASSERT_TRUE(tl.evaluate("right_foot_motion", 0.5 * (s.t_lift + s.t_land), x));
  EXPECT_NEAR(x.x[2], w.step_height, 1e-9);  // apex
  EXPECT_NEAR(x.x[0], 0.5 * (s.from.p.x() + s.to.p.x()), 1e-9);
  ASSERT_TRUE(tl.evaluate("right_foot_motion", s.t_lift, x));
  EXPECT_NEAR(x.xd[0], 0.0, 1e-9);  // lift-off at rest
  ASSERT_TRUE(tl.evaluate("right_foot_motion", s.t_land - 1e-9, x));
  EXPECT_NEAR(x.x[0], s.to.p.x(), 1e-6);
  EXPECT_NEAR(x.xd[2], 0.0, 1e-6);  // touch-down at rest
  // the CoM pieces are continuous in velocity at a knot
  wbc::SegmentSample a, b;
  tl.evaluate("com", 5.0 - 1e-7, a);
  tl.evaluate("com", 5.0, b);
  EXPECT_NEAR(a.xd[1], b.xd[1], 1e-5);
  EXPECT_NEAR(a.x[1], b.x[1], 1e-7);
}

}  // namespace
}  // namespace passid::planning
