// Contact-loss detection: debounced low normal force, or travel through the contact surface.
#include "passid/wbc/contact_loss_detector.hpp"

#include <algorithm>
#include <cmath>

namespace passid::wbc {

std::string ContactLossParameters::validate() const {
  auto bad = [](const char* field, double x, const char* what) {
    return std::string(field) + ": value " + std::to_string(x) + " " + what;
  };
  if (!std::isfinite(min_desired_force) || min_desired_force <= 0.0)
    return bad("min_desired_force", min_desired_force, "must be > 0");
  if (!std::isfinite(force_fraction) || force_fraction < 0.0 || force_fraction >= 1.0)
    return bad("force_fraction", force_fraction, "must be in [0, 1)");
  if (!std::isfinite(force_floor) || force_floor < 0.0)
    return bad("force_floor", force_floor, "must be >= 0");
  if (!std::isfinite(debounce) || debounce < 0.0) return bad("debounce", debounce, "must be >= 0");
  if (!std::isfinite(max_normal_travel) || max_normal_travel < 0.0)
    return bad("max_normal_travel", max_normal_travel, "must be >= 0");
  if (!std::isfinite(stream_gap) || stream_gap <= 0.0)
    return bad("stream_gap", stream_gap, "must be > 0");
  if (!std::isfinite(gap_settle) || gap_settle < 0.0)
    return bad("gap_settle", gap_settle, "must be >= 0");
  return "";
}

ContactLossDetector::ContactLossDetector(const ContactLossParameters& p) : p_(p) {}

void ContactLossDetector::reset() {
  armed_ = lost_ = below_ = settling_ = false;
  lost_time_ = below_since_ = 0.0;
  settle_until_ = -std::numeric_limits<double>::infinity();
  reason_ = "";
}

bool ContactLossDetector::update(double t, bool force_task_active, double desired_normal,
                                 double measured_normal, const Eigen::Vector3d& contact_point,
                                 const Eigen::Vector3d& normal) {
  // A gap in the stream: no sample of the force in between, and the plant was not under this
  // controller meanwhile. The low-force count restarts, and low force counts again only
  // gap_settle after the gap (the contact rings after it); the travel test goes on.
  if (isGap(t)) {
    ++gaps_;
    last_gap_ = t - last_t_;
    below_ = false;
    settle_until_ = t + p_.gap_settle;
  }
  last_t_ = t;
  settling_ = t < settle_until_ - 1e-9;
  if (lost_) return true;
  const bool should_arm = force_task_active && desired_normal >= p_.min_desired_force;
  if (!should_arm) {
    armed_ = below_ = false;
    return false;
  }
  if (!armed_) {
    armed_ = true;
    anchor_ = contact_point;
    below_ = false;
  }
  const double threshold = std::max(p_.force_floor, p_.force_fraction * desired_normal);
  if (measured_normal < threshold && !settling_) {
    if (!below_) {
      below_ = true;
      below_since_ = t;
    }
    if (t - below_since_ >= p_.debounce - 1e-9) {
      lost_ = true;
      lost_time_ = t;
      reason_ = "force";
    }
  } else {
    below_ = false;
  }
  // The normal points into the robot: moving through the surface is motion along -normal.
  if (!lost_ && p_.max_normal_travel > 0.0 &&
      -(contact_point - anchor_).dot(normal) > p_.max_normal_travel) {
    lost_ = true;
    lost_time_ = t;
    reason_ = "travel";
  }
  return lost_;
}

}  // namespace passid::wbc
