// Timed task references (quintic segments) and contact/task events, applied to a Controller.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "passid/wbc/controller.hpp"

namespace passid::wbc {

/// Largest number of components of a segment (the posture task's 32 joints).
inline constexpr int kMaxSegmentDim = 32;

/// One task's reference over [t_start, t_end]: per component k < dim a quintic
/// x_k(s) = c0 + c1 s + ... + c5 s^5 in s = t - t_start, s clamped to [0, t_end - t_start]
/// (outside the window, [t_start, t_end), the end value is held with zero derivatives). What the
/// components mean depends on the task: CoM: world position (3); SE(3): world position of the frame
/// (0-2) and a rotation vector r (3-5) with R(t) = base_rotation * exp(r(t)); posture: joint
/// positions in model order (nj); force task: the desired contact wrench in the contact frame (6).
struct TaskSegment {
  std::string task;
  double t_start = 0.0, t_end = 0.0;
  int dim = 0;
  std::array<std::array<double, 6>, kMaxSegmentDim> coeffs{};
  Eigen::Quaterniond base_rotation = Eigen::Quaterniond::Identity();
};

/// Position, velocity and acceleration of every component at one time.
struct SegmentSample {
  int dim = 0;
  std::array<double, kMaxSegmentDim> x{}, xd{}, xdd{};
};

/// Evaluates a segment at time t (clamped window, see TaskSegment).
void evaluate(const TaskSegment& seg, double t, SegmentSample& out);
/// The world placement an SE(3) task's sample stands for: p = x[0..2], R = base_rotation exp(r),
/// r = x[3..5].
dynamics::SE3 se3Placement(const TaskSegment& seg, const SegmentSample& sample);

/// Minimum-jerk quintic from `start` to `goal` over [t0, t1] (zero velocity and acceleration at
/// both ends): x = x0 + (x1 - x0)(10 u^3 - 15 u^4 + 6 u^5), u = s / (t1 - t0).
TaskSegment minimumJerk(const std::string& task, double t0, double t1,
                        const Eigen::Ref<const Eigen::VectorXd>& start,
                        const Eigen::Ref<const Eigen::VectorXd>& goal);
/// Constant value from t0 on.
TaskSegment constant(const std::string& task, double t0,
                     const Eigen::Ref<const Eigen::VectorXd>& value);
/// Straight line from `start` at t0 to `goal` at t1 (the paper's force references, Sec. VI).
TaskSegment linearRamp(const std::string& task, double t0, double t1,
                       const Eigen::Ref<const Eigen::VectorXd>& start,
                       const Eigen::Ref<const Eigen::VectorXd>& goal);

/// Quintic Hermite piece through (x0, v0, a0) at t0 and (x1, v1, a1) at t1, per component: the
/// C2 pieces of a sampled trajectory (the CoM of the ZMP preview). All vectors have one size.
TaskSegment hermiteQuintic(const std::string& task, double t0, double t1,
                           const Eigen::Ref<const Eigen::VectorXd>& x0,
                           const Eigen::Ref<const Eigen::VectorXd>& v0,
                           const Eigen::Ref<const Eigen::VectorXd>& a0,
                           const Eigen::Ref<const Eigen::VectorXd>& x1,
                           const Eigen::Ref<const Eigen::VectorXd>& v1,
                           const Eigen::Ref<const Eigen::VectorXd>& a1);

/// A discrete change of the controller at time t.
struct TimelineEvent {
  enum Kind {
    AddContact,           ///< activateContact(name) at the current configuration
    RemoveContact,        ///< releaseContact(name, t, duration): normal-force ramp to 0
    ActivateTask,         ///< setTaskActive(name, true)
    DeactivateTask,       ///< setTaskActive(name, false)
    ActivateForceTask,    ///< setForceTaskActive(name, true)
    DeactivateForceTask,  ///< setForceTaskActive(name, false)
  };
  double t = 0.0;
  Kind kind = AddContact;
  std::string name;
  double duration = 0.0;  ///< release ramp [s] of RemoveContact
};
const char* to_string(TimelineEvent::Kind kind);

/// Segments (kept sorted per task by t_start) and events (in insertion order) with a fixed
/// capacity set at construction: adding never reallocates (names longer than the string's
/// small-buffer may still allocate their copy; a full timeline throws std::length_error).
class ReferenceTimeline {
 public:
  explicit ReferenceTimeline(std::size_t segment_capacity = 512, std::size_t event_capacity = 128);

  void add(const TaskSegment& segment);
  void add(const TimelineEvent& event);
  void clear();

  const std::vector<TaskSegment>& segments() const { return segments_; }
  const std::vector<TimelineEvent>& events() const { return events_; }
  std::size_t segmentCapacity() const { return segment_capacity_; }
  std::size_t eventCapacity() const { return event_capacity_; }
  /// Incremented by clear(): lets an applier forget which events it fired.
  unsigned revision() const { return revision_; }

  /// The latest segment of `task` with t_start <= t (the first one before it starts), or nullptr.
  const TaskSegment* find(const std::string& task, double t) const;
  /// Samples `task` at t; false when the task has no segment.
  bool evaluate(const std::string& task, double t, SegmentSample& out) const;
  /// Distinct task names of the segments (allocates; for configuration).
  std::vector<std::string> taskNames() const;

 private:
  std::vector<TaskSegment> segments_;  // sorted by (task, t_start)
  std::vector<TimelineEvent> events_;
  std::size_t segment_capacity_, event_capacity_;
  unsigned revision_ = 0;
};

/// How fast the plan's time runs against the controller's: references are read at plan time
/// t, their velocities scaled by `rate` and their accelerations by rate^2 (the d rate/dt term
/// is left out); a contact release starts at the controller's time `real_t` (NaN: t) and ramps
/// over its duration in that time.
struct Pace {
  double rate = 1.0;
  double real_t = std::numeric_limits<double>::quiet_NaN();
};

/// Applies a timeline to a controller every cycle: sets each task's reference for time t and
/// fires the events whose time has come, each once. Names are resolved at configure(); apply()
/// allocates nothing.
class ReferenceApplier {
 public:
  /// Binds the timeline's task names (segments) and event names to the controller's tasks,
  /// force tasks and contacts; throws std::invalid_argument naming an unknown one, a segment
  /// whose dim does not fit its task, or a task type without references. Tasks added to the
  /// timeline later must be among those bound here (or configure() again).
  void configure(Controller& controller, const ReferenceTimeline& timeline);
  /// Fires due events (AddContact at q), then writes every bound task's reference at t.
  void apply(Controller& controller, const ReferenceTimeline& timeline, double t,
             const Eigen::VectorXd& q, const Pace& pace = {});
  /// Forget which events fired.
  void reset();
  /// Events fired so far.
  int firedCount() const { return fired_count_; }

 private:
  enum class Kind { Se3, Com, Posture, Force };
  struct Binding {
    std::string name;
    Kind kind;
    void* task;  // SE3Task*, ComTask*, PostureTask* or ForceTask*
  };
  void checkEvent(Controller& controller, const TimelineEvent& e) const;
  void bindTask(Controller& controller, const std::string& name);

  std::vector<Binding> bindings_;
  std::vector<char> fired_;
  unsigned revision_ = 0;
  int fired_count_ = 0, nj_ = 0;
  SegmentSample sample_;
  Eigen::VectorXd qj_, vj_, aj_;
};

}  // namespace passid::wbc
