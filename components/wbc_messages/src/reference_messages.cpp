// Reference conversions: segment coefficients are stored component-major (6 per component).
#include "passid/wbc_messages/reference_messages.hpp"

#include <cmath>

namespace passid::wbc_messages {

namespace {
msg::TaskSegment toMessage(const wbc::TaskSegment& s) {
  msg::TaskSegment m;
  m.task(s.task);
  m.t_start(s.t_start);
  m.t_end(s.t_end);
  m.dim(static_cast<uint8_t>(s.dim));
  for (int k = 0; k < s.dim; ++k)
    for (int j = 0; j < 6; ++j) m.coeffs()[static_cast<size_t>(6 * k + j)] = s.coeffs[k][j];
  m.base_rotation().x(s.base_rotation.x());
  m.base_rotation().y(s.base_rotation.y());
  m.base_rotation().z(s.base_rotation.z());
  m.base_rotation().w(s.base_rotation.w());
  return m;
}
}  // namespace

std::vector<msg::References> toMessages(const wbc::ReferenceTimeline& timeline, unsigned plan_id,
                                        bool replace, const std::optional<wbc::TankBudget>& tank) {
  const auto& segs = timeline.segments();
  const auto& events = timeline.events();
  const size_t parts =
      std::max<size_t>(1, std::max((segs.size() + 63) / 64, (events.size() + 31) / 32));
  std::vector<msg::References> out(parts);
  for (size_t p = 0; p < parts; ++p) {
    out[p].plan_id(plan_id);
    out[p].part(static_cast<uint32_t>(p));
    out[p].part_count(static_cast<uint32_t>(parts));
    out[p].replace(replace);
    out[p].has_tank(tank.has_value());
    if (tank) {
      out[p].tank_e_max(tank->e_max);
      out[p].tank_e_init(tank->e_init);
      out[p].tank_p_low(tank->p_low);
    }
  }
  for (size_t i = 0; i < segs.size(); ++i) out[i / 64].segments().push_back(toMessage(segs[i]));
  for (size_t i = 0; i < events.size(); ++i) {
    msg::ReferenceEvent e;
    e.t(events[i].t);
    e.kind(static_cast<uint8_t>(events[i].kind));
    e.name(events[i].name);
    e.duration(events[i].duration);
    out[i / 32].events().push_back(e);
  }
  return out;
}

std::optional<wbc::TankBudget> tankBudget(const std::vector<msg::References>& parts) {
  if (parts.empty() || !parts.front().has_tank()) return std::nullopt;
  const msg::References& p = parts.front();
  return wbc::TankBudget{p.tank_e_max(), p.tank_e_init(), p.tank_p_low()};
}

std::string appendMessage(const msg::References& part, wbc::ReferenceTimeline& timeline) {
  for (const auto& m : part.segments()) {
    const std::string task = m.task().to_string();
    if (m.dim() < 1 || m.dim() > wbc::kMaxSegmentDim)
      return "references: segment of '" + task + "' has dim " + std::to_string(m.dim());
    if (!std::isfinite(m.t_start()) || !std::isfinite(m.t_end()) || m.t_end() < m.t_start())
      return "references: segment of '" + task + "' has a bad window";
    wbc::TaskSegment s;
    s.task = task;
    s.t_start = m.t_start();
    s.t_end = m.t_end();
    s.dim = m.dim();
    for (int k = 0; k < s.dim; ++k)
      for (int j = 0; j < 6; ++j) {
        const double c = m.coeffs()[static_cast<size_t>(6 * k + j)];
        if (!std::isfinite(c))
          return "references: segment of '" + task + "' has a non-finite coefficient";
        s.coeffs[k][j] = c;
      }
    const auto& r = m.base_rotation();
    s.base_rotation = Eigen::Quaterniond(r.w(), r.x(), r.y(), r.z());
    const double n = s.base_rotation.norm();
    if (!std::isfinite(n) || std::abs(n - 1.0) > 1e-6)
      return "references: segment of '" + task + "' has a non-unit base rotation";
    if (timeline.segments().size() >= timeline.segmentCapacity())
      return "references: more than " + std::to_string(timeline.segmentCapacity()) +
             " segments (the controller's timeline capacity)";
    timeline.add(s);
  }
  for (const auto& m : part.events()) {
    if (m.kind() > msg::DEACTIVATE_FORCE_TASK)
      return "references: event kind " + std::to_string(m.kind()) + " is unknown";
    if (!std::isfinite(m.t()) || !std::isfinite(m.duration()) || m.duration() < 0.0)
      return "references: event on '" + m.name().to_string() + "' has a bad time or duration";
    wbc::TimelineEvent e;
    e.t = m.t();
    e.kind = static_cast<wbc::TimelineEvent::Kind>(m.kind());
    e.name = m.name().to_string();
    e.duration = m.duration();
    if (timeline.events().size() >= timeline.eventCapacity())
      return "references: more than " + std::to_string(timeline.eventCapacity()) +
             " events (the controller's timeline capacity)";
    timeline.add(e);
  }
  return {};
}

bool PlanAssembler::add(const msg::References& part) {
  if (part.part_count() == 0 || part.part() >= part.part_count() || part.part_count() > 64)
    return false;
  if (parts_.empty() || part.plan_id() != current_id_ || parts_.size() != part.part_count()) {
    current_id_ = part.plan_id();
    parts_.assign(part.part_count(), msg::References());
    have_.assign(part.part_count(), false);
  }
  parts_[part.part()] = part;
  have_[part.part()] = true;
  for (bool h : have_)
    if (!h) return false;
  complete_ = parts_;
  complete_id_ = current_id_;
  parts_.clear();
  have_.clear();
  return true;
}

}  // namespace passid::wbc_messages
