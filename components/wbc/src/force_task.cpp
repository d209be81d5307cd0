// PI+ force law with a clamped integral (eq. 6).
#include "passid/wbc/force_task.hpp"

#include <stdexcept>

namespace passid::wbc {

ForceTask::ForceTask(std::string name, int contact_index)
    : name_(std::move(name)), contact_(contact_index) {}

void ForceTask::setGains(const dynamics::Vector6& p, const dynamics::Vector6& i) {
  if (!p.allFinite() || !i.allFinite() || (p.array() < 0).any() || (i.array() < 0).any())
    throw std::invalid_argument("force task '" + name_ + "': gains must be finite and >= 0");
  p_ = p;
  i_ = i;
}

dynamics::Vector6 ForceTask::update(double dt) {
  const dynamics::Vector6 e = ref_ - meas_;
  integral_ += e * dt;
  for (int k = 0; k < 6; ++k) {
    if (i_[k] > 0.0) {
      const double limit = windup_ / i_[k];
      integral_[k] = std::clamp(integral_[k], -limit, limit);
    } else {
      integral_[k] = 0.0;
    }
  }
  return ref_ + p_.cwiseProduct(e) + i_.cwiseProduct(integral_);
}

}  // namespace passid::wbc
