// Footsteps from the goal, the ZMP reference of the contact sequence and the preview CoM.
#include "passid/planning/walk_plan.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "passid/planning/scripted_timeline.hpp"

namespace passid::planning {
namespace {

double yawOf(const Eigen::Matrix3d& R) {
  return std::atan2(R(1, 0), R(0, 0));
}

/// The point of a sole the ZMP aims at (world, horizontal).
Eigen::Vector2d zmpPoint(const WalkSettings& s, const dynamics::SE3& sole) {
  const Eigen::Vector3d p =
      sole.p + sole.R * Eigen::Vector3d(s.zmp_offset.x(), s.zmp_offset.y(), 0);
  return p.head<2>();
}

double smooth(double u) {  // min-jerk blend 0 -> 1
  u = std::clamp(u, 0.0, 1.0);
  return u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}

}  // namespace

SupportQuery flatGround() {
  return [](const Eigen::Vector2d&, double, double& h, Eigen::Vector3d& n) {
    h = 0.0;
    n = Eigen::Vector3d::UnitZ();
    return true;
  };
}

std::vector<Footstep> planFootsteps(const WalkSettings& s, const dynamics::SE3& left0,
                                    const dynamics::SE3& right0, const SupportQuery& support) {
  auto require = [](bool ok, const std::string& field, double value, const std::string& what) {
    if (!ok) {
      std::ostringstream m;
      m << field << ": " << value << " " << what;
      throw std::invalid_argument(m.str());
    }
  };
  require(std::isfinite(s.distance) && s.distance > 0.0, "distance", s.distance, "must be > 0");
  require(std::isfinite(s.step_length) && s.step_length > 0.0, "step_length", s.step_length,
          "must be > 0");
  require(std::isfinite(s.first_step) && s.first_step > 0.0 && s.first_step <= s.distance,
          "first_step", s.first_step, "must be in (0, distance]");
  for (auto [v, f] : {std::pair{s.single_support, "single_support"},
                      {s.double_support, "double_support"},
                      {s.first_shift, "first_shift"},
                      {s.final_shift, "final_shift"},
                      {s.release_duration, "release_duration"}})
    require(std::isfinite(v) && v > 0.0, f, v, "must be > 0");
  require(s.release_duration <= std::min(s.double_support, s.first_shift) + 1e-12,
          "release_duration", s.release_duration, "must not exceed double_support and first_shift");
  require(std::isfinite(s.start_time) && s.start_time >= 0.0, "start_time", s.start_time,
          "must be >= 0");
  require(std::isfinite(s.step_height) && s.step_height >= 0.0, "step_height", s.step_height,
          "must be >= 0");

  // Forward along the mean initial heading; each sole keeps its lateral offset.
  const double yaw = 0.5 * (yawOf(left0.R) + yawOf(right0.R));
  const Eigen::Vector2d ahead(std::cos(yaw), std::sin(yaw));
  dynamics::SE3 foot[2] = {left0, right0};
  const Eigen::Vector2d start[2] = {left0.p.head<2>(), right0.p.head<2>()};
  double advanced[2] = {0.0, 0.0};
  const double z0[2] = {left0.p.z(), right0.p.z()};
  double ground0[2] = {0.0, 0.0};
  for (int k = 0; k < 2; ++k) {
    Eigen::Vector3d n;
    if (!support(foot[k].p.head<2>(), yaw, ground0[k], n))
      throw std::invalid_argument("terrain: no surface under the initial " +
                                  std::string(k == 0 ? "left" : "right") + " sole");
  }
  std::vector<Footstep> steps;
  int side = s.right_first ? 1 : 0;
  double t = s.start_time + s.first_shift;
  constexpr double kEps = 1e-9;
  while (advanced[0] < s.distance - kEps || advanced[1] < s.distance - kEps) {
    if (steps.size() > 200) throw std::invalid_argument("step_length: more than 200 steps");
    double advance = steps.empty() ? s.first_step : s.step_length;
    advance = std::min(advance, s.distance - advanced[side]);
    const bool last =
        advanced[1 - side] >= s.distance - kEps && advanced[side] + advance >= s.distance - kEps;
    if (last && steps.size() > 0 && std::abs(advance - s.last_step) > 1e-3) {
      std::ostringstream m;
      m << "last_step: " << s.last_step << " m, but distance " << s.distance << ", first_step "
        << s.first_step << " and step_length " << s.step_length << " leave " << advance
        << " m for the last step";
      throw std::invalid_argument(m.str());
    }
    Footstep st;
    st.side = side;
    st.t_lift = t;
    st.t_land = t + s.single_support;
    st.from = foot[side];
    st.to = foot[side];
    // The nominal foothold, or the nearest one along the heading (1 cm apart, up to
    // max_adjust) whose sole has flat support: a step is never placed across an edge.
    const Eigen::Vector2d nominal = start[side] + (advanced[side] + advance) * ahead;
    Eigen::Vector2d xy = nominal;
    double h = 0.0;
    Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
    bool found = false;
    const int tries = static_cast<int>(std::floor(s.max_adjust / 0.01 + 1e-9));
    for (int k = 0; k <= 2 * tries && !found; ++k) {
      const double shift = 0.01 * ((k + 1) / 2) * (k % 2 == 1 ? -1.0 : 1.0);  // 0, -1, +1, ...
      xy = nominal + shift * ahead;
      found = support(xy, yaw, h, n);
    }
    if (!found) {
      std::ostringstream m;
      m << "terrain: no flat surface under step " << steps.size() << " within max_adjust "
        << s.max_adjust << " m of (" << nominal.x() << ", " << nominal.y() << ")";
      throw std::invalid_argument(m.str());
    }
    st.to.p << xy, h + (z0[side] - ground0[side]);
    st.to.R = aligned(st.from.R, n.normalized());
    steps.push_back(st);
    foot[side] = st.to;
    advanced[side] += advance;
    t = st.t_land + s.double_support;
    side = 1 - side;
  }
  return steps;
}

WalkPlan planWalk(const WalkSettings& s, std::vector<Footstep> steps, const dynamics::SE3& left0,
                  const dynamics::SE3& right0, const Eigen::Vector3d& com0) {
  WalkPlan plan;
  plan.steps = std::move(steps);
  plan.left0 = left0;
  plan.right0 = right0;
  const double dt = s.preview.dt;
  plan.dt = dt;
  if (plan.steps.empty()) throw std::invalid_argument("walk: no steps");
  plan.t_end = plan.steps.back().t_land + s.double_support + s.final_shift;

  // ZMP reference keyframes (t, point): piecewise linear.
  std::vector<std::pair<double, Eigen::Vector2d>> keys;
  dynamics::SE3 foot[2] = {left0, right0};
  keys.emplace_back(0.0, com0.head<2>());
  const Footstep& first = plan.steps.front();
  keys.emplace_back(first.t_lift - s.first_shift, com0.head<2>());
  keys.emplace_back(first.t_lift - s.release_duration, zmpPoint(s, foot[1 - first.side]));
  // Foot height offsets (from the initial soles) for the CoM height: their mean.
  std::vector<std::pair<double, double>> zkeys;  // (t, mean sole height change) at step ends
  zkeys.emplace_back(0.0, 0.0);
  const double base_z = 0.5 * (left0.p.z() + right0.p.z());
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const Footstep& st = plan.steps[i];
    const Eigen::Vector2d stance = zmpPoint(s, foot[1 - st.side]);
    keys.emplace_back(st.t_lift, stance);
    keys.emplace_back(st.t_land, stance);
    foot[st.side] = st.to;
    zkeys.emplace_back(st.t_lift, zkeys.back().second);
    zkeys.emplace_back(st.t_land, 0.5 * (foot[0].p.z() + foot[1].p.z()) - base_z);
    const bool last = i + 1 == plan.steps.size();
    const Eigen::Vector2d next =
        last ? Eigen::Vector2d(0.5 * (zmpPoint(s, foot[0]) + zmpPoint(s, foot[1])))
             : zmpPoint(s, foot[st.side]);
    keys.emplace_back(last ? plan.t_end : st.t_land + s.double_support, next);
  }
  const double tail = s.preview.horizon + 0.5;
  const auto n = static_cast<std::size_t>(std::ceil((plan.t_end + tail) / dt)) + 1;
  plan.zmp_ref.resize(n);
  std::size_t key = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    while (key + 1 < keys.size() && keys[key + 1].first <= t) ++key;
    if (key + 1 >= keys.size()) {
      plan.zmp_ref[k] = keys.back().second;
    } else {
      const double span = keys[key + 1].first - keys[key].first;
      const double u = span > 0.0 ? (t - keys[key].first) / span : 1.0;
      plan.zmp_ref[k] = keys[key].second + u * (keys[key + 1].second - keys[key].second);
    }
  }
  PreviewSettings ps = s.preview;
  ps.com_height = com0.z() - base_z;
  const ZmpPreview preview(ps);
  const CartTrajectory cart = preview.run(plan.zmp_ref, com0.head<2>());
  plan.zmp = cart.zmp;
  plan.com.resize(n);
  plan.com_vel.resize(n);
  plan.com_acc.resize(n);
  std::size_t zk = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    while (zk + 1 < zkeys.size() && zkeys[zk + 1].first <= t) ++zk;
    double z = zkeys.back().second, zd = 0.0, zdd = 0.0;
    if (zk + 1 < zkeys.size()) {
      const double a = zkeys[zk].second, b = zkeys[zk + 1].second;
      const double T = zkeys[zk + 1].first - zkeys[zk].first;
      const double u = T > 0.0 ? (t - zkeys[zk].first) / T : 1.0;
      z = a + (b - a) * smooth(u);
      if (T > 0.0) {
        zd = (b - a) * 30.0 * u * u * (1.0 - u) * (1.0 - u) / T;
        zdd = (b - a) * 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u) / (T * T);
      }
    }
    plan.com[k] << cart.pos[k], com0.z() + z;
    plan.com_vel[k] << cart.vel[k], zd;
    plan.com_acc[k] << cart.acc[k], zdd;
  }
  return plan;
}

std::string validateWalkPlan(const WalkSettings& s, const WalkPlan& plan) {
  std::ostringstream m;
  auto finite = [](const dynamics::SE3& X) { return X.p.allFinite() && X.R.allFinite(); };
  if (!(std::isfinite(plan.dt) && plan.dt > 0.0)) return "com: sample time is not > 0";
  if (plan.steps.empty()) return "steps: none";
  dynamics::SE3 foot[2] = {plan.left0, plan.right0};
  if (!finite(foot[0]) || !finite(foot[1])) return "initial soles: non-finite placement";
  double last_land = -1.0;
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const Footstep& st = plan.steps[i];
    m.str("");
    m << "steps[" << i << "]: ";
    if (st.side != 0 && st.side != 1) return m.str() + "side is not 0 (left) or 1 (right)";
    if (!std::isfinite(st.t_lift) || !std::isfinite(st.t_land) || !finite(st.to))
      return m.str() + "non-finite time or placement";
    if (!(st.t_lift > last_land) || !(st.t_land > st.t_lift)) {
      m << "times not increasing (lift " << st.t_lift << " s, land " << st.t_land
        << " s, previous landing " << last_land << " s)";
      return m.str();
    }
    if (i > 0 && plan.steps[i - 1].side == st.side) return m.str() + "the same foot twice in a row";
    const dynamics::SE3& stance = foot[1 - st.side];
    const Eigen::Vector3d d = stance.R.transpose() * (st.to.p - stance.p);
    if (std::abs(d.x()) > s.max_step_length) {
      m << "foothold " << std::abs(d.x()) << " m from the stance foot, more than "
        << "max_step_length " << s.max_step_length << " m";
      return m.str();
    }
    if ((st.side == 0 ? d.y() : -d.y()) < s.min_step_width) {
      m << "feet " << std::abs(d.y()) << " m apart laterally (or crossed), less than "
        << "min_step_width " << s.min_step_width << " m";
      return m.str();
    }
    if (std::abs(st.to.p.z() - st.from.p.z()) > s.max_step_height) {
      m << "height change " << st.to.p.z() - st.from.p.z() << " m, more than max_step_height "
        << s.max_step_height << " m";
      return m.str();
    }
    foot[st.side] = st.to;
    last_land = st.t_land;
  }
  if (plan.com.empty() || plan.com_vel.size() != plan.com.size() ||
      plan.com_acc.size() != plan.com.size())
    return "com: positions, velocities and accelerations differ in count";
  foot[0] = plan.left0;
  foot[1] = plan.right0;
  std::size_t step = 0;
  for (std::size_t k = 0; k < plan.com.size(); ++k) {
    const double t = static_cast<double>(k) * plan.dt;
    if (!plan.com[k].allFinite() || !plan.com_vel[k].allFinite() || !plan.com_acc[k].allFinite()) {
      m.str("");
      m << "com[" << k << "] (t = " << t << " s): non-finite value";
      return m.str();
    }
    while (step < plan.steps.size() && plan.steps[step].t_land <= t) {
      foot[plan.steps[step].side] = plan.steps[step].to;
      ++step;
    }
    const Eigen::Vector3d mid = 0.5 * (foot[0].p + foot[1].p);
    const double off = (plan.com[k] - mid).head<2>().norm();
    if (off > s.max_com_offset) {
      m.str("");
      m << "com[" << k << "] (t = " << t << " s): " << off
        << " m from the feet's midpoint, more than max_com_offset " << s.max_com_offset << " m";
      return m.str();
    }
  }
  return "";
}

}  // namespace passid::planning
