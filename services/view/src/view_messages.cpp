// JSON of the viewer's messages; the series rows keep full double precision (a test compares them
// with the recorded CSV).
#include "passid/view/view_messages.hpp"

#include "passid/cli/msg_json.hpp"

namespace passid::view {
namespace {

// (nlohmann writes a NaN or an infinity as null: the page shows a gap)
nlohmann::json optional(const std::optional<double>& x) {
  return x ? nlohmann::json(*x) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json rowJson(const SeriesRow& r) {
  return {{"t", r.t},
          {"seq", r.seq},
          {"energy", r.energy},
          {"e_min", r.e_min},
          {"e_max", r.e_max},
          {"alpha", r.alpha},
          {"beta", r.beta},
          {"gamma", r.gamma},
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

nlohmann::json eventMessage(const msg::Event& e) {
  auto j = cli::toJson(e);  // the view passid echo prints
  j["type"] = "event";
  return j;
}

nlohmann::json paramMessage(const msg::ParameterEvent& e) {
  auto j = cli::toJson(e);
  j["type"] = "param";
  return j;
}

nlohmann::json verdictMessage(const msg::ParameterVerdict& v) {
  return {{"type", "verdict"},
          {"request_id", v.request_id()},
          {"component", v.component_name().to_string()},
          {"name", v.name().to_string()},
          {"kind", cli::parameterKindName(v.kind())},
          {"values", v.values()},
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
