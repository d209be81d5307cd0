// When the monitor publishes a PassivityReport (100 Hz of sim time, at once on a violation)
// and a passivity_alarm Event (first violation, then at most once per second of sim time).
#pragma once

namespace passid::passivity_monitor {

class ReportSchedule {
 public:
  explicit ReportSchedule(double report_period = 0.01, double alarm_period = 1.0)
      : report_period_(report_period), alarm_period_(alarm_period) {}

  /// A report at sim time t: the first one, on a violation, or report_period after the last.
  bool reportDue(double t, bool violation) {
    const bool due = !reported_ || violation || t - last_report_t_ >= report_period_ - 1e-9 ||
                     t < last_report_t_;
    if (due) {
      reported_ = true;
      last_report_t_ = t;
    }
    return due;
  }
  /// An alarm at sim time t for a violation: the first, or alarm_period after the last alarm.
  bool alarmDue(double t, bool violation) {
    if (!violation) return false;
    const bool due = !alarmed_ || t - last_alarm_t_ >= alarm_period_ - 1e-9 || t < last_alarm_t_;
    if (due) {
      alarmed_ = true;
      last_alarm_t_ = t;
    }
    return due;
  }

 private:
  double report_period_, alarm_period_;
  bool reported_ = false, alarmed_ = false;
  double last_report_t_ = 0.0, last_alarm_t_ = 0.0;
};

}  // namespace passid::passivity_monitor
