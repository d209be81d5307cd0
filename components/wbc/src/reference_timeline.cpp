// Quintic reference segments, timeline storage and the per-cycle reference applier.
#include "passid/wbc/reference_timeline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "passid/dynamics/spatial.hpp"

namespace passid::wbc {
namespace {

void checkDim(const std::string& task, int dim) {
  if (dim < 1 || dim > kMaxSegmentDim)
    throw std::invalid_argument("segment of '" + task + "': dim " + std::to_string(dim) +
                                " is not in [1, " + std::to_string(kMaxSegmentDim) + "]");
}

TaskSegment blank(const std::string& task, double t0, double t1, int dim) {
  checkDim(task, dim);
  if (!(t1 >= t0) || !std::isfinite(t0) || !std::isfinite(t1))
    throw std::invalid_argument("segment of '" + task + "': window [" + std::to_string(t0) + ", " +
                                std::to_string(t1) + "] is not a finite interval");
  TaskSegment s;
  s.task = task;
  s.t_start = t0;
  s.t_end = t1;
  s.dim = dim;
  return s;
}

/// SO(3) exponential of a rotation vector.
Eigen::Matrix3d expSO3(const Eigen::Vector3d& r) {
  const double theta = r.norm();
  if (theta < 1e-12) return Eigen::Matrix3d::Identity() + dynamics::skew(r);
  return Eigen::AngleAxisd(theta, r / theta).toRotationMatrix();
}

/// Right Jacobian of SO(3): the body angular velocity of exp(r) is Jr(r) rdot.
Eigen::Matrix3d rightJacobianSO3(const Eigen::Vector3d& r) {
  const double theta = r.norm();
  const Eigen::Matrix3d K = dynamics::skew(r);
  if (theta < 1e-6) return Eigen::Matrix3d::Identity() - 0.5 * K + K * K / 6.0;
  const double t2 = theta * theta;
  return Eigen::Matrix3d::Identity() - (1.0 - std::cos(theta)) / t2 * K +
         (theta - std::sin(theta)) / (t2 * theta) * K * K;
}

}  // namespace

dynamics::SE3 se3Placement(const TaskSegment& seg, const SegmentSample& sample) {
  const auto& x = sample.x;
  dynamics::SE3 placement;
  placement.R = seg.base_rotation.toRotationMatrix() * expSO3(Eigen::Vector3d(x[3], x[4], x[5]));
  placement.p = dynamics::Vector3(x[0], x[1], x[2]);
  return placement;
}

void evaluate(const TaskSegment& seg, double t, SegmentSample& out) {
  const double len = seg.t_end - seg.t_start;
  // left-closed: at a knot between two pieces the next piece's start velocity is used
  const bool inside = t >= seg.t_start && t < seg.t_end;
  const double s = std::clamp(t - seg.t_start, 0.0, len);
  out.dim = seg.dim;
  for (int k = 0; k < seg.dim; ++k) {
    const auto& c = seg.coeffs[k];
    out.x[k] = c[0] + s * (c[1] + s * (c[2] + s * (c[3] + s * (c[4] + s * c[5]))));
    if (inside) {
      out.xd[k] = c[1] + s * (2 * c[2] + s * (3 * c[3] + s * (4 * c[4] + s * 5 * c[5])));
      out.xdd[k] = 2 * c[2] + s * (6 * c[3] + s * (12 * c[4] + s * 20 * c[5]));
    } else {
      out.xd[k] = out.xdd[k] = 0.0;
    }
  }
}

TaskSegment minimumJerk(const std::string& task, double t0, double t1,
                        const Eigen::Ref<const Eigen::VectorXd>& start,
                        const Eigen::Ref<const Eigen::VectorXd>& goal) {
  if (start.size() != goal.size())
    throw std::invalid_argument("minimumJerk '" + task + "': start and goal sizes differ");
  TaskSegment s = blank(task, t0, t1, static_cast<int>(start.size()));
  const double T = t1 - t0;
  for (int k = 0; k < s.dim; ++k) {
    const double d = goal[k] - start[k];
    s.coeffs[k] = {start[k], 0.0, 0.0, 0.0, 0.0, 0.0};
    if (T > 0.0) {
      s.coeffs[k][3] = 10.0 * d / (T * T * T);
      s.coeffs[k][4] = -15.0 * d / (T * T * T * T);
      s.coeffs[k][5] = 6.0 * d / (T * T * T * T * T);
    } else {
      s.coeffs[k][0] = goal[k];
    }
  }
  return s;
}

TaskSegment constant(const std::string& task, double t0,
                     const Eigen::Ref<const Eigen::VectorXd>& value) {
  TaskSegment s = blank(task, t0, t0, static_cast<int>(value.size()));
  for (int k = 0; k < s.dim; ++k) s.coeffs[k] = {value[k], 0.0, 0.0, 0.0, 0.0, 0.0};
  return s;
}

TaskSegment linearRamp(const std::string& task, double t0, double t1,
                       const Eigen::Ref<const Eigen::VectorXd>& start,
                       const Eigen::Ref<const Eigen::VectorXd>& goal) {
  if (start.size() != goal.size())
    throw std::invalid_argument("linearRamp '" + task + "': start and goal sizes differ");
  TaskSegment s = blank(task, t0, t1, static_cast<int>(start.size()));
  const double T = t1 - t0;
  for (int k = 0; k < s.dim; ++k) {
    s.coeffs[k] = {start[k], 0.0, 0.0, 0.0, 0.0, 0.0};
    if (T > 0.0)
      s.coeffs[k][1] = (goal[k] - start[k]) / T;
    else
      s.coeffs[k][0] = goal[k];
  }
  return s;
}

TaskSegment hermiteQuintic(const std::string& task, double t0, double t1,
                           const Eigen::Ref<const Eigen::VectorXd>& x0,
                           const Eigen::Ref<const Eigen::VectorXd>& v0,
                           const Eigen::Ref<const Eigen::VectorXd>& a0,
                           const Eigen::Ref<const Eigen::VectorXd>& x1,
                           const Eigen::Ref<const Eigen::VectorXd>& v1,
                           const Eigen::Ref<const Eigen::VectorXd>& a1) {
  const auto n = x0.size();
  if (v0.size() != n || a0.size() != n || x1.size() != n || v1.size() != n || a1.size() != n)
    throw std::invalid_argument("hermiteQuintic '" + task + "': boundary values differ in size");
  TaskSegment s = blank(task, t0, t1, static_cast<int>(n));
  const double T = t1 - t0;
  if (!(T > 0.0)) throw std::invalid_argument("hermiteQuintic '" + task + "': empty window");
  const double T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
  for (int k = 0; k < s.dim; ++k) {
    const double d = x1[k] - x0[k];
    s.coeffs[k] = {
        x0[k],
        v0[k],
        0.5 * a0[k],
        (20.0 * d - (8.0 * v1[k] + 12.0 * v0[k]) * T - (3.0 * a0[k] - a1[k]) * T2) / (2.0 * T3),
        (-30.0 * d + (14.0 * v1[k] + 16.0 * v0[k]) * T + (3.0 * a0[k] - 2.0 * a1[k]) * T2) /
            (2.0 * T4),
        (12.0 * d - 6.0 * (v1[k] + v0[k]) * T - (a0[k] - a1[k]) * T2) / (2.0 * T5)};
  }
  return s;
}

const char* to_string(TimelineEvent::Kind kind) {
  switch (kind) {
    case TimelineEvent::AddContact:
      return "add_contact";
    case TimelineEvent::RemoveContact:
      return "remove_contact";
    case TimelineEvent::ActivateTask:
      return "activate_task";
    case TimelineEvent::DeactivateTask:
      return "deactivate_task";
    case TimelineEvent::ActivateForceTask:
      return "activate_force_task";
    case TimelineEvent::DeactivateForceTask:
      return "deactivate_force_task";
  }
  return "?";
}

// ---- ReferenceTimeline ----

ReferenceTimeline::ReferenceTimeline(std::size_t segment_capacity, std::size_t event_capacity)
    : segment_capacity_(segment_capacity), event_capacity_(event_capacity) {
  segments_.reserve(segment_capacity);
  events_.reserve(event_capacity);
}

void ReferenceTimeline::add(const TaskSegment& segment) {
  checkDim(segment.task, segment.dim);
  if (segments_.size() >= segment_capacity_)
    throw std::length_error("reference timeline: more than " + std::to_string(segment_capacity_) +
                            " segments");
  // After every segment of the same task that starts no later (a later add wins a tie).
  const auto pos = std::upper_bound(segments_.begin(), segments_.end(), segment,
                                    [](const TaskSegment& a, const TaskSegment& b) {
                                      const int c = a.task.compare(b.task);
                                      return c < 0 || (c == 0 && a.t_start < b.t_start);
                                    });
  segments_.insert(pos, segment);
}

void ReferenceTimeline::add(const TimelineEvent& event) {
  if (events_.size() >= event_capacity_)
    throw std::length_error("reference timeline: more than " + std::to_string(event_capacity_) +
                            " events");
  events_.push_back(event);
}

void ReferenceTimeline::clear() {
  segments_.clear();
  events_.clear();
  ++revision_;
}

const TaskSegment* ReferenceTimeline::find(const std::string& task, double t) const {
  const auto first = std::lower_bound(
      segments_.begin(), segments_.end(), task,
      [](const TaskSegment& a, const std::string& name) { return a.task.compare(name) < 0; });
  if (first == segments_.end() || first->task != task) return nullptr;
  const TaskSegment* best = &*first;
  for (auto it = first; it != segments_.end() && it->task == task && it->t_start <= t; ++it)
    best = &*it;
  return best;
}

bool ReferenceTimeline::evaluate(const std::string& task, double t, SegmentSample& out) const {
  const TaskSegment* seg = find(task, t);
  if (!seg) return false;
  wbc::evaluate(*seg, t, out);
  return true;
}

std::vector<std::string> ReferenceTimeline::taskNames() const {
  std::vector<std::string> names;
  for (const auto& s : segments_)
    if (names.empty() || names.back() != s.task) names.push_back(s.task);
  return names;
}

// ---- ReferenceApplier ----

void ReferenceApplier::bindTask(Controller& controller, const std::string& name) {
  for (const auto& b : bindings_)
    if (b.name == name) return;
  Binding b{name, Kind::Force, nullptr};
  if (ForceTask* f = controller.forceTask(name)) {
    b.kind = Kind::Force;
    b.task = f;
  } else if (MotionTask* m = controller.task(name)) {
    if (auto* se3 = dynamic_cast<SE3Task*>(m)) {
      b.kind = Kind::Se3;
      b.task = se3;
    } else if (auto* com = dynamic_cast<ComTask*>(m)) {
      b.kind = Kind::Com;
      b.task = com;
    } else if (auto* p = dynamic_cast<PostureTask*>(m)) {
      b.kind = Kind::Posture;
      b.task = p;
    } else {
      throw std::invalid_argument("reference timeline: task '" + name +
                                  "' takes no timed references (only se3, com, posture and force "
                                  "tasks do)");
    }
  } else {
    throw std::invalid_argument("reference timeline: the controller has no task named '" + name +
                                "'");
  }
  bindings_.push_back(std::move(b));
}

void ReferenceApplier::checkEvent(Controller& controller, const TimelineEvent& e) const {
  bool ok = false;
  switch (e.kind) {
    case TimelineEvent::AddContact:
    case TimelineEvent::RemoveContact:
      ok = controller.contact(e.name) != nullptr;
      break;
    case TimelineEvent::ActivateTask:
    case TimelineEvent::DeactivateTask:
      ok = controller.task(e.name) != nullptr;
      break;
    case TimelineEvent::ActivateForceTask:
    case TimelineEvent::DeactivateForceTask:
      ok = controller.forceTask(e.name) != nullptr;
      break;
  }
  if (!ok)
    throw std::invalid_argument(std::string("reference timeline: event ") + to_string(e.kind) +
                                " at t = " + std::to_string(e.t) + " names '" + e.name +
                                "', which the controller does not have");
  if (e.kind == TimelineEvent::RemoveContact && !(e.duration >= 0.0))
    throw std::invalid_argument("reference timeline: remove_contact '" + e.name +
                                "' needs a duration >= 0");
}

void ReferenceApplier::configure(Controller& controller, const ReferenceTimeline& timeline) {
  bindings_.clear();
  const int nj = controller.model().nj;
  nj_ = nj;
  for (const std::string& name : timeline.taskNames()) bindTask(controller, name);
  for (const auto& s : timeline.segments()) {
    int want = 0;
    for (const auto& b : bindings_)
      if (b.name == s.task)
        want = b.kind == Kind::Se3 ? 6 : b.kind == Kind::Com ? 3 : b.kind == Kind::Force ? 6 : nj;
    if (s.dim != want)
      throw std::invalid_argument(
          "reference timeline: segment of '" + s.task + "' at t = " + std::to_string(s.t_start) +
          " has dim " + std::to_string(s.dim) + ", the task needs " + std::to_string(want));
  }
  for (const auto& e : timeline.events()) checkEvent(controller, e);
  fired_.assign(timeline.events().capacity(), 0);
  revision_ = timeline.revision();
  fired_count_ = 0;
  qj_ = vj_ = aj_ = Eigen::VectorXd::Zero(nj);
}

void ReferenceApplier::reset() {
  std::fill(fired_.begin(), fired_.end(), 0);
  fired_count_ = 0;
}

void ReferenceApplier::apply(Controller& controller, const ReferenceTimeline& timeline, double t,
                             const Eigen::VectorXd& q, const Pace& pace) {
  const double real_t = std::isnan(pace.real_t) ? t : pace.real_t;
  if (timeline.revision() != revision_) {
    reset();
    revision_ = timeline.revision();
  }
  const auto& events = timeline.events();
  for (std::size_t i = 0; i < events.size() && i < fired_.size(); ++i) {
    const TimelineEvent& e = events[i];
    if (fired_[i] || e.t > t) continue;
    fired_[i] = 1;
    ++fired_count_;
    switch (e.kind) {
      case TimelineEvent::AddContact:
        controller.activateContact(e.name, q);
        break;
      case TimelineEvent::RemoveContact:
        controller.releaseContact(e.name, real_t, e.duration);
        break;
      case TimelineEvent::ActivateTask:
        controller.setTaskActive(e.name, true);
        break;
      case TimelineEvent::DeactivateTask:
        controller.setTaskActive(e.name, false);
        break;
      case TimelineEvent::ActivateForceTask:
        controller.setForceTaskActive(e.name, true);
        break;
      case TimelineEvent::DeactivateForceTask:
        controller.setForceTaskActive(e.name, false);
        break;
    }
  }
  // A release's ramp runs in the plan's time: at the plan's rate while its window lasts.
  for (std::size_t i = 0; i < events.size() && i < fired_.size(); ++i) {
    const TimelineEvent& e = events[i];
    if (!fired_[i] || e.kind != TimelineEvent::RemoveContact || t > e.t + e.duration) continue;
    if (Contact* c = controller.contact(e.name); c && c->state() == Contact::State::Releasing)
      c->setReleaseRate(pace.rate);
  }
  for (const Binding& b : bindings_) {
    const TaskSegment* seg = timeline.find(b.name, t);
    if (!seg) continue;
    wbc::evaluate(*seg, t, sample_);
    if (pace.rate != 1.0)  // the plan's time runs at `rate` (Pace)
      for (int i = 0; i < sample_.dim; ++i) {
        sample_.xd[static_cast<std::size_t>(i)] *= pace.rate;
        sample_.xdd[static_cast<std::size_t>(i)] *= pace.rate * pace.rate;
      }
    const auto& x = sample_.x;
    const auto& xd = sample_.xd;
    const auto& xdd = sample_.xdd;
    switch (b.kind) {
      case Kind::Com:
        static_cast<ComTask*>(b.task)->setReference(dynamics::Vector3(x[0], x[1], x[2]),
                                                    dynamics::Vector3(xd[0], xd[1], xd[2]),
                                                    dynamics::Vector3(xdd[0], xdd[1], xdd[2]));
        break;
      case Kind::Se3: {
        // R = B exp(r): world angular velocity R Jr(r) rdot (exact); the acceleration drops
        // the Jr_dot rdot term (second order in rdot), R Jr(r) rddot.
        const Eigen::Vector3d r(x[3], x[4], x[5]), rd(xd[3], xd[4], xd[5]),
            rdd(xdd[3], xdd[4], xdd[5]);
        const dynamics::SE3 placement = se3Placement(*seg, sample_);
        const Eigen::Matrix3d RJ = placement.R * rightJacobianSO3(r);
        dynamics::Vector6 vel, acc;
        vel << xd[0], xd[1], xd[2], RJ * rd;
        acc << xdd[0], xdd[1], xdd[2], RJ * rdd;
        static_cast<SE3Task*>(b.task)->setReference(placement, vel, acc);
        break;
      }
      case Kind::Posture:
        for (int k = 0; k < nj_; ++k) {
          qj_[k] = x[k];
          vj_[k] = xd[k];
          aj_[k] = xdd[k];
        }
        static_cast<PostureTask*>(b.task)->setReference(qj_, vj_, aj_);
        break;
      case Kind::Force: {
        dynamics::Vector6 w;
        w << x[0], x[1], x[2], x[3], x[4], x[5];
        static_cast<ForceTask*>(b.task)->setReference(w);
        break;
      }
    }
  }
}

}  // namespace passid::wbc
