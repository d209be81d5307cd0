// wbc::ReferenceTimeline <-> References messages (the planner sends plans in parts).
#pragma once

#include <string>
#include <vector>

#include <optional>

#include "passid/wbc/plan.hpp"
#include "passid/wbc/reference_timeline.hpp"
#include "passid_msgs/References.h"

namespace passid::wbc_messages {

/// Splits a timeline into References parts of at most 64 segments and 32 events each.
/// With `tank`, every part carries the plan's tank budget.
std::vector<msg::References> toMessages(const wbc::ReferenceTimeline& timeline, unsigned plan_id,
                                        bool replace = true,
                                        const std::optional<wbc::TankBudget>& tank = {});
/// The tank budget of a plan's parts (its first part's), or none.
std::optional<wbc::TankBudget> tankBudget(const std::vector<msg::References>& parts);
/// Appends one part's segments and events to `timeline`; returns "" or why it is invalid (bad
/// dim, non-finite value, window with t_end < t_start, unknown event kind, name too long).
std::string appendMessage(const msg::References& part, wbc::ReferenceTimeline& timeline);

/// Collects the parts of plans; a plan is complete when all part_count parts of its plan_id are in.
class PlanAssembler {
 public:
  /// Returns true when this part completed its plan (then plan() holds it, parts in order).
  bool add(const msg::References& part);
  const std::vector<msg::References>& plan() const { return complete_; }
  unsigned planId() const { return complete_id_; }

 private:
  unsigned current_id_ = 0, complete_id_ = 0;
  std::vector<msg::References> parts_, complete_;
  std::vector<bool> have_;
};

}  // namespace passid::wbc_messages
