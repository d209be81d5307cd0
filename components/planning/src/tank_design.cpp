// designWalkTank: the tank budget and P_low of a walk from its footsteps and CoM reference.
#include "passid/planning/tank_design.hpp"

#include <algorithm>
#include <cmath>

namespace passid::planning {
namespace {

constexpr double kGravity = 9.81;

/// Mass of the subtree that holds `frame`, from the base's child on the way to it.
double limbMass(const dynamics::Model& model, int frame) {
  int top = model.frames[static_cast<std::size_t>(frame)].body;
  while (top > 0 && model.parent[static_cast<std::size_t>(top)] > 0)
    top = model.parent[static_cast<std::size_t>(top)];
  double mass = 0.0;
  for (int b = 1; b < model.nbodies(); ++b) {
    int a = b;
    while (a > 0 && a != top) a = model.parent[static_cast<std::size_t>(a)];
    if (a == top) mass += model.inertia[static_cast<std::size_t>(b)].mass;
  }
  return mass;
}

}  // namespace

void postureFrictionWork(const wbc::ReferenceTimeline& timeline, const std::string& posture_task,
                         double t0, double t1, double dt, double coulomb, double viscous,
                         TankDesign& d) {
  d.friction_energy = d.friction_power = 0.0;
  if (coulomb <= 0.0 && viscous <= 0.0) return;
  wbc::SegmentSample x;
  for (double t = t0; t <= t1; t += dt) {
    if (!timeline.evaluate(posture_task, t, x)) continue;
    double power = 0.0;
    for (int j = 0; j < x.dim; ++j) {
      const double v = x.xd[static_cast<std::size_t>(j)];
      power += coulomb * std::abs(v) + viscous * v * v;
    }
    d.friction_energy += power * dt;
    d.friction_power = std::max(d.friction_power, power);
  }
}

TankDesign designWalkTank(const WalkPlan& plan, const WalkSettings& walk,
                          const dynamics::Model& model, const SoleFrames& soles,
                          const wbc::ReferenceTimeline& timeline, const std::string& posture_task) {
  TankDesign d;
  const TankDesignSettings& settings = walk.tank_design;
  const double leg[2] = {limbMass(model, soles.left), limbMass(model, soles.right)};
  d.leg_mass = std::max(leg[0], leg[1]);
  double swing_power = 0.0;
  for (const Footstep& s : plan.steps) {
    const double m = leg[s.side], T = s.t_land - s.t_lift;
    const double rise = std::max(s.from.p.z(), s.to.p.z()) + walk.step_height - s.from.p.z();
    const double v = 1.875 * (s.to.p - s.from.p).head<2>().norm() / T;  // min-jerk peak speed
    const double lift = m * kGravity * std::max(rise, 0.0);
    d.swing_energy = std::max(d.swing_energy, lift + 0.5 * m * v * v);
    swing_power = std::max(swing_power, 1.875 * lift / (0.5 * T));
  }
  const double M = model.total_mass;
  double com_power = 0.0;
  const double z0 = plan.com.empty() ? 0.0 : plan.com.front().z();
  for (std::size_t k = 0; k < plan.com.size(); ++k) {
    const Eigen::Vector3d& c = plan.com[k];
    const Eigen::Vector3d& cd = plan.com_vel[k];
    const Eigen::Vector3d& cdd = plan.com_acc[k];
    d.com_energy = std::max(d.com_energy, 0.5 * M * cd.squaredNorm() + M * kGravity * (c.z() - z0));
    com_power = std::max(com_power, M * (cd.dot(cdd) + kGravity * cd.z()));
  }
  d.peak_power = swing_power + com_power;
  postureFrictionWork(timeline, posture_task, 0.0, plan.t_end, plan.dt, settings.joint_coulomb,
                      settings.joint_viscous, d);
  d.e_max = settings.energy_margin * (d.swing_energy + d.com_energy + d.friction_energy);
  d.e_init = d.e_max;
  d.p_low = -settings.power_margin * (d.peak_power + d.friction_power);
  return d;
}

}  // namespace passid::planning
