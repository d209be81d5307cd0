// Closed loop of the controller on the rigid-contact plant: balance, CoM tracking, passivity.
#include <gtest/gtest.h>

#include <cmath>

#include "passid/dynamics/centroidal.hpp"
#include "rigid_contact_plant.hpp"
#include "test_support.hpp"

namespace passid::wbc {
namespace {

using testing::halfSitting;
using testing::talos;

/// What a closed-loop run measured.
struct RunResult {
  double worst_com_error = 0.0;     ///< |com - com reference| (m)
  double worst_passivity = -1e300;  ///< max over cycles of Hdot - (-v^T N^T tau) (W)
  int fallbacks = 0;
  int torque_bound_cycles = 0;      ///< cycles with an active torque bound
  int passivity_active_cycles = 0;  ///< cycles with the passivity row active
  double min_energy = 1e300, max_energy = -1e300;
  double max_b_reference = 0.0;        ///< max |B_ref|, the references' own power (W)
  double worst_threshold_error = 0.0;  ///< max |p_low telemetry - eq. 28's threshold| (W)
  double min_gamma = 1.0;
  std::vector<Eigen::VectorXd> q;  ///< every 10th configuration
};

/// Runs `seconds` of closed loop with a lateral CoM sinusoid of `amplitude` (m) at `hz`.
RunResult run(Controller& c, const dynamics::Model& m, double seconds, double amplitude,
              double hz) {
  const Eigen::VectorXd q0 = halfSitting();
  testing::RigidContactPlant plant(m, q0, {"left_sole_link", "right_sole_link"});
  auto& com = static_cast<ComTask&>(*c.task("com"));
  const dynamics::Vector3 com0 = com.referencePosition();
  dynamics::Data d(m);
  RunResult r;
  const int steps = static_cast<int>(seconds * 1000);
  const int nj = m.nj;
  for (int k = 0; k < steps; ++k) {
    const double t = k * 1e-3, w = 2.0 * M_PI * hz;
    const dynamics::Vector3 ref = com0 + dynamics::Vector3(0.0, amplitude * std::sin(w * t), 0.0);
    com.setReference(ref, dynamics::Vector3(0.0, amplitude * w * std::cos(w * t), 0.0),
                     dynamics::Vector3(0.0, -amplitude * w * w * std::sin(w * t), 0.0));
    const ControllerOutput& out = c.step(t, plant.q(), plant.v());
    if (out.status != StepStatus::Ok) ++r.fallbacks;
    r.worst_passivity = std::max(r.worst_passivity, out.tank.h_dot - out.tank.port_power);
    r.min_energy = std::min(r.min_energy, out.tank.energy);
    r.max_energy = std::max(r.max_energy, out.tank.energy);
    r.max_b_reference = std::max(r.max_b_reference, std::abs(out.tank.b_reference));
    const TankParameters& tank = c.tank().parameters();
    const double threshold = tank.power_limit == PowerLimit::Reference
                                 ? tank.p_low + std::min(0.0, out.tank.b_reference)
                                 : tank.p_low;
    r.worst_threshold_error =
        std::max(r.worst_threshold_error, std::abs(out.tank.p_low - threshold));
    r.min_gamma = std::min(r.min_gamma, out.tank.gamma);
    const Eigen::VectorXi& active = c.solverResult().active_ineq;
    if (active.head(nj).cwiseAbs().sum() > 0) ++r.torque_bound_cycles;
    const auto passivity_row = active.size() - 2;  // the main passivity row (eq. 41)
    if (active[passivity_row] != 0) ++r.passivity_active_cycles;
    plant.step(out.tau, 1e-3);
    dynamics::forwardKinematics(m, d, plant.q());
    if (k > 500)
      r.worst_com_error = std::max(r.worst_com_error, (dynamics::centerOfMass(m, d) - ref).norm());
    if (k % 10 == 0) r.q.push_back(plant.q());
  }
  return r;
}

TEST(ClosedLoop, BalancesInHalfSittingForTenSeconds) {
  const dynamics::Model& m = talos();
  auto c = buildControllerFromYaml(m, testing::controllerConfig(), halfSitting());
  const RunResult r = run(*c, m, 10.0, 0.0, 0.0);
  EXPECT_EQ(r.fallbacks, 0);
  EXPECT_LT(r.worst_com_error, 1e-3);
  EXPECT_LT(r.worst_passivity, 1e-6);
  EXPECT_GE(r.min_energy, c->settings().tank.e_min - 1e-12);
  EXPECT_LE(r.max_energy, c->settings().tank.e_max + 1e-12);
  EXPECT_EQ(r.max_b_reference, 0.0);  // references at rest draw nothing
  EXPECT_EQ(r.worst_threshold_error, 0.0);
}

TEST(ClosedLoop, TracksACentreOfMassSinusoid) {
  const dynamics::Model& m = talos();
  auto c = buildControllerFromYaml(m, testing::controllerConfig(), halfSitting());
  const RunResult r = run(*c, m, 8.0, 0.02, 0.25);  // +-2 cm sideways at 0.25 Hz
  EXPECT_EQ(r.fallbacks, 0);
  EXPECT_LT(r.worst_com_error, 3e-3);
  EXPECT_LT(r.worst_passivity, 1e-6) << "eq. 34 violated";
  EXPECT_GE(r.min_energy, c->settings().tank.e_min - 1e-12);
  EXPECT_LE(r.max_energy, c->settings().tank.e_max + 1e-12);
}

/// +-1 cm at 1.5 Hz asks the tank for more than P_low = -1 W at its accelerations (the CoM's
/// kinetic energy alone, 1/2 M A^2 w^3 = 4 W at its peak): with the paper's constant threshold
/// gamma drops to 0.25 and the CoM lags 15 mm; with the threshold that follows the references
/// (tank.power_limit: reference) the draw the reference accounts for passes and the CoM lags a
/// third of that (gamma still acts on the rest: the posture task holds q0, and the CoM's motion
/// stretches its spring, which no reference accounts for). The tank (E_max 5 J) bounds the
/// energy and eq. 34 holds at every cycle in both.
TEST(ClosedLoop, AThresholdThatFollowsTheReferencesLetsAFastSinusoidThrough) {
  const dynamics::Model& m = talos();
  RunResult r[2];
  for (PowerLimit limit : {PowerLimit::Constant, PowerLimit::Reference}) {
    auto c = buildControllerFromYaml(m, testing::controllerConfig(), halfSitting());
    TankParameters p = c->settings().tank;
    p.power_limit = limit;
    c->tank().setParameters(p);
    RunResult& x = r[static_cast<int>(limit)];
    x = run(*c, m, 6.0, 0.01, 1.5);
    EXPECT_EQ(x.fallbacks, 0);
    EXPECT_LT(x.worst_passivity, 1e-6) << "eq. 34 violated";
    EXPECT_GE(x.min_energy, p.e_min - 1e-12);
    EXPECT_LE(x.max_energy, p.e_max + 1e-12);
    EXPECT_LT(x.worst_threshold_error, 1e-12);
    EXPECT_GT(x.max_b_reference, 1.0);  // the reference draws more than |P_low| at its peaks
  }
  printf("CoM error constant %.2f mm (gamma min %.2f), reference %.2f mm (gamma min %.2f)\n",
         1e3 * r[0].worst_com_error, r[0].min_gamma, 1e3 * r[1].worst_com_error, r[1].min_gamma);
  EXPECT_LT(r[0].min_gamma, 0.4);
  EXPECT_GT(r[1].min_gamma, r[0].min_gamma + 0.1);
  EXPECT_LT(r[1].worst_com_error, 0.5 * r[0].worst_com_error);
}

/// With torque limits that bind, the passivity constraint still holds at every cycle.
TEST(ClosedLoop, PassivityHoldsWhenTorqueBoundsAreActive) {
  dynamics::Model m = talos();
  for (const char* j : {"leg_left_4_joint", "leg_right_4_joint"})
    m.effort_limit[m.jointId(j).value()] = 60.0;  // the QP's own split asks ~80 of one knee
  auto c = buildControllerFromYaml(m, testing::controllerConfig(), halfSitting());
  const RunResult r = run(*c, m, 3.0, 0.02, 0.25);
  EXPECT_EQ(r.fallbacks, 0);
  EXPECT_GT(r.torque_bound_cycles, 100) << "the torque bounds were meant to bind";
  EXPECT_LT(r.worst_passivity, 1e-6) << "eq. 34 violated with active torque bounds";
}

/// With a tank that never binds, the passive and classic controllers move the robot alike. The
/// passivity row is active by construction (it reads v^T M (a - J^+ o) <= 0 then), so the two
/// differ by what it trims from the QP optimum: a fraction of a milliradian.
TEST(ClosedLoop, ClassicMatchesPassiveWhenTheTankNeverBinds) {
  const dynamics::Model& m = talos();
  auto passive = buildControllerFromYaml(m, testing::controllerConfig(), halfSitting());
  auto classic = buildControllerFromYaml(m, testing::controllerConfig(), halfSitting());
  classic->setMode(ControllerMode::Classic);
  TankParameters big;
  big.e_max = 1e6;
  big.e_init = 5e5;
  big.p_low = -1e6;
  passive->tank().setParameters(big);
  passive->tank().reset();
  const RunResult a = run(*passive, m, 4.0, 0.02, 0.25);
  const RunResult b = run(*classic, m, 4.0, 0.02, 0.25);
  ASSERT_EQ(a.q.size(), b.q.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < a.q.size(); ++k) worst = std::max(worst, (a.q[k] - b.q[k]).norm());
  EXPECT_LT(worst, 1e-3);
  printf("passive vs classic: max |dq| = %.3e, passivity row active in %d cycles\n", worst,
         a.passivity_active_cycles);
}

/// A state with NaN or a wrong size never produces a NaN torque: the last good one is held.
TEST(ClosedLoop, BadStateHoldsTheLastGoodTorque) {
  const dynamics::Model& m = talos();
  auto c = buildControllerFromYaml(m, testing::controllerConfig(), halfSitting());
  const Eigen::VectorXd q = halfSitting(), v = Eigen::VectorXd::Zero(m.nv);
  const Eigen::VectorXd good = c->step(0.0, q, v).tau;
  ASSERT_EQ(c->output().status, StepStatus::Ok);
  Eigen::VectorXd v_nan = v;
  v_nan[10] = std::nan("");
  const ControllerOutput& out = c->step(0.001, q, v_nan);
  EXPECT_EQ(out.status, StepStatus::BadState);
  EXPECT_TRUE(out.tau.allFinite());
  EXPECT_EQ(out.tau, good);
  EXPECT_EQ(c->step(0.002, q.head(10), v).status, StepStatus::BadState);
  EXPECT_EQ(c->step(0.003, q, v).status, StepStatus::Ok);
}

}  // namespace
}  // namespace passid::wbc
