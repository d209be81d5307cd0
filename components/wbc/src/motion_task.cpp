// Masks, gains and weights shared by every motion task.
#include "passid/wbc/motion_task.hpp"

#include <stdexcept>

namespace passid::wbc {

MotionTask::MotionTask(std::string name, int full_dim)
    : name_(std::move(name)),
      full_dim_(full_dim),
      kp_full_(Eigen::VectorXd::Zero(full_dim)),
      kd_full_(Eigen::VectorXd::Zero(full_dim)) {
  for (int i = 0; i < full_dim; ++i) rows_.push_back(i);
  kp_ = kp_full_;
  kd_ = kd_full_;
}

void MotionTask::setMask(const Eigen::VectorXi& mask) {
  if (mask.size() != full_dim_)
    throw std::invalid_argument("task '" + name_ + "': mask has " + std::to_string(mask.size()) +
                                " entries, expected " + std::to_string(full_dim_));
  rows_.clear();
  for (int i = 0; i < full_dim_; ++i)
    if (mask[i] != 0) rows_.push_back(i);
  setGains(kp_full_, kd_full_);
}

void MotionTask::setGains(const Eigen::VectorXd& kp, const Eigen::VectorXd& kd) {
  if (kp.size() != full_dim_ || kd.size() != full_dim_)
    throw std::invalid_argument("task '" + name_ + "': gains need " + std::to_string(full_dim_) +
                                " entries");
  if (!kp.allFinite() || !kd.allFinite() || (kp.array() < 0).any() || (kd.array() < 0).any())
    throw std::invalid_argument("task '" + name_ + "': gains must be finite and non-negative");
  kp_full_ = kp;
  kd_full_ = kd;
  kp_.resize(dim());
  kd_.resize(dim());
  for (int k = 0; k < dim(); ++k) {
    kp_[k] = kp[rows_[k]];
    kd_[k] = kd[rows_[k]];
  }
}

}  // namespace passid::wbc
