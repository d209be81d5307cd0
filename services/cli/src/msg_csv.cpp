// CSV formatting of the recorded samples (std::to_chars: fast, locale-free, round-trip).
#include "passid/cli/msg_csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace passid::cli {
namespace {

void num(std::string& out, double x) {
  out += ',';
  appendNumber(out, x);
}
void integer(std::string& out, unsigned long long x, bool comma = true) {
  if (comma) out += ',';
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof(buf), x);
  out.append(buf, r.ptr);
}
void vec3(std::string& out, const msg::Vector3& v) {
  num(out, v.x());
  num(out, v.y());
  num(out, v.z());
}
void names(std::string& h, const std::string& prefix, int n) {
  for (int i = 0; i < n; ++i) h += "," + prefix + std::to_string(i);
}
void names3(std::string& h, const std::string& prefix) {
  h += "," + prefix + "x," + prefix + "y," + prefix + "z";
}
/// Quotes text for CSV (doubling inner quotes).
void text(std::string& out, const std::string& s) {
  out += ",\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += (c == '\n' || c == '\r') ? ' ' : c;
  }
  out += '"';
}
int joints(const msg::RobotState& s) {
  return std::min<int>(s.nj(), 64);
}
int wrenches(const msg::RobotState& s) {
  return std::min<int>(s.n_wrenches(), 8);
}

}  // namespace

void appendNumber(std::string& out, double x) {
  if (std::isnan(x)) {
    out += "nan";
    return;
  }
  if (std::isinf(x)) {
    out += x > 0 ? "inf" : "-inf";
    return;
  }
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), x);
  out.append(buf, r.ptr);
}

std::string csvHeader(const msg::RobotState& first) {
  std::string h = "seq,t,nj";
  names3(h, "base_p");
  h += ",base_qx,base_qy,base_qz,base_qw";
  names3(h, "base_v");
  names3(h, "base_w");
  names(h, "q", joints(first));
  names(h, "v", joints(first));
  names(h, "tau", joints(first));
  for (int w = 0; w < wrenches(first); ++w) {
    const std::string p = "wrench" + std::to_string(w) + "_";
    names3(h, p + "f");
    names3(h, p + "n");
  }
  h += ",imu_qx,imu_qy,imu_qz,imu_qw";
  names3(h, "imu_w");
  names3(h, "imu_a");
  h += ",flags";
  return h;
}

void appendCsvRow(std::string& out, const msg::RobotState& s, const msg::RobotState& first) {
  const int nj = joints(first), nw = wrenches(first);
  integer(out, s.seq(), false);
  num(out, s.t());
  integer(out, s.nj());
  vec3(out, s.base_position());
  const auto& o = s.base_orientation();
  num(out, o.x());
  num(out, o.y());
  num(out, o.z());
  num(out, o.w());
  vec3(out, s.base_linear_velocity());
  vec3(out, s.base_angular_velocity());
  for (int i = 0; i < nj; ++i) num(out, s.q()[i]);
  for (int i = 0; i < nj; ++i) num(out, s.v()[i]);
  for (int i = 0; i < nj; ++i) num(out, s.tau()[i]);
  for (int w = 0; w < nw; ++w) {
    vec3(out, s.wrench()[w].force());
    vec3(out, s.wrench()[w].torque());
  }
  const auto& io = s.imu_orientation();
  num(out, io.x());
  num(out, io.y());
  num(out, io.z());
  num(out, io.w());
  vec3(out, s.imu_angular_velocity());
  vec3(out, s.imu_linear_acceleration());
  integer(out, s.flags());
}

std::string csvHeader(const msg::JointCommand& first) {
  std::string h = "seq,t,nj";
  names(h, "tau", std::min<int>(first.nj(), 64));
  return h + ",status";
}

void appendCsvRow(std::string& out, const msg::JointCommand& c, const msg::JointCommand& first) {
  integer(out, c.seq(), false);
  num(out, c.t());
  integer(out, c.nj());
  for (int i = 0; i < std::min<int>(first.nj(), 64); ++i) num(out, c.tau()[i]);
  integer(out, c.status());
}

std::string csvHeader(const msg::TankState&) {
  return "seq,t,mode,energy,energy_rate,alpha,beta,gamma,b_sigma,b_phi,s,s_dot,h,h_dot,"
         "port_power,h_ext,storage_correction,port_correction,storage_initial,first_seq,s_paper,"
         "lambda_kp_min_eig,e_min,e_max,p_low";
}

void appendCsvRow(std::string& out, const msg::TankState& s, const msg::TankState&) {
  integer(out, s.seq(), false);
  num(out, s.t());
  integer(out, s.mode());
  for (double x : {s.energy(), s.energy_rate(), s.alpha(), s.beta(), s.gamma(), s.b_sigma(),
                   s.b_phi(), s.s(), s.s_dot(), s.h(), s.h_dot(), s.port_power(), s.h_ext(),
                   s.storage_correction(), s.port_correction(), s.storage_initial()})
    num(out, x);
  integer(out, s.first_seq());
  for (double x : {s.s_paper(), s.lambda_kp_min_eig(), s.e_min(), s.e_max(), s.p_low()})
    num(out, x);
}

std::string csvHeader(const msg::ControllerStatus&) {
  return "seq,t,step_status,qp_status,qp_iterations,dynamics_us,tank_us,build_us,solve_us,"
         "total_us,contact_residual,plan_time,plan_rate,fallback_used,contact_lost,"
         "force_task_active,force_desired,force_measured,"
         "com_x,com_y,com_z,com_ref_x,com_ref_y,com_ref_z,lf_x,lf_y,lf_z,rf_x,rf_y,rf_z,lf_ref_x,"
         "lf_ref_y,lf_ref_z,rf_ref_x,rf_ref_y,rf_ref_z,base_estimated,base_x,base_y,base_z,base_qx,"
         "base_qy,base_qz,base_qw,base_vx,base_vy,base_vz,base_wx,base_wy,base_wz,estimator_us,"
         "active_tasks,active_contacts";
}

void appendCsvRow(std::string& out, const msg::ControllerStatus& s, const msg::ControllerStatus&) {
  integer(out, s.seq(), false);
  num(out, s.t());
  integer(out, s.step_status());
  integer(out, s.qp_status());
  integer(out, s.qp_iterations());
  for (double x : {s.dynamics_us(), s.tank_us(), s.build_us(), s.solve_us(), s.total_us()})
    num(out, x);
  num(out, s.contact_residual());
  num(out, s.plan_time());
  num(out, s.plan_rate());
  integer(out, s.fallback_used());
  integer(out, s.contact_lost());
  integer(out, s.force_task_active());
  num(out, s.force_desired());
  num(out, s.force_measured());
  vec3(out, s.com());
  vec3(out, s.com_reference());
  vec3(out, s.left_sole());
  vec3(out, s.right_sole());
  vec3(out, s.left_sole_reference());
  vec3(out, s.right_sole_reference());
  integer(out, s.base_estimated());
  vec3(out, s.base_position());
  const auto& o = s.base_orientation();
  for (double x : {o.x(), o.y(), o.z(), o.w()}) num(out, x);
  vec3(out, s.base_linear_velocity());
  vec3(out, s.base_angular_velocity());
  num(out, s.estimator_us());
  auto list = [&](const auto& v) {
    std::string joined;
    for (const auto& x : v) {
      if (!joined.empty()) joined += ' ';
      joined.append(x.c_str());
    }
    text(out, joined);
  };
  list(s.active_tasks());
  list(s.active_contacts());
}

std::string csvHeader(const msg::PassivityReport&) {
  return "t,seq,independent_work,independent_budget,independent_margin,independent_violations,"
         "independent_checked,balance,balance_violations,unchecked_time,storage,rate_excess,tank_"
         "energy,tank_in_bounds,"
         "consistency_violations,tank_violations,samples";
}

void appendCsvRow(std::string& out, const msg::PassivityReport& r, const msg::PassivityReport&) {
  appendNumber(out, r.t());
  integer(out, r.seq());
  for (double x : {r.independent_work(), r.independent_budget(), r.independent_margin()})
    num(out, x);
  integer(out, r.independent_violations());
  integer(out, r.independent_checked());
  num(out, r.balance());
  integer(out, r.balance_violations());
  for (double x : {r.unchecked_time(), r.storage(), r.rate_excess(), r.tank_energy()}) num(out, x);
  integer(out, r.tank_in_bounds());
  integer(out, r.consistency_violations());
  integer(out, r.tank_violations());
  integer(out, r.samples());
}

std::string csvHeader(const msg::Event&) {
  return "t,source,kind,text,value";
}

void appendCsvRow(std::string& out, const msg::Event& e, const msg::Event&) {
  appendNumber(out, e.t());
  text(out, e.source().to_string());
  text(out, e.kind().to_string());
  text(out, e.text().to_string());
  num(out, e.value());
}

}  // namespace passid::cli
