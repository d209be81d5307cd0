// Runtime parameters of a component: declared with ranges, requested over DDS, validated, applied
// between two control cycles, answered with one ParameterVerdict per request, and kept as a
// ParameterEvent per declared name that late joiners can read.
#pragma once

#include <atomic>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "passid/dds/participant.hpp"

namespace passid::msg {
class ParameterRequest;
class ParameterEvent;
class ParameterVerdict;
}  // namespace passid::msg

namespace passid::dds {

/// What a parameter is. size 0 = any length >= 1; text parameters take one of `choices`.
struct ParameterSpec {
  std::string name;
  int size = 1;
  double min_value = -1e300, max_value = 1e300;
  std::string unit, doc;
  bool changeable_while_active = true;
  bool text = false;
  std::vector<std::string> choices;
};

/// What a numeric parameter takes, for messages: "expects 3 numbers, or 1 for all, 1/s".
std::string expects(const ParameterSpec& spec);

/// Applies a validated value; returns "" when applied, else the reason it was refused (the old
/// value is then kept). `detail` may be filled with how it was applied (e.g. a ramp).
using ParameterApply = std::function<std::string(const std::vector<double>& values,
                                                 const std::string& text, std::string& detail)>;
/// Reads the value in force (for the events).
using ParameterGet = std::function<std::vector<double>()>;
using ParameterGetText = std::function<std::string()>;

class ParameterServer {
 public:
  /// Valid requests waiting for the next cycle at most; one more is refused as "busy".
  static constexpr std::size_t kMaxPending = 256;

  ParameterServer(Participant& participant, std::string component);
  ~ParameterServer();

  void declare(const ParameterSpec& spec, ParameterApply apply, ParameterGet get,
               ParameterGetText get_text = {});
  /// Creates the request reader and the event writer; publishes every parameter's value.
  void start();
  void setActive(bool active) { active_.store(active); }

  /// Applies the queued valid requests in arrival order (call between two cycles, on the loop
  /// thread); publishes a verdict for each. Returns how many were handled. Never blocks: when the
  /// queue is being filled it returns 0 and the requests wait for the next cycle. Invalid
  /// requests (unknown names too) are answered on receipt, on the DDS thread.
  int applyPending(double t);
  /// The same checks a request goes through (for tools and tests): "" when valid.
  std::string validate(const std::string& name, const std::vector<double>& values,
                       const std::string& text) const;
  std::vector<std::string> names() const;
  /// Inside an apply (applyPending's thread): who sent the request being applied (the tool's
  /// ParameterRequest.requester; with DDS-Security only the operator identity can send one).
  const std::string& requester() const { return applying_requester_; }

 private:
  struct Entry;
  struct Endpoints;
  void onRequest(const msg::ParameterRequest& request);
  struct Pending;
  /// The verdict on parameter_verdict and, for a declared name, its ParameterEvent.
  void answer(const Pending& request, const Entry* entry, int kind, double t,
              const std::string& reason);
  void publish(const Entry& entry, int kind, unsigned request_id, double t,
               const std::string& reason);
  const Entry* find(const std::string& name) const;

  Participant& participant_;
  std::string component_;
  std::vector<std::unique_ptr<Entry>> entries_;
  std::unique_ptr<Endpoints> endpoints_;
  struct Pending {
    unsigned request_id;
    std::string requester, name, text;
    std::vector<double> values;
  };
  std::deque<Pending> pending_;
  std::string applying_requester_;  // applyPending's thread
  std::mutex mutex_;
  std::atomic<bool> active_{false};  // read on the DDS thread, set on the loop thread
  std::atomic<double> last_t_{0.0};
};

}  // namespace passid::dds
