// The controller component's gain ramps (components/controller/README.md, "Runtime gain
// changes"): a ramp advances and the step runs with the ramped gains without heap allocation;
// the ramp reaches its target after gains.ramp_time; an unaffordable change is refused; classic
// mode applies at once.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>

#include "../unit/allocation_counter.hpp"
#include "../unit/wbc/test_support.hpp"
#include "passid/control/gain_ramps.hpp"

namespace passid::control {
namespace {

TEST(GainRamps, RampIsAllocationFreeAndReachesTheTarget) {
  const dynamics::Model& m = wbc::testing::talos();
  const Eigen::VectorXd q0 = wbc::testing::halfSitting();
  const Eigen::VectorXd v0 = Eigen::VectorXd::Zero(m.nv);
  auto c = wbc::buildControllerFromYaml(m, wbc::testing::controllerConfig(), q0);
  GainRamps ramps;
  ramps.settings.time_s = 0.1;
  ramps.configure(*c, {"com", "posture"});
  double t = 0.0;
  for (int k = 0; k < 5; ++k, t += 1e-3) {
    ramps.advance(t);
    c->step(t, q0, v0);
  }
  wbc::MotionTask& posture = *c->task("posture");
  const Eigen::VectorXd kp0 = posture.kpFull(), kp1 = 1.5 * kp0;
  const Eigen::VectorXd kd1 = Eigen::VectorXd::Constant(3, 7.0);
  std::string detail;
  ASSERT_EQ(ramps.request("posture", &kp1, nullptr, nullptr, detail), "");
  EXPECT_NE(detail.find("ramped over 0.1 s"), std::string::npos) << detail;
  ASSERT_EQ(ramps.request("com", nullptr, &kd1, nullptr, detail), "");
  EXPECT_TRUE(ramps.ramping("posture"));
  EXPECT_EQ(ramps.targetKp("posture"), kp1);

  long allocations = 0, step_allocations = 0;
  double mid = 0.0;
  for (int k = 0; k < 150; ++k, t += 1e-3) {
    long ramp_allocations = 0;
    {
      passid::testing::AllocationWindow window;
      ramps.advance(t);
      ramp_allocations = window.count();
    }
    allocations += ramp_allocations;
    const wbc::ControllerOutput* step_out = nullptr;
    {
      passid::testing::AllocationWindow window;
      step_out = &c->step(t, q0, v0);
      step_allocations += window.count();
    }
    const wbc::ControllerOutput& out = *step_out;
    ASSERT_EQ(out.status, wbc::StepStatus::Ok) << "cycle " << k;
    if (k == 50) mid = posture.kpFull()[0];
  }
  EXPECT_EQ(allocations, 0) << "heap allocations in 150 cycles of the ramp";
  EXPECT_EQ(step_allocations, 0) << "heap allocations in 150 steps with ramped gains";
  EXPECT_GT(mid, kp0[0] + 1e-9);
  EXPECT_LT(mid, kp1[0] - 1e-9);
  EXPECT_FALSE(ramps.ramping("posture"));
  EXPECT_EQ(posture.kpFull(), kp1);
  EXPECT_EQ(c->task("com")->kdFull(), kd1);
  const auto done = ramps.takeFinished();
  EXPECT_EQ(done.size(), 2u);
  for (const auto& d : done) std::cout << d << "\n";

  // an increase the tank cannot pay (estimate (r - 1) S > E_tank - E_min - margin)
  const double s = c->output().tank.s;
  const double available = c->tank().energy() - c->tank().parameters().e_min;
  if (s > 1e-9) {
    const Eigen::VectorXd kp_big = (2.0 * available / s + 2.0) * kp1;
    EXPECT_NE(ramps.request("posture", &kp_big, nullptr, nullptr, detail).find("cannot pay"),
              std::string::npos);
    EXPECT_EQ(posture.kpFull(), kp1);
  }
  // classic mode: at once
  c->setMode(wbc::ControllerMode::Classic);
  ASSERT_EQ(ramps.request("posture", &kp0, nullptr, nullptr, detail), "");
  EXPECT_EQ(posture.kpFull(), kp0);
  EXPECT_NE(detail.find("at once"), std::string::npos);
  // the counters work: an Eigen vector (malloc) and a std::string (operator new)
  passid::testing::AllocationWindow window;
  {
    Eigen::VectorXd x = Eigen::VectorXd::Random(100);
    std::string text(100, 'x');
    EXPECT_GT(x.size() + text.size(), 0u);
  }
  EXPECT_GT(window.count(), 1);
}

}  // namespace
}  // namespace passid::control
