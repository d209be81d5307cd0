// param: list/get read the transient-local parameter_event topic; set sends a ParameterRequest
// and waits for the ParameterEvent with its request_id.
#include "passid/cli/param_command.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <sstream>
#include <thread>

#include "passid/cli/exit_status.hpp"
#include "passid/cli/msg_json.hpp"
#include "passid/dds/reader.hpp"
#include "passid/dds/topics.hpp"
#include "passid/dds/writer.hpp"
#include "passid_msgs/ParametersPubSubTypes.h"

namespace passid::cli {
namespace {

using Clock = std::chrono::steady_clock;
namespace t = dds::topics;

struct ParamOptions {
  std::string component, name;
  std::vector<std::string> values;
  int domain = 0;
  std::string ns = "/talos";
  double timeout = 5.0;  ///< [s] set: wait for the verdict; list/get: for the values
};

/// What the parameter_event topic says about one component.
class ParameterView {
 public:
  ParameterView(const ParamOptions& o) : options_(o) {
    dds::ParticipantOptions po;
    po.name = "param";
    po.domain = o.domain;
    po.ns = o.ns;
    participant_ = std::make_unique<dds::Participant>(po);
    reader_ = std::make_unique<dds::Reader<msg::ParameterEventPubSubType>>(
        *participant_, t::kParameterEvent, t::kParameterEvent,
        [this](const msg::ParameterEvent& e, const eprosima::fastdds::dds::SampleInfo&) {
          if (e.component_name().to_string() != options_.component) return;
          std::lock_guard<std::mutex> l(mutex_);
          latest_[e.name().to_string()] = e;
          if (e.request_id() != 0) answers_[e.request_id()] = e;
          last_arrival_ = Clock::now();
        });
  }
  dds::Participant& participant() { return *participant_; }

  /// Waits until the component's events stopped arriving for 300 ms (or the timeout).
  std::map<std::string, msg::ParameterEvent> collect(double timeout) {
    const auto end = Clock::now() + ms(timeout);
    while (Clock::now() < end) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      std::lock_guard<std::mutex> l(mutex_);
      if (!latest_.empty() && Clock::now() - last_arrival_ > std::chrono::milliseconds(300)) break;
    }
    std::lock_guard<std::mutex> l(mutex_);
    return latest_;
  }
  bool waitForComponent(Clock::time_point end) {
    while (Clock::now() < end) {
      {
        std::lock_guard<std::mutex> l(mutex_);
        if (!latest_.empty()) return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }
  std::optional<msg::ParameterEvent> answer(unsigned id) {
    std::lock_guard<std::mutex> l(mutex_);
    const auto it = answers_.find(id);
    if (it == answers_.end()) return std::nullopt;
    return it->second;
  }
  static std::chrono::milliseconds ms(double s) {
    return std::chrono::milliseconds(static_cast<long long>(s * 1000.0));
  }

 private:
  ParamOptions options_;
  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<dds::Reader<msg::ParameterEventPubSubType>> reader_;
  std::mutex mutex_;
  std::map<std::string, msg::ParameterEvent> latest_;
  std::map<unsigned, msg::ParameterEvent> answers_;
  Clock::time_point last_arrival_ = Clock::now();
};

std::string valueText(const msg::ParameterEvent& e) {
  std::ostringstream o;
  if (!e.text().to_string().empty()) return e.text().to_string();
  o << "[";
  for (std::size_t i = 0; i < e.values().size(); ++i) o << (i ? ", " : "") << e.values()[i];
  o << "]";
  return o.str();
}

void printParameter(const msg::ParameterEvent& e) {
  std::cout << e.name().to_string() << " = " << valueText(e);
  if (!e.unit().to_string().empty()) std::cout << " " << e.unit().to_string();
  std::cout << "  (size " << e.size() << ", range [" << e.min_value() << ", " << e.max_value()
            << "]" << (e.changeable_while_active() ? "" : ", not while active") << ", last "
            << parameterKindName(e.kind()) << ")";
  if (!e.doc().to_string().empty()) std::cout << "  " << e.doc().to_string();
  std::cout << "\n";
}

int list(const ParamOptions& o) {
  ParameterView view(o);
  const auto params = view.collect(o.timeout);
  if (params.empty()) {
    std::cerr << "passid: param: no parameters of '" << o.component << "' on domain " << o.domain
              << " namespace " << o.ns << " within " << o.timeout << " s\n";
    return 4;
  }
  for (const auto& [name, e] : params) printParameter(e);
  return 0;
}

int get(const ParamOptions& o) {
  ParameterView view(o);
  const auto params = view.collect(o.timeout);
  const auto it = params.find(o.name);
  if (it == params.end()) {
    std::cerr << "passid: param: '" << o.component << "' has no parameter '" << o.name << "'"
              << (params.empty() ? " (no answer)" : "") << "\n";
    return 4;
  }
  printParameter(it->second);
  return 0;
}

unsigned freshRequestId() {
  std::random_device rd;
  std::mt19937 gen(rd() ^ static_cast<unsigned>(::getpid()));
  std::uniform_int_distribution<unsigned> d(1, 0xffffffffu);
  return d(gen);
}

int set(const ParamOptions& o) {
  msg::ParameterRequest request;
  request.request_id(freshRequestId());
  request.requester("passid-cli-" + std::to_string(::getpid()));
  request.component_name(o.component);
  request.name(o.name);
  std::vector<double> numbers;
  bool numeric = true;
  for (const std::string& v : o.values) {
    try {
      std::size_t used = 0;
      const double x = std::stod(v, &used);
      if (used != v.size()) throw std::invalid_argument(v);
      numbers.push_back(x);
    } catch (const std::exception&) {
      numeric = false;
    }
  }
  if (numeric) {
    request.values(numbers);
  } else if (o.values.size() == 1) {
    request.text(o.values[0]);
  } else {
    std::cerr << "passid: error: param set: give numbers, or one word for a text parameter\n";
    return 2;
  }

  const auto end = Clock::now() + ParameterView::ms(o.timeout);
  ParameterView view(o);
  dds::Writer<msg::ParameterRequestPubSubType> writer(view.participant(), t::kParameterRequest,
                                                      t::kParameterRequest);
  const auto left = [&] {
    return std::chrono::duration_cast<std::chrono::milliseconds>(end - Clock::now());
  };
  // The component's request reader matched and its events reached us: it can hear and answer.
  if (!writer.waitForReaders(1, left()) || !view.waitForComponent(end)) {
    std::cerr << "passid: param: no answer from '" << o.component << "' within " << o.timeout
              << " s (is it running on domain " << o.domain << ", namespace " << o.ns << "?)\n";
    return 4;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // samples right after matching
  writer.write(request);
  while (Clock::now() < end) {
    if (const auto a = view.answer(request.request_id())) {
      if (a->kind() == msg::PARAM_ACCEPTED) {
        std::cout << "accepted: " << o.component << " " << o.name << " = " << valueText(*a);
        if (!a->reason().to_string().empty()) std::cout << " (" << a->reason().to_string() << ")";
        std::cout << "\n";
        return 0;
      }
      std::cout << "rejected: " << o.component << " " << o.name << ": " << a->reason().to_string()
                << "\n";
      return 3;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::cerr << "passid: param: '" << o.component << "' did not answer request "
            << request.request_id() << " within " << o.timeout << " s\n";
  return 4;
}

void common(CLI::App* cmd, ParamOptions& o) {
  cmd->add_option("--domain", o.domain, "DDS domain id")->capture_default_str();
  cmd->add_option("--namespace", o.ns, "topic namespace")->capture_default_str();
  cmd->add_option("--timeout", o.timeout, "s to wait for the answer")->capture_default_str();
}

}  // namespace

void addParamCommand(CLI::App& app) {
  auto o = std::make_shared<ParamOptions>();
  CLI::App* param = app.add_subcommand("param", "List, read or change a component's parameters");
  param->require_subcommand(1);
  CLI::App* ls = param->add_subcommand("list", "Every parameter of a component and its value");
  ls->add_option("component", o->component, "controller | sim | monitor | planner")->required();
  common(ls, *o);
  ls->callback([o] {
    if (const int code = list(*o); code != 0) throw ExitStatus{code};
  });
  CLI::App* gt = param->add_subcommand("get", "One parameter's value, range and doc");
  gt->add_option("component", o->component, "component")->required();
  gt->add_option("name", o->name, "parameter name (e.g. tasks.com.kp)")->required();
  common(gt, *o);
  gt->callback([o] {
    if (const int code = get(*o); code != 0) throw ExitStatus{code};
  });
  CLI::App* st = param->add_subcommand(
      "set", "Request a change; prints accepted/rejected (exit 0 / 3; 4: no answer)");
  st->add_option("component", o->component, "component")->required();
  st->add_option("name", o->name, "parameter name")->required();
  st->add_option("values", o->values, "numbers, or one word for a text parameter")->required();
  common(st, *o);
  st->callback([o] {
    if (const int code = set(*o); code != 0) throw ExitStatus{code};
  });
}

}  // namespace passid::cli
