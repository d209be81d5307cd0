// appendWalkPosture: the configuration of every knot of the walk by Newton's method on CoM + soles.
#include "passid/planning/walk_posture.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "passid/dynamics/centroidal.hpp"
#include "passid/dynamics/configuration.hpp"
#include "passid/dynamics/data.hpp"
#include "passid/dynamics/kinematics.hpp"

namespace passid::planning {
namespace {

constexpr int kRows = 15;  // CoM (3) + two soles (6 + 6)

/// The references the IK reaches at one time: CoM and the two sole placements.
struct Targets {
  Eigen::Vector3d com;
  dynamics::SE3 sole[2];
};

dynamics::SE3 soleReference(const wbc::ReferenceTimeline& timeline, const std::string& task,
                            double t) {
  wbc::SegmentSample s;
  const wbc::TaskSegment* seg = timeline.find(task, t);
  if (!seg) throw std::invalid_argument("posture: the timeline has no reference of '" + task + "'");
  wbc::evaluate(*seg, t, s);
  return wbc::se3Placement(*seg, s);
}

/// Newton's method from q (updated in place) on the base position and `joints` (velocity
/// indices); returns the final residual norm.
class WalkIk {
 public:
  WalkIk(const dynamics::Model& model, const SoleFrames& frames)
      : model_(model), data_(model), frames_{frames.left, frames.right} {
    // the legs: every joint on the path from the base to either sole
    for (int f : frames_)
      for (int body : model.support[model.frames[f].body])
        if (body > 0 && std::find(cols_.begin(), cols_.end(), model.idx_v(body)) == cols_.end())
          cols_.push_back(model.idx_v(body));
    std::sort(cols_.begin(), cols_.end());
    cols_.insert(cols_.begin(), {0, 1, 2});  // base linear velocity (base frame)
    if (static_cast<int>(cols_.size()) != kRows)
      throw std::invalid_argument("posture: the soles' legs have " +
                                  std::to_string(cols_.size() - 3) +
                                  " joints; whole-body IK of the walk needs 6 per leg");
  }

  /// "" or the first leg joint of q beyond its limits, with its value and limits.
  std::string beyondLimits(const Eigen::VectorXd& q) const {
    for (std::size_t c = 3; c < cols_.size(); ++c) {
      const int j = cols_[c] - 6;
      const double x = q[7 + j], lo = model_.lower_position[j], hi = model_.upper_position[j];
      if (x < lo - 1e-9 || x > hi + 1e-9) {
        std::ostringstream m;
        m << model_.joint_names[j] << " at " << x << " rad, beyond its limits [" << lo << ", " << hi
          << "]";
        return m.str();
      }
    }
    return {};
  }

  double solve(const Targets& target, Eigen::VectorXd& q) {
    Eigen::VectorXd zero = Eigen::VectorXd::Zero(model_.nv), step(model_.nv), next(model_.nq);
    dynamics::Matrix6X J6(6, model_.nv);
    Eigen::Matrix<double, kRows, kRows> A;
    Eigen::Matrix<double, kRows, 1> err;
    double residual = 0.0;
    for (int it = 0; it < 50; ++it) {
      dynamics::computeCentroidal(model_, data_, q, zero);
      dynamics::computeJointJacobians(model_, data_);
      err.head<3>() = target.com - data_.com;
      for (int c = 0; c < kRows; ++c) A.block<3, 1>(0, c) = data_.Jcom.col(cols_[c]);
      for (int side = 0; side < 2; ++side) {
        const dynamics::SE3 X = dynamics::framePlacement(model_, data_, frames_[side]);
        err.segment<3>(3 + 6 * side) = target.sole[side].p - X.p;
        err.segment<3>(6 + 6 * side) = dynamics::log3(target.sole[side].R * X.R.transpose());
        dynamics::frameJacobian(model_, data_, frames_[side],
                                dynamics::ReferenceFrame::LocalWorldAligned, J6);
        for (int c = 0; c < kRows; ++c) A.block<6, 1>(3 + 6 * side, c) = J6.col(cols_[c]);
      }
      residual = err.norm();
      if (residual < 1e-11) break;
      Eigen::Matrix<double, kRows, 1> dx = A.partialPivLu().solve(err);
      const double biggest = dx.cwiseAbs().maxCoeff();
      if (!(biggest <= 0.2)) dx *= 0.2 / biggest;  // stay on the branch of the start
      step.setZero();
      for (int c = 0; c < kRows; ++c) step[cols_[c]] = dx[c];
      dynamics::integrate(model_, q, step, 1.0, next);
      q = next;
    }
    return residual;
  }

 private:
  const dynamics::Model& model_;
  dynamics::Data data_;
  int frames_[2];
  std::vector<int> cols_;
};

}  // namespace

void appendWalkPosture(const WalkSettings& w, const WalkPlan& plan, const dynamics::Model& model,
                       const Eigen::VectorXd& q0, const SoleFrames& frames,
                       const std::string& posture_task, wbc::ReferenceTimeline& timeline) {
  WalkIk ik(model, frames);
  const std::string* task[2] = {&w.left_task, &w.right_task};
  auto targets = [&](std::size_t k) {  // the references at sample k of the plan (k dt)
    Targets x;
    const std::size_t i = std::min(k, plan.com.size() - 1);
    x.com = plan.com[i];
    for (int side = 0; side < 2; ++side)
      x.sole[side] = soleReference(timeline, *task[side], static_cast<double>(k) * plan.dt);
    return x;
  };
  const auto [every, last] = comKnots(w, plan);  // the CoM's knots, the same span
  const int nj = model.nj;
  Eigen::VectorXd q = q0, qm(model.nq), qp(model.nq);
  Eigen::VectorXd x_prev(nj), v_prev(nj), a_prev(nj), x(nj), v(nj), a(nj);
  const double h = plan.dt;
  std::size_t k_prev = 0;
  for (std::size_t k = 0;; k += every) {
    const std::size_t kk = std::min(k, last);
    auto check = [&](double residual, std::size_t sample) {
      if (residual > 1e-6) {
        std::ostringstream m;
        m << "posture: the legs do not reach the plan at t = " << static_cast<double>(sample) * h
          << " s (CoM and soles residual " << residual << ")";
        throw std::invalid_argument(m.str());
      }
    };
    check(ik.solve(targets(kk), q), kk);
    if (const std::string why = ik.beyondLimits(q); !why.empty()) {
      std::ostringstream m;
      m << "posture: the plan at t = " << static_cast<double>(kk) * h << " s needs " << why;
      throw std::invalid_argument(m.str());
    }
    x = q.tail(nj);
    if (kk > 0 && kk < last) {
      qm = q;
      qp = q;
      check(ik.solve(targets(kk - 1), qm), kk - 1);
      check(ik.solve(targets(kk + 1), qp), kk + 1);
      v = (qp.tail(nj) - qm.tail(nj)) / (2.0 * h);
      a = (qp.tail(nj) - 2.0 * q.tail(nj) + qm.tail(nj)) / (h * h);
    } else {  // the plan starts at rest and ends at rest (a piece after t_end)
      v.setZero();
      a.setZero();
    }
    if (kk > 0)
      timeline.add(wbc::hermiteQuintic(posture_task, static_cast<double>(k_prev) * h,
                                       static_cast<double>(kk) * h, x_prev, v_prev, a_prev, x, v,
                                       a));
    k_prev = kk;
    x_prev = x;
    v_prev = v;
    a_prev = a;
    if (kk == last) break;
  }
}

}  // namespace passid::planning
