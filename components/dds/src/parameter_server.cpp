// ParameterServer: validation on the DDS thread, application on the loop thread.
#include "passid/dds/parameter_server.hpp"

#include <cmath>
#include <sstream>

#include "passid/dds/reader.hpp"
#include "passid/dds/topics.hpp"
#include "passid/dds/writer.hpp"
#include "passid_msgs/ParametersPubSubTypes.h"

namespace passid::dds {

struct ParameterServer::Entry {
  ParameterSpec spec;
  ParameterApply apply;
  ParameterGet get;
  ParameterGetText get_text;
};

struct ParameterServer::Endpoints {
  std::unique_ptr<Writer<msg::ParameterEventPubSubType>> events;
  std::unique_ptr<Writer<msg::ParameterVerdictPubSubType>> verdicts;
  std::unique_ptr<Reader<msg::ParameterRequestPubSubType>> requests;
};

std::string expects(const ParameterSpec& s) {
  std::string r = s.size == 1   ? "expects 1 number"
                  : s.size == 0 ? "expects 1 or more numbers"
                                : "expects " + std::to_string(s.size) + " numbers, or 1 for all";
  return s.unit.empty() ? r : r + ", " + s.unit;
}

ParameterServer::ParameterServer(Participant& participant, std::string component)
    : participant_(participant), component_(std::move(component)) {}

ParameterServer::~ParameterServer() {
  endpoints_.reset();
}

void ParameterServer::declare(const ParameterSpec& spec, ParameterApply apply, ParameterGet get,
                              ParameterGetText get_text) {
  if (find(spec.name) != nullptr)
    throw DdsError("parameters: '" + spec.name + "' declared twice in " + component_);
  entries_.push_back(
      std::make_unique<Entry>(Entry{spec, std::move(apply), std::move(get), std::move(get_text)}));
}

const ParameterServer::Entry* ParameterServer::find(const std::string& name) const {
  for (const auto& e : entries_)
    if (e->spec.name == name) return e.get();
  return nullptr;
}

std::vector<std::string> ParameterServer::names() const {
  std::vector<std::string> out;
  for (const auto& e : entries_) out.push_back(e->spec.name);
  return out;
}

void ParameterServer::start() {
  endpoints_ = std::make_unique<Endpoints>();
  endpoints_->events = std::make_unique<Writer<msg::ParameterEventPubSubType>>(
      participant_, topics::kParameterEvent, topics::kParameterEvent);
  endpoints_->verdicts = std::make_unique<Writer<msg::ParameterVerdictPubSubType>>(
      participant_, topics::kParameterVerdict, topics::kParameterVerdict);
  for (const auto& e : entries_) publish(*e, msg::PARAM_DECLARED, 0, 0.0, "");
  endpoints_->requests = std::make_unique<Reader<msg::ParameterRequestPubSubType>>(
      participant_, topics::kParameterRequest, topics::kParameterRequest,
      [this](const msg::ParameterRequest& r, const eprosima::fastdds::dds::SampleInfo&) {
        onRequest(r);
      });
}

std::string ParameterServer::validate(const std::string& name, const std::vector<double>& values,
                                      const std::string& text) const {
  const Entry* e = find(name);
  if (e == nullptr) return "unknown parameter '" + name + "' of " + component_;
  const ParameterSpec& s = e->spec;
  if (s.text) {
    for (const auto& c : s.choices)
      if (c == text) return "";
    std::string all;
    for (const auto& c : s.choices) all += (all.empty() ? "" : "|") + c;
    if (text.empty() && !values.empty()) {
      std::ostringstream v;
      for (std::size_t i = 0; i < values.size(); ++i) v << (i ? " " : "") << values[i];
      return name + ": " + v.str() + " is a number, not a word (expects one of " + all + ")";
    }
    return name + ": '" + text + "' is not one of " + all;
  }
  if (values.empty()) {
    if (!text.empty()) return name + ": '" + text + "' is not a number (" + expects(s) + ")";
    return name + ": no value given (" + expects(s) + ")";
  }
  if (s.size > 0 && static_cast<int>(values.size()) != s.size && values.size() != 1)
    return name + ": " + std::to_string(values.size()) + " values given, " +
           std::to_string(s.size) + " (or 1 for all) expected";
  for (size_t i = 0; i < values.size(); ++i) {
    std::ostringstream v;
    v << values[i];
    if (!std::isfinite(values[i]))
      return name + "[" + std::to_string(i) + "]: " + v.str() + " is not finite";
    if (values[i] < s.min_value || values[i] > s.max_value) {
      std::ostringstream r;
      r << name << "[" << i << "]: " << values[i] << " is outside [" << s.min_value << ", "
        << s.max_value << "]" << (s.unit.empty() ? "" : " " + s.unit);
      return r.str();
    }
  }
  if (active_ && !s.changeable_while_active) return name + ": cannot be changed while active";
  return "";
}

void ParameterServer::onRequest(const msg::ParameterRequest& request) {
  if (request.component_name().to_string() != component_) return;
  Pending p{request.request_id(), request.requester().to_string(), request.name().to_string(),
            request.text().to_string(), request.values()};
  const Entry* e = find(p.name);
  const std::string error = validate(p.name, p.values, p.text);
  if (!error.empty()) {
    answer(p, e, msg::PARAM_REJECTED, last_t_, error);  // e == nullptr: no trace but the verdict
    return;
  }
  std::unique_lock<std::mutex> lock(mutex_);
  if (pending_.size() >= kMaxPending) {
    lock.unlock();
    answer(p, e, msg::PARAM_REJECTED, last_t_,
           "busy: " + std::to_string(kMaxPending) +
               " requests are waiting for the next cycle; send it again later");
    return;
  }
  pending_.push_back(std::move(p));
}

int ParameterServer::applyPending(double t) {
  last_t_ = t;
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || pending_.empty()) return 0;
  std::deque<Pending> work;
  work.swap(pending_);
  lock.unlock();
  int handled = 0;
  for (auto& p : work) {
    const Entry* e = find(p.name);
    std::vector<double> values = p.values;
    if (!e->spec.text && e->spec.size > 1 && values.size() == 1)
      values.assign(static_cast<size_t>(e->spec.size), values[0]);
    std::string detail;
    applying_requester_ = p.requester;
    const std::string refused = e->apply(values, p.text, detail);
    if (refused.empty())
      answer(p, e, msg::PARAM_ACCEPTED, t, detail);
    else
      answer(p, e, msg::PARAM_REJECTED, t, refused);
    ++handled;
  }
  return handled;
}

void ParameterServer::answer(const Pending& request, const Entry* entry, int kind, double t,
                             const std::string& reason) {
  if (!endpoints_ || !endpoints_->verdicts) return;
  msg::ParameterVerdict v;
  v.request_id(request.request_id);
  v.requester(request.requester.substr(0, 63));
  v.component_name(component_);
  v.name(request.name.substr(0, 127));
  v.kind(static_cast<uint8_t>(kind));
  v.t(t);
  if (entry != nullptr && entry->get) v.values(entry->get());
  if (entry != nullptr && entry->get_text) v.text(entry->get_text().substr(0, 63));
  v.reason(reason.substr(0, 255));
  endpoints_->verdicts->write(v);
  // the declared name's lasting record: its value in force and how it got there
  if (entry != nullptr) publish(*entry, kind, request.request_id, t, reason);
}

void ParameterServer::publish(const Entry& entry, int kind, unsigned request_id, double t,
                              const std::string& reason) {
  if (!endpoints_ || !endpoints_->events) return;
  msg::ParameterEvent ev;
  ev.component_name(component_);
  ev.name(entry.spec.name);
  ev.kind(static_cast<uint8_t>(kind));
  ev.request_id(request_id);
  ev.t(t);
  if (entry.get) ev.values(entry.get());
  if (entry.get_text) ev.text(entry.get_text());
  ev.reason(reason.substr(0, 255));
  ev.size(static_cast<uint16_t>(entry.spec.size < 0 ? 0 : entry.spec.size));
  ev.min_value(entry.spec.min_value);
  ev.max_value(entry.spec.max_value);
  ev.unit(entry.spec.unit.substr(0, 15));
  ev.doc(entry.spec.doc.substr(0, 159));
  ev.changeable_while_active(entry.spec.changeable_while_active);
  endpoints_->events->write(ev);
}

}  // namespace passid::dds
