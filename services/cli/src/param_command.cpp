// param: list/get read the transient-local parameter_event topic; set checks the value against
// the parameter's description, sends a ParameterRequest and waits for the ParameterVerdict with
// its request_id.
#include "passid/cli/param_command.hpp"

#include <pwd.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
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
#include "passid/dds/command_line.hpp"
#include "passid/dds/parameter_server.hpp"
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
  double timeout = 5.0;              ///< [s] set: wait for the verdict; list/get: for the values
  dds::ParticipantOptions security;  ///< --security, --identity (operator)
};

/// What the parameter_event topic says about one component.
class ParameterView {
 public:
  ParameterView(const ParamOptions& o) : options_(o) {
    dds::ParticipantOptions po = o.security;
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
          last_arrival_ = Clock::now();
        });
    verdicts_ = std::make_unique<dds::Reader<msg::ParameterVerdictPubSubType>>(
        *participant_, t::kParameterVerdict, t::kParameterVerdict,
        [this](const msg::ParameterVerdict& v, const eprosima::fastdds::dds::SampleInfo&) {
          if (v.component_name().to_string() != options_.component) return;
          std::lock_guard<std::mutex> l(mutex_);
          verdicts_by_id_[v.request_id()] = v;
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
  /// The parameter's description (its latest event), waiting for it until `end`.
  std::optional<msg::ParameterEvent> parameter(const std::string& name, Clock::time_point end) {
    for (;;) {
      {
        std::lock_guard<std::mutex> l(mutex_);
        if (const auto it = latest_.find(name); it != latest_.end()) return it->second;
      }
      if (Clock::now() >= end) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  bool waitForVerdictWriter(std::chrono::milliseconds timeout) {
    return verdicts_->waitForWriters(1, timeout);
  }
  std::optional<msg::ParameterVerdict> verdict(unsigned id) {
    std::lock_guard<std::mutex> l(mutex_);
    const auto it = verdicts_by_id_.find(id);
    if (it == verdicts_by_id_.end()) return std::nullopt;
    return it->second;
  }
  static std::chrono::milliseconds ms(double s) {
    return std::chrono::milliseconds(static_cast<long long>(s * 1000.0));
  }

 private:
  ParamOptions options_;
  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<dds::Reader<msg::ParameterEventPubSubType>> reader_;
  std::unique_ptr<dds::Reader<msg::ParameterVerdictPubSubType>> verdicts_;
  std::mutex mutex_;
  std::map<std::string, msg::ParameterEvent> latest_;
  std::map<unsigned, msg::ParameterVerdict> verdicts_by_id_;
  Clock::time_point last_arrival_ = Clock::now();
};

template <class Msg>
std::string valueText(const Msg& e) {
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

/// Why `values` do not fit the parameter `e` describes ("" when they do): text for a number,
/// a number for a text parameter, or several words.
std::string mismatch(const std::string& name, const msg::ParameterEvent& e,
                     const std::vector<std::string>& values, const std::vector<bool>& numeric) {
  const bool text_parameter = e.values().empty() && !e.text().to_string().empty();
  if (text_parameter) {
    if (values.size() != 1)
      return name + ": " + std::to_string(values.size()) +
             " values given; it takes one word (now '" + e.text().to_string() + "')";
    if (numeric[0])
      return name + ": '" + values[0] + "' is a number; it takes a word (now '" +
             e.text().to_string() + "')";
    return "";
  }
  dds::ParameterSpec spec;
  spec.size = e.size();
  spec.unit = e.unit().to_string();
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!numeric[i])
      return name + ": '" + values[i] + "' is not a number (" + dds::expects(spec) + ")";
  return "";
}

int set(const ParamOptions& o) {
  std::vector<double> numbers;
  std::vector<bool> numeric;
  for (const std::string& v : o.values) {
    try {
      std::size_t used = 0;
      const double x = std::stod(v, &used);
      if (used != v.size()) throw std::invalid_argument(v);
      numbers.push_back(x);
      numeric.push_back(true);
    } catch (const std::exception&) {
      numeric.push_back(false);
    }
  }
  const bool all_numbers = numbers.size() == o.values.size();

  const auto end = Clock::now() + ParameterView::ms(o.timeout);
  ParameterView view(o);
  dds::Writer<msg::ParameterRequestPubSubType> writer(view.participant(), t::kParameterRequest,
                                                      t::kParameterRequest);
  const auto left = [&] {
    return std::chrono::duration_cast<std::chrono::milliseconds>(end - Clock::now());
  };
  // The component's request reader and verdict writer matched and its events reached us: it can
  // hear and answer.
  if (!writer.waitForReaders(1, left()) || !view.waitForComponent(end) ||
      !view.waitForVerdictWriter(left())) {
    std::cerr << "passid: param: no answer from '" << o.component << "' within " << o.timeout
              << " s (is it running on domain " << o.domain << ", namespace " << o.ns << "?)\n";
    return 4;
  }
  // The value checked against the parameter's description (an unknown name goes to the
  // component, which answers it).
  const auto described =
      view.parameter(o.name, std::min(end, Clock::now() + std::chrono::seconds(1)));
  if (described) {
    if (const std::string why = mismatch(o.name, *described, o.values, numeric); !why.empty()) {
      std::cerr << "passid: error: param set: " << why << "\n";
      return 2;
    }
  }
  msg::ParameterRequest request;
  request.request_id(freshRequestId());
  request.requester(requesterName(o.security));
  request.component_name(o.component);
  request.name(o.name);
  const bool text_parameter =
      described && described->values().empty() && !described->text().to_string().empty();
  if (all_numbers && !text_parameter) {
    request.values(numbers);
  } else if (o.values.size() == 1) {
    request.text(o.values[0]);
  } else {
    std::cerr << "passid: error: param set: " << o.name
              << ": give numbers, or one word for a text parameter\n";
    return 2;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // samples right after matching
  if (!writer.write(request)) {
    std::cerr << "passid: param: the request could not be sent\n";
    return 4;
  }
  while (Clock::now() < end) {
    if (const auto a = view.verdict(request.request_id())) {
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
  dds::addToolSecurityOptions(*cmd, o.security, "operator");
}

}  // namespace

unsigned freshRequestId() {
  std::random_device rd;
  std::mt19937 gen(rd() ^ static_cast<unsigned>(::getpid()));
  std::uniform_int_distribution<unsigned> d(1, 0xffffffffu);
  return d(gen);
}

std::string requesterName(const dds::ParticipantOptions& security) {
  // who: the identity (with DDS-Security the only one that may send), the user, the process
  const passwd* account = ::getpwuid(::getuid());
  const char* user = account != nullptr ? account->pw_name : std::getenv("USER");
  return ("passid " +
          (security.security_dir.empty() ? std::string("unsecured") : security.identity) + " " +
          (user != nullptr ? user : "?") + " pid " + std::to_string(::getpid()))
      .substr(0, 63);
}

void addArmCommands(CLI::App& app) {
  for (const bool arm : {true, false}) {
    auto o = std::make_shared<ParamOptions>();
    auto ramp = std::make_shared<double>(-1.0);
    o->component = "sim";
    CLI::App* cmd = app.add_subcommand(
        arm ? "arm" : "disarm",
        arm ? "Arm the plant: blend the controller's torque in from the posture hold (real time)"
            : "Disarm the plant: blend the controller's torque out to a posture hold");
    cmd->add_option("--ramp", *ramp, "s of the blend (default: the sim's arm_ramp_s, 0.5)")
        ->check(CLI::Range(0.0, 10.0));
    common(cmd, *o);
    cmd->callback([o, ramp, arm] {
      if (*ramp >= 0.0) {
        ParamOptions r = *o;
        r.name = "arm_ramp_s";
        r.values = {std::to_string(*ramp)};
        if (const int code = set(r); code != 0) throw ExitStatus{code};
      }
      o->name = "armed";
      o->values = {arm ? "1" : "0"};
      if (const int code = set(*o); code != 0) throw ExitStatus{code};
    });
  }
}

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
      "set",
      "Request a change; prints accepted/rejected (exit 0 / 3; 2: a value of the wrong kind; 4: no "
      "answer)");
  st->add_option("component", o->component, "component")->required();
  st->add_option("name", o->name, "parameter name")->required();
  st->add_option("values", o->values, "numbers, or one word for a text parameter")->required();
  common(st, *o);
  st->callback([o] {
    if (const int code = set(*o); code != 0) throw ExitStatus{code};
  });
}

}  // namespace passid::cli
