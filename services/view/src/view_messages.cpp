// JSON of the viewer's messages; the series rows keep full double precision (a test compares them
// with the recorded CSV).
#include "passid/view/view_messages.hpp"

#include <cmath>

#include "passid/cli/msg_json.hpp"

namespace passid::view {
namespace {

nlohmann::json optional(const std::optional<double>& x) {
  if (!x || !std::isfinite(*x)) return nullptr;
  return *x;
}
/// JSON has no NaN or infinity: they become null (the page shows a gap).
nlohmann::json finite(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nullptr;
}

template <class Seq>
nlohmann::json values(const Seq& s) {
  nlohmann::json out = nlohmann::json::array();
  for (const double x : s) out.push_back(finite(x));
  return out;
}

}  // namespace

nlohmann::json rowJson(const SeriesRow& r) {
  return {{"t", r.t},
          {"seq", r.seq},
          {"energy", finite(r.energy)},
          {"e_min", finite(r.e_min)},
          {"e_max", finite(r.e_max)},
          {"alpha", finite(r.alpha)},
          {"beta", finite(r.beta)},
          {"gamma", finite(r.gamma)},
          {"force_desired", optional(r.force_desired)},
          {"force_measured", optional(r.force_measured)},
          {"margin", optional(r.margin)},
          {"com_z", optional(r.com_z)},
          {"base_z", optional(r.base_z)}};
}

nlohmann::json seriesMessage(const std::vector<SeriesRow>& rows, std::size_t from) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = from; i < rows.size(); ++i) out.push_back(rowJson(rows[i]));
  return {{"type", "series"}, {"rows", std::move(out)}};
}

nlohmann::json eventMessage(double t, const std::string& source, const std::string& kind,
                            const std::string& text, double value) {
  return {{"type", "event"}, {"t", finite(t)}, {"source", source},
          {"kind", kind},    {"text", text},   {"value", finite(value)}};
}

nlohmann::json paramMessage(const msg::ParameterEvent& e) {
  return {{"type", "param"},
          {"component", e.component_name().to_string()},
          {"name", e.name().to_string()},
          {"kind", cli::parameterKindName(e.kind())},
          {"values", values(e.values())},
          {"text", e.text().to_string()},
          {"reason", e.reason().to_string()},
          {"size", e.size()},
          {"min", finite(e.min_value())},
          {"max", finite(e.max_value())},
          {"unit", e.unit().to_string()},
          {"doc", e.doc().to_string()},
          {"changeable", e.changeable_while_active()},
          {"request_id", e.request_id()},
          {"t", finite(e.t())}};
}

nlohmann::json verdictMessage(const msg::ParameterVerdict& v) {
  return {{"type", "verdict"},
          {"request_id", v.request_id()},
          {"component", v.component_name().to_string()},
          {"name", v.name().to_string()},
          {"kind", cli::parameterKindName(v.kind())},
          {"values", values(v.values())},
          {"text", v.text().to_string()},
          {"reason", v.reason().to_string()}};
}

nlohmann::json verdictMessage(unsigned request_id, const std::string& component,
                              const std::string& name, const std::string& kind,
                              const std::string& reason) {
  return {{"type", "verdict"},
          {"request_id", request_id},
          {"component", component},
          {"name", name},
          {"kind", kind},
          {"values", nlohmann::json::array()},
          {"text", ""},
          {"reason", reason}};
}

nlohmann::json helloMessage(const std::string& mode, const std::string& source, double plot_hz,
                            double pose_hz, std::optional<double> duration) {
  return {{"type", "hello"},    {"mode", mode},       {"source", source},
          {"plot_hz", plot_hz}, {"pose_hz", pose_hz}, {"duration", optional(duration)}};
}

nlohmann::json statusMessage(const std::string& text) {
  return {{"type", "status"}, {"text", text}};
}

}  // namespace passid::view
