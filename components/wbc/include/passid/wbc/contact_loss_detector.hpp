// Detects that an active force contact was lost, from the measured normal force and the motion
// of the contact point along the normal.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <string>

namespace passid::wbc {

/// Thresholds of the detector (see components/wbc/README.md, "Contact-loss detection").
struct ContactLossParameters {
  /// Armed only while the desired normal force is at least this [N].
  double min_desired_force = 5.0;
  /// Lost when the measured normal force stays below max(force_floor, force_fraction * desired)
  double force_fraction = 0.3;
  double force_floor = 2.0;  ///< [N]
  double debounce = 0.05;    ///< [s] ... continuously for this long,
  /// or when the contact point moved this far [m] along -normal (through the surface) from
  /// where it was when the detector armed (0 disables).
  double max_normal_travel = 0.03;
  /// A hole in the stream of updates longer than this [s] (the controller did not run: stopped,
  /// starved; the plant went on, in real time under the sim's damping fallback) is a gap ...
  double stream_gap = 0.02;
  /// ... after which the force criterion waits this long [s] before it counts low force again
  /// (the contact rings after the plant was left to itself); the travel criterion does not wait.
  double gap_settle = 0.5;

  /// Why the parameters are unusable ("" when fine); names the field and the value.
  std::string validate() const;
};

/// Latched contact-loss flag of one contact. Feed it every control cycle.
class ContactLossDetector {
 public:
  explicit ContactLossDetector(const ContactLossParameters& p = {});

  const ContactLossParameters& parameters() const { return p_; }

  /// One cycle: t [s]; force-task active or not; desired and measured normal force [N] in the
  /// contact frame (environment on robot, + = pushing); contact point in the world and the
  /// contact normal in the world (unit, pointing into the robot). Returns lost().
  bool update(double t, bool force_task_active, double desired_normal, double measured_normal,
              const Eigen::Vector3d& contact_point, const Eigen::Vector3d& normal);

  bool armed() const { return armed_; }
  bool lost() const { return lost_; }
  double lostTime() const { return lost_time_; }
  /// Why it fired: "force" or "travel" ("" before).
  const char* reason() const { return reason_; }
  /// Forget the loss and disarm (a new contact).
  void reset();
  /// Gaps in the stream of updates seen so far (stream_gap), and whether the force criterion
  /// is waiting after one (gap_settle).
  long gaps() const { return gaps_; }
  /// Whether an update at t would follow a gap (more than stream_gap after the last update).
  bool isGap(double t) const { return !std::isnan(last_t_) && t - last_t_ > p_.stream_gap; }
  double lastGap() const { return last_gap_; }  ///< [s] the last gap's length
  bool settling() const { return settling_; }

 private:
  ContactLossParameters p_;
  bool armed_ = false, lost_ = false, below_ = false;
  double below_since_ = 0.0, lost_time_ = 0.0;
  // the last update's time (NaN before the first), the end of the wait after a gap
  double last_t_ = std::numeric_limits<double>::quiet_NaN();
  double settle_until_ = -std::numeric_limits<double>::infinity();
  bool settling_ = false;
  long gaps_ = 0;
  double last_gap_ = 0.0;
  Eigen::Vector3d anchor_ = Eigen::Vector3d::Zero();
  const char* reason_ = "";
};

}  // namespace passid::wbc
