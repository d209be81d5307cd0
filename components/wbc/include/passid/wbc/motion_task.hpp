// Motion tasks (eq. 3-5): each turns the state into rows J a = o with error terms for the tank.
#pragma once

#include <Eigen/Core>
#include <string>

#include "passid/dynamics/data.hpp"
#include "passid/dynamics/model.hpp"

namespace passid::wbc {

/// The rows a motion task writes at its offset in the stacked task (all with `dim()` rows):
/// J (rows x nv), drift Jdot v, error e = x - x*, velocity error edot = xdot - xdot*, the
/// reference velocity xdot* and acceleration xddot*. The task law is
/// o = xddot* - Jdot v - Kp e - Kd edot (eq. 4, with e = x - x* as in eq. 12).
struct MotionRows {
  Eigen::Ref<Eigen::MatrixXd> J;
  Eigen::Ref<Eigen::VectorXd> drift, e, e_dot, xd_ref, xdd_ref;
};

/// A motion task: gains and weight, a row mask, and what it measures.
class MotionTask {
 public:
  MotionTask(std::string name, int full_dim);
  virtual ~MotionTask() = default;

  const std::string& name() const { return name_; }
  int fullDim() const { return full_dim_; }
  /// Rows kept by the mask.
  int dim() const { return static_cast<int>(rows_.size()); }

  /// Keep only the rows whose mask entry is non-zero (size fullDim()). Not for the hot path.
  void setMask(const Eigen::VectorXi& mask);
  /// Per-row gains of the full task (size fullDim()) and the scalar weight lambda.
  void setGains(const Eigen::VectorXd& kp, const Eigen::VectorXd& kd);
  void setWeight(double weight) { weight_ = weight; }
  double weight() const { return weight_; }
  const Eigen::VectorXd& kp() const { return kp_; }  ///< masked rows
  const Eigen::VectorXd& kd() const { return kd_; }  ///< masked rows
  const Eigen::VectorXd& kpFull() const { return kp_full_; }
  const Eigen::VectorXd& kdFull() const { return kd_full_; }

  /// The full-row indices kept by the mask, in output order.
  const std::vector<int>& rows() const { return rows_; }
  /// For tasks whose Jacobian rows each select one velocity coordinate (the posture task):
  /// that coordinate for masked row k, or -1 for dense tasks. Lets the controller skip their
  /// rows in dense products.
  virtual int selectedCoordinate(int /*k*/) const { return -1; }

  /// Writes the masked rows. `data` holds computeCycleTerms of the current state.
  virtual void compute(const dynamics::Model& model, const dynamics::Data& data,
                       const Eigen::VectorXd& q, const Eigen::VectorXd& v, MotionRows rows) = 0;

 protected:
  /// Maps full-row index to output row: out(k) = full(rows_[k]).
  const std::vector<int>& rowIndex() const { return rows_; }

 private:
  std::string name_;
  int full_dim_;
  std::vector<int> rows_;
  double weight_ = 1.0;
  Eigen::VectorXd kp_full_, kd_full_, kp_, kd_;
};

}  // namespace passid::wbc
