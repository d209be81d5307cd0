// planner.timeline -> ReferenceTimeline: hand/posture min-jerk moves, force ramps, events.
#include "passid/planning/scripted_timeline.hpp"

#include <algorithm>
#include <cmath>

#include "passid/dynamics/configuration.hpp"
#include "passid/dynamics/data.hpp"
#include "passid/dynamics/kinematics.hpp"
#include "passid/planning/walk_posture.hpp"
#include "passid/planning/walk_timeline.hpp"

namespace passid::planning {
namespace {

/// One phase of planner.timeline ({at: t, do: ..., ...}); errors name it (planner.timeline[i]).
class Phase {
 public:
  explicit Phase(config::Node node) : node_(std::move(node)) {
    // the keys of every kind of phase (README.md of planning lists which kind reads which)
    node_.onlyKeys({"at", "do", "duration", "name", "to", "orientation", "above_target", "position",
                    "joints"});
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    if (key.empty()) node_.fail(what);
    node_.fail(key, what);
  }
  bool has(const std::string& key) const { return node_[key].defined(); }
  double number(const std::string& key) const { return node_[key].number(); }
  std::string text(const std::string& key) const {
    const config::Node n = node_[key];
    if (!n.isScalar()) fail(key, "missing or not a word");
    return n.text();
  }
  Eigen::VectorXd vector(const std::string& key, int size) const {
    const config::Node n = node_[key];
    if (!n.isList() || static_cast<int>(n.size()) != size)
      fail(key, "needs a list of " + std::to_string(size) + " numbers");
    Eigen::VectorXd v(size);
    for (int i = 0; i < size; ++i) v[i] = n[static_cast<std::size_t>(i)].number();
    return v;
  }
  const config::Node& node() const { return node_; }

 private:
  config::Node node_;
};

}  // namespace

Eigen::VectorXd solveFrameIk(const dynamics::Model& model, const Eigen::VectorXd& q_start,
                             int frame, const dynamics::SE3& goal, const std::vector<int>& joints,
                             double* residual) {
  dynamics::Data data(model);
  Eigen::VectorXd q = q_start;
  dynamics::Matrix6X J6(6, model.nv);
  const int n = static_cast<int>(joints.size());
  Eigen::MatrixXd Js(6, n);
  Eigen::Matrix<double, 6, 1> err;
  const double damping = 1e-2;
  for (int it = 0; it < 500; ++it) {
    dynamics::forwardKinematics(model, data, q);
    const dynamics::SE3 X = dynamics::framePlacement(model, data, frame);
    err << goal.p - X.p, dynamics::log3(goal.R * X.R.transpose());  // world axes
    if (err.norm() < 1e-9) break;
    dynamics::computeJointJacobians(model, data);
    dynamics::frameJacobian(model, data, frame, dynamics::ReferenceFrame::LocalWorldAligned, J6);
    for (int k = 0; k < n; ++k) Js.col(k) = J6.col(6 + joints[k]);
    const Eigen::Matrix<double, 6, 6> A =
        Js * Js.transpose() + damping * damping * Eigen::Matrix<double, 6, 6>::Identity();
    Eigen::VectorXd dq = Js.transpose() * A.ldlt().solve(err);
    const double biggest = dq.cwiseAbs().maxCoeff();
    if (biggest > 0.1) dq *= 0.1 / biggest;  // small steps: stay on the branch of q_start
    for (int k = 0; k < n; ++k) {
      const int j = joints[k];
      q[7 + j] = std::clamp(q[7 + j] + dq[k], model.lower_position[j], model.upper_position[j]);
    }
  }
  if (residual) *residual = err.norm();
  return q;
}

Eigen::Matrix3d aligned(const Eigen::Matrix3d& R, const Eigen::Vector3d& axis) {
  const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(R.col(2), axis);
  return turn.toRotationMatrix() * R;
}

ScriptInfo buildScriptedTimeline(const scenario::Scenario& s, const dynamics::Model& model,
                                 const Eigen::VectorXd& q0, wbc::ReferenceTimeline& timeline) {
  timeline.clear();
  ScriptInfo info;
  if (s.walk) {
    info.walk = true;
    info.posture_task = s.script.posture_task;
    info.walk_settings = *s.walk;
    info.walk_plan =
        planScenarioWalk(s, info.walk_settings, model, q0, scenarioSupport(s, info.walk_settings));
    appendWalkTimeline(info.walk_settings, info.walk_plan, timeline);
    if (info.walk_settings.posture_follows_plan) {
      try {
        appendWalkPosture(info.walk_settings, info.walk_plan, model, q0,
                          soleFrames(s, info.walk_settings, model), info.posture_task, timeline);
      } catch (const std::invalid_argument& e) {
        throw scenario::ScenarioError(s.file + ": planner.walk." + e.what());
      }
    }
    return info;
  }
  info.tool_frame = s.script.tool_frame;
  info.hand_task = s.script.hand_task;
  info.contact = s.script.contact;
  info.force_task = s.script.force_task;
  info.target_body = s.script.target_body;
  info.posture_task = s.script.posture_task;
  const auto frame = model.frameId(info.tool_frame);
  if (!frame)
    throw scenario::ScenarioError(s.file + ": planner.tool_frame: no frame named '" +
                                  info.tool_frame + "'");
  const scenario::ScenarioBody& target = s.body(info.target_body);
  // Arm joints whose posture references follow each hand move (inverse kinematics at q0's base).
  std::vector<int> ik_joints;
  if (const config::Node ik = s.planner["ik_joints"]; ik.defined()) {
    if (!ik.isList()) ik.fail("not a list");
    for (const config::Node& j : ik.items()) {
      const auto id = model.jointId(j.text());
      if (!id) ik.fail("no joint named '" + j.text() + "'");
      ik_joints.push_back(*id);
    }
  } else {
    throw scenario::ScenarioError(s.file + ": planner.ik_joints: missing (a list, may be empty)");
  }
  Eigen::VectorXd q_ik = q0;

  dynamics::Data data(model);
  dynamics::forwardKinematics(model, data, q0);
  dynamics::SE3 hand = dynamics::framePlacement(model, data, *frame);  // current hand goal
  Eigen::VectorXd posture = q0.tail(model.nj);
  double force = 0.0, last_force_change = 0.0;
  bool force_started = false;
  auto closePlateau = [&](double t_end) {
    if (force_started && force != 0.0 && t_end > last_force_change)
      info.plateaus.push_back({last_force_change, t_end, force});
  };

  const config::Node phases = s.planner["timeline"];
  if (!phases.isList()) phases.fail("missing or not a list");
  // Phases run in time order (stable: equal times keep the file's order); each move starts
  // from the previous one's goal.
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t i = 0; i < phases.size(); ++i)
    order.emplace_back(Phase(phases[i]).number("at"), i);
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [at, i] : order) {
    const Phase ph(phases[i]);
    const std::string what = ph.text("do");
    auto event = [&](wbc::TimelineEvent::Kind kind, const std::string& name, double duration) {
      timeline.add(wbc::TimelineEvent{at, kind, name, duration});
    };
    if (what == "hand_move") {
      const double duration = ph.number("duration");
      if (!(duration > 0.0)) ph.fail("duration", "must be > 0");
      dynamics::SE3 goal = hand;
      if (ph.has("above_target")) {
        goal.p = target.topCentre() + ph.number("above_target") * target.topNormal();
      } else {
        goal.p = ph.vector("position", 3);
      }
      const std::string orient = ph.text("orientation");
      if (orient == "target_normal")
        goal.R = aligned(hand.R, target.topNormal());
      else if (orient == "vertical")
        goal.R = aligned(hand.R, Eigen::Vector3d::UnitZ());
      else if (orient != "keep")
        ph.fail("orientation", "'" + orient + "' is not target_normal, vertical or keep");
      // R(t) = R_goal exp(r(t)), r from log(R_goal^T R_start) to 0.
      Eigen::VectorXd a(6), b(6);
      a << hand.p, dynamics::log3(goal.R.transpose() * hand.R);
      b << goal.p, Eigen::Vector3d::Zero();
      wbc::TaskSegment seg = wbc::minimumJerk(info.hand_task, at, at + duration, a, b);
      seg.base_rotation = Eigen::Quaterniond(goal.R);
      timeline.add(seg);
      hand = goal;
      if (!ik_joints.empty()) {
        double residual = 0.0;
        q_ik = solveFrameIk(model, q_ik, *frame, goal, ik_joints, &residual);
        if (residual > 1e-3) {
          std::string at_limit;
          for (int j : ik_joints)
            if (q_ik[7 + j] <= model.lower_position[j] + 1e-6 ||
                q_ik[7 + j] >= model.upper_position[j] - 1e-6)
              at_limit += " " + model.joint_names[j];
          ph.fail("", "the hand goal is out of reach of planner.ik_joints (residual " +
                          std::to_string(residual) + (at_limit.empty() ? "" : "; at a limit:") +
                          at_limit + ")");
        }
        Eigen::VectorXd goal_posture = posture;
        for (int j : ik_joints) goal_posture[j] = q_ik[7 + j];
        timeline.add(wbc::minimumJerk(info.posture_task, at, at + duration, posture, goal_posture));
        posture = goal_posture;
      }
    } else if (what == "posture_move") {
      const double duration = ph.number("duration");
      if (!(duration > 0.0)) ph.fail("duration", "must be > 0");
      const config::Node joints = ph.node()["joints"];
      if (!joints.isMap()) ph.fail("joints", "needs a map joint name -> position");
      Eigen::VectorXd goal = posture;
      for (const std::string& j : joints.keys()) {
        const auto id = model.jointId(j);
        if (!id) ph.fail("joints." + j, "no joint named '" + j + "'");
        goal[*id] = joints[j].number();
      }
      timeline.add(wbc::minimumJerk(info.posture_task, at, at + duration, posture, goal));
      posture = goal;
    } else if (what == "force_ramp") {
      const double duration = ph.number("duration");
      if (!(duration >= 0.0)) ph.fail("duration", "must be >= 0");
      const double to = ph.number("to");
      closePlateau(at);
      Eigen::VectorXd a = Eigen::VectorXd::Zero(6), b = Eigen::VectorXd::Zero(6);
      a[2] = force;
      b[2] = to;
      timeline.add(wbc::linearRamp(info.force_task, at, at + duration, a, b));
      force = to;
      force_started = true;
      last_force_change = at + duration;
    } else if (what == "add_contact") {
      const std::string name = ph.text("name");
      event(wbc::TimelineEvent::AddContact, name, 0.0);
      if (name == info.contact && info.contact_time < 0.0) info.contact_time = at;
    } else if (what == "remove_contact") {
      event(wbc::TimelineEvent::RemoveContact, ph.text("name"), ph.number("duration"));
    } else if (what == "activate_task") {
      event(wbc::TimelineEvent::ActivateTask, ph.text("name"), 0.0);
    } else if (what == "deactivate_task") {
      event(wbc::TimelineEvent::DeactivateTask, ph.text("name"), 0.0);
    } else if (what == "activate_force_task") {
      event(wbc::TimelineEvent::ActivateForceTask, ph.text("name"), 0.0);
      // The force reference starts at 0 N when it is switched on.
      if (ph.text("name") == info.force_task && !force_started)
        timeline.add(wbc::constant(info.force_task, at, Eigen::VectorXd::Zero(6)));
    } else if (what == "deactivate_force_task") {
      event(wbc::TimelineEvent::DeactivateForceTask, ph.text("name"), 0.0);
    } else {
      ph.fail("do", "'" + what +
                        "' is not hand_move, posture_move, force_ramp, add_contact, "
                        "remove_contact, activate_task, deactivate_task, activate_force_task or "
                        "deactivate_force_task");
    }
  }
  closePlateau(s.duration);
  return info;
}

}  // namespace passid::planning
