// toJson(): the fields of each sample under their IDL names (arrays cut to their used size).
#include "passid/cli/msg_json.hpp"

#include <algorithm>

namespace passid::cli {
namespace {

using nlohmann::json;

json v3(const msg::Vector3& v) {
  return json::array({v.x(), v.y(), v.z()});
}
json quat(const msg::Quaternion& q) {
  return json::array({q.x(), q.y(), q.z(), q.w()});
}
template <class A>
json head(const A& a, int n) {
  json out = json::array();
  for (int i = 0; i < n; ++i) out.push_back(a[i]);
  return out;
}
template <class V>
json strings(const V& v) {
  json out = json::array();
  for (const auto& s : v) out.push_back(s.to_string());
  return out;
}

}  // namespace

const char* parameterKindName(int kind) {
  switch (kind) {
    case msg::PARAM_DECLARED:
      return "declared";
    case msg::PARAM_ACCEPTED:
      return "accepted";
    case msg::PARAM_REJECTED:
      return "rejected";
    default:
      return "unknown";
  }
}

json toJson(const msg::RobotState& s) {
  const int nj = std::min<int>(s.nj(), 64), nw = std::min<int>(s.n_wrenches(), 8);
  json wrenches = json::array();
  for (int w = 0; w < nw; ++w)
    wrenches.push_back(
        {{"force", v3(s.wrench()[w].force())}, {"torque", v3(s.wrench()[w].torque())}});
  return {{"seq", s.seq()},
          {"t", s.t()},
          {"nj", s.nj()},
          {"base_position", v3(s.base_position())},
          {"base_orientation", quat(s.base_orientation())},
          {"base_linear_velocity", v3(s.base_linear_velocity())},
          {"base_angular_velocity", v3(s.base_angular_velocity())},
          {"q", head(s.q(), nj)},
          {"v", head(s.v(), nj)},
          {"tau", head(s.tau(), nj)},
          {"wrench", wrenches},
          {"imu_orientation", quat(s.imu_orientation())},
          {"imu_angular_velocity", v3(s.imu_angular_velocity())},
          {"imu_linear_acceleration", v3(s.imu_linear_acceleration())},
          {"flags", s.flags()}};
}

json toJson(const msg::TankState& s) {
  return {{"seq", s.seq()},
          {"t", s.t()},
          {"mode", s.mode()},
          {"energy", s.energy()},
          {"energy_rate", s.energy_rate()},
          {"alpha", s.alpha()},
          {"beta", s.beta()},
          {"gamma", s.gamma()},
          {"b_sigma", s.b_sigma()},
          {"b_phi", s.b_phi()},
          {"s", s.s()},
          {"s_dot", s.s_dot()},
          {"h", s.h()},
          {"h_dot", s.h_dot()},
          {"port_power", s.port_power()},
          {"h_ext", s.h_ext()},
          {"storage_correction", s.storage_correction()},
          {"port_correction", s.port_correction()},
          {"storage_initial", s.storage_initial()},
          {"first_seq", s.first_seq()},
          {"s_paper", s.s_paper()},
          {"lambda_kp_min_eig", s.lambda_kp_min_eig()},
          {"e_min", s.e_min()},
          {"e_max", s.e_max()},
          {"p_low", s.p_low()}};
}

json toJson(const msg::ControllerStatus& s) {
  return {{"seq", s.seq()},
          {"t", s.t()},
          {"step_status", s.step_status()},
          {"qp_status", s.qp_status()},
          {"qp_iterations", s.qp_iterations()},
          {"dynamics_us", s.dynamics_us()},
          {"tank_us", s.tank_us()},
          {"build_us", s.build_us()},
          {"solve_us", s.solve_us()},
          {"total_us", s.total_us()},
          {"fallback_used", s.fallback_used()},
          {"contact_residual", s.contact_residual()},
          {"plan_time", s.plan_time()},
          {"plan_rate", s.plan_rate()},
          {"contact_lost", s.contact_lost()},
          {"force_task_active", s.force_task_active()},
          {"force_desired", s.force_desired()},
          {"force_measured", s.force_measured()},
          {"com", v3(s.com())},
          {"com_reference", v3(s.com_reference())},
          {"left_sole", v3(s.left_sole())},
          {"right_sole", v3(s.right_sole())},
          {"left_sole_reference", v3(s.left_sole_reference())},
          {"right_sole_reference", v3(s.right_sole_reference())},
          {"base_estimated", s.base_estimated()},
          {"base_position", v3(s.base_position())},
          {"base_orientation", quat(s.base_orientation())},
          {"base_linear_velocity", v3(s.base_linear_velocity())},
          {"base_angular_velocity", v3(s.base_angular_velocity())},
          {"estimator_us", s.estimator_us()},
          {"active_tasks", strings(s.active_tasks())},
          {"active_contacts", strings(s.active_contacts())}};
}

json toJson(const msg::PassivityReport& r) {
  return {{"t", r.t()},
          {"seq", r.seq()},
          {"independent_work", r.independent_work()},
          {"independent_budget", r.independent_budget()},
          {"independent_margin", r.independent_margin()},
          {"independent_violations", r.independent_violations()},
          {"independent_checked", r.independent_checked()},
          {"balance", r.balance()},
          {"balance_violations", r.balance_violations()},
          {"unchecked_time", r.unchecked_time()},
          {"storage", r.storage()},
          {"rate_excess", r.rate_excess()},
          {"tank_energy", r.tank_energy()},
          {"tank_in_bounds", r.tank_in_bounds()},
          {"consistency_violations", r.consistency_violations()},
          {"tank_violations", r.tank_violations()},
          {"samples", r.samples()}};
}

json toJson(const msg::Event& e) {
  return {{"t", e.t()},
          {"source", e.source().to_string()},
          {"kind", e.kind().to_string()},
          {"text", e.text().to_string()},
          {"value", e.value()}};
}

json toJson(const msg::ParameterEvent& e) {
  return {{"component", e.component_name().to_string()},
          {"name", e.name().to_string()},
          {"kind", parameterKindName(e.kind())},
          {"request_id", e.request_id()},
          {"t", e.t()},
          {"values", e.values()},
          {"text", e.text().to_string()},
          {"reason", e.reason().to_string()},
          {"size", e.size()},
          {"min_value", e.min_value()},
          {"max_value", e.max_value()},
          {"unit", e.unit().to_string()},
          {"doc", e.doc().to_string()},
          {"changeable_while_active", e.changeable_while_active()}};
}

}  // namespace passid::cli
