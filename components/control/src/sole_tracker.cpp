// SoleTracker: foot contacts resolved once, read every cycle.
#include "passid/control/sole_tracker.hpp"

#include <limits>

#include "passid/dynamics/kinematics.hpp"

namespace passid::control {

SoleTracker::SoleTracker(wbc::Controller& c, const scenario::WalkSettings& w, bool walk) {
  const std::string* contact[2] = {&w.left_contact, &w.right_contact};
  const std::string* task[2] = {&w.left_task, &w.right_task};
  for (int k = 0; k < 2; ++k) {
    const wbc::Contact* sole = c.contact(*contact[k]);
    if (!sole) continue;
    frame_[k] = sole->frame();
    reference_[k] = &sole->motionTask();
    if (walk)
      if (const auto* t = dynamic_cast<const wbc::SE3Task*>(c.task(*task[k]))) reference_[k] = t;
  }
}

void SoleTracker::read(const wbc::Controller& c, std::array<Eigen::Vector3d, 2>& position,
                       std::array<Eigen::Vector3d, 2>& reference) const {
  for (int k = 0; k < 2; ++k) {
    position[k] = reference[k] =
        Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    if (frame_[k] < 0) continue;
    position[k] = dynamics::framePlacement(c.model(), c.data(), frame_[k]).p;
    reference[k] = reference_[k]->referencePlacement().p;
  }
}

}  // namespace passid::control
