// WalkPlanRequest <-> WalkPlan: sizes, sides and finite numbers checked, steps chained per foot.
#include "passid/planner_bridge/walk_plan_messages.hpp"

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace passid::planner_bridge {
namespace {

// "field: value what" with the value as a stream prints it (nan, inf, -0.2).
template <class T>
std::string bad(const std::string& field, const T& value, const std::string& what) {
  std::ostringstream m;
  m << field << ": " << value << " " << what;
  return m.str();
}

std::string index(const std::string& name, std::size_t i) {
  return name + "[" + std::to_string(i) + "]";
}

// "" or the first non-finite component of a 3-array, named field[k].
std::string finite3(const std::string& field, const std::array<double, 3>& v) {
  for (std::size_t k = 0; k < 3; ++k)
    if (!std::isfinite(v[k])) return bad(index(field, k), v[k], "is not finite");
  return "";
}

}  // namespace

std::string walkPlanFromMessage(const msg::WalkPlanRequest& r, const dynamics::SE3& left0,
                                const dynamics::SE3& right0, planning::WalkPlan& plan) {
  plan = planning::WalkPlan{};
  if (!(std::isfinite(r.dt()) && r.dt() > 0.0)) return bad("dt", r.dt(), "s is not > 0");
  if (r.steps().empty()) return "steps: none";
  if (r.steps().size() > kMaxPlannedSteps)
    return bad("steps", r.steps().size(), "steps, more than " + std::to_string(kMaxPlannedSteps));
  if (r.com().size() < 2) return bad("com", r.com().size(), "samples, at least 2 are needed");
  if (r.com().size() > kMaxComSamples)
    return bad("com", r.com().size(), "samples, more than " + std::to_string(kMaxComSamples));

  plan.dt = r.dt();
  plan.left0 = left0;
  plan.right0 = right0;
  dynamics::SE3 foot[2] = {left0, right0};
  plan.steps.reserve(r.steps().size());
  for (std::size_t i = 0; i < r.steps().size(); ++i) {
    const msg::PlannedFootstep& m = r.steps()[i];
    const std::string f = index("steps", i);
    if (m.side() != msg::FOOT_LEFT && m.side() != msg::FOOT_RIGHT)
      return bad(f + ".side", static_cast<int>(m.side()), "is not 0 (left) or 1 (right)");
    if (!std::isfinite(m.t_lift())) return bad(f + ".t_lift", m.t_lift(), "is not finite");
    if (!std::isfinite(m.t_land())) return bad(f + ".t_land", m.t_land(), "is not finite");
    const msg::Vector3& p = m.target().position();
    const std::array<double, 3> xyz = {p.x(), p.y(), p.z()};
    if (std::string e = finite3(f + ".target.position", xyz); !e.empty()) return e;
    const msg::Quaternion& q = m.target().orientation();
    Eigen::Quaterniond quat(q.w(), q.x(), q.y(), q.z());
    const double norm = quat.norm();
    if (!std::isfinite(norm) || std::abs(norm - 1.0) > 1e-6)
      return bad(f + ".target.orientation", norm, "is the norm, not 1 (a unit quaternion x y z w)");
    planning::Footstep st;
    st.side = m.side();
    st.t_lift = m.t_lift();
    st.t_land = m.t_land();
    st.from = foot[st.side];
    st.to.p << xyz[0], xyz[1], xyz[2];
    st.to.R = quat.normalized().toRotationMatrix();
    foot[st.side] = st.to;
    plan.steps.push_back(st);
  }

  const std::size_t n = r.com().size();
  plan.com.resize(n);
  plan.com_vel.resize(n);
  plan.com_acc.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const msg::CoMSample& c = r.com()[k];
    const std::string f = index("com", k);
    if (std::string e = finite3(f + ".position", c.position()); !e.empty()) return e;
    if (std::string e = finite3(f + ".velocity", c.velocity()); !e.empty()) return e;
    if (std::string e = finite3(f + ".acceleration", c.acceleration()); !e.empty()) return e;
    plan.com[k] = Eigen::Map<const Eigen::Vector3d>(c.position().data());
    plan.com_vel[k] = Eigen::Map<const Eigen::Vector3d>(c.velocity().data());
    plan.com_acc[k] = Eigen::Map<const Eigen::Vector3d>(c.acceleration().data());
  }
  plan.t_end = static_cast<double>(n - 1) * plan.dt;
  // the CoM must be planned over every step (after the last sample its reference stands still)
  double last_land = plan.steps.front().t_land;
  std::size_t last = 0;
  for (std::size_t i = 1; i < plan.steps.size(); ++i)
    if (plan.steps[i].t_land > last_land) last_land = plan.steps[i].t_land, last = i;
  if (plan.t_end < last_land - 1e-9) {
    std::ostringstream m;
    m << "com: " << n << " samples every " << plan.dt << " s end at " << plan.t_end
      << " s, before the last landing (" << index("steps", last) << ".t_land " << last_land
      << " s)";
    return m.str();
  }
  return "";
}

msg::WalkPlanRequest walkPlanToMessage(const planning::WalkPlan& plan, unsigned plan_id,
                                       std::size_t samples) {
  if (samples == 0) samples = plan.com.size();
  if (samples > plan.com.size() || plan.com_vel.size() < samples || plan.com_acc.size() < samples)
    throw std::length_error("walkPlanToMessage: " + std::to_string(samples) +
                            " CoM samples asked, the plan has " + std::to_string(plan.com.size()));
  if (samples > kMaxComSamples)
    throw std::length_error("walkPlanToMessage: " + std::to_string(samples) +
                            " CoM samples, a request holds " + std::to_string(kMaxComSamples) +
                            " (send fewer or coarser ones)");
  if (plan.steps.size() > kMaxPlannedSteps)
    throw std::length_error("walkPlanToMessage: " + std::to_string(plan.steps.size()) +
                            " steps, a request holds " + std::to_string(kMaxPlannedSteps));
  msg::WalkPlanRequest r;
  r.plan_id(plan_id);
  r.dt(plan.dt);
  r.steps().reserve(plan.steps.size());
  for (const planning::Footstep& st : plan.steps) {
    msg::PlannedFootstep m;
    m.side(static_cast<uint8_t>(st.side));
    m.t_lift(st.t_lift);
    m.t_land(st.t_land);
    m.target().position().x(st.to.p.x());
    m.target().position().y(st.to.p.y());
    m.target().position().z(st.to.p.z());
    const Eigen::Quaterniond q(st.to.R);
    m.target().orientation().x(q.x());
    m.target().orientation().y(q.y());
    m.target().orientation().z(q.z());
    m.target().orientation().w(q.w());
    r.steps().push_back(m);
  }
  r.com().resize(samples);
  for (std::size_t k = 0; k < samples; ++k) {
    msg::CoMSample& c = r.com()[k];
    for (int i = 0; i < 3; ++i) {
      c.position()[static_cast<std::size_t>(i)] = plan.com[k][i];
      c.velocity()[static_cast<std::size_t>(i)] = plan.com_vel[k][i];
      c.acceleration()[static_cast<std::size_t>(i)] = plan.com_acc[k][i];
    }
  }
  return r;
}

}  // namespace passid::planner_bridge
