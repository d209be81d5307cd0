// Helpers of the multi-process tests: shell commands, network namespaces the test creates (and
// always deletes), waiting for a line in a child's log file, the passivity verdicts of a run.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace passid::itest {

using Clock = std::chrono::steady_clock;

/// The scenario most multi-process tests run.
inline const std::string kForceScenario =
    std::string(PASSID_CONFIG_DIR) + "/scenarios/force_contact.yaml";

/// argv of a service executable of the build on `scenario` and DDS `domain`, then `extra`.
inline std::vector<std::string> serviceArgs(const std::string& exe, const std::string& scenario,
                                            int domain,
                                            const std::vector<std::string>& extra = {}) {
  std::vector<std::string> a = {std::string(PASSID_SERVICES_DIR) + "/" + exe, "--config", scenario,
                                "--domain", std::to_string(domain)};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}
/// The same on the force scenario.
inline std::vector<std::string> serviceArgs(const std::string& exe, int domain,
                                            const std::vector<std::string>& extra = {}) {
  return serviceArgs(exe, kForceScenario, domain, extra);
}

/// A command's exit code (-1 if it did not exit), its stdout and stderr, its wall time.
struct Captured {
  int code = -1;
  std::string output;
  double seconds = 0.0;
};
/// Runs a shell command with its output captured (bounded: at most 400 MB read).
inline Captured runCaptured(const std::string& command) {
  Captured r;
  const auto t0 = Clock::now();
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return r;
  char buf[4096];
  for (int i = 0; i < 100000; ++i) {
    const std::size_t n = std::fread(buf, 1, sizeof buf, pipe);
    if (n == 0) break;
    r.output.append(buf, n);
  }
  const int status = ::pclose(pipe);
  r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// Runs a shell command, its output discarded; true on exit code 0.
inline bool run(const std::string& command) {
  const int rc = std::system((command + " >/dev/null 2>&1").c_str());
  return rc != -1 && WIFEXITED(rc) && WEXITSTATUS(rc) == 0;
}

/// "" when network namespaces can be created here, else why not (for GTEST_SKIP).
inline std::string netnsUnavailable() {
  if (::geteuid() != 0) return "needs root (ip netns add, veth pairs)";
  if (!run("command -v ip")) return "no 'ip' command (iproute2)";
  if (!run("ip netns list")) return "'ip netns' is unavailable";
  const std::string probe = "passid_probe_" + std::to_string(::getpid());
  if (!run("ip netns add " + probe)) return "'ip netns add' fails here";
  run("ip netns del " + probe);
  return "";
}

/// Two network namespaces joined by a veth pair, 10.<net>.1/24 in A and 10.<net>.2/24 in B,
/// lo up in each. Names are unique per test run (pid); the destructor deletes both
/// namespaces (which removes the veth pair) on every path, also after a failed assertion.
class NetnsPair {
 public:
  explicit NetnsPair(const std::string& tag) {
    const std::string id = std::to_string(::getpid() % 100000);
    a_ = "passid_" + tag + "A" + id;
    b_ = "passid_" + tag + "B" + id;
    veth_a_ = "pvA" + id;  // IFNAMSIZ: at most 15 characters
    veth_b_ = "pvB" + id;
    const int pid = static_cast<int>(::getpid());
    const std::string net =
        "10." + std::to_string(200 + pid % 50) + "." + std::to_string((pid / 50) % 256) + ".";
    ip_a_ = net + "1";
    ip_b_ = net + "2";
    cleanup();  // leftovers of an earlier run with the same pid
    const std::vector<std::string> steps = {
        "ip netns add " + a_,
        "ip netns add " + b_,
        "ip link add " + veth_a_ + " type veth peer name " + veth_b_,
        "ip link set " + veth_a_ + " netns " + a_,
        "ip link set " + veth_b_ + " netns " + b_,
        "ip -n " + a_ + " addr add " + ip_a_ + "/24 dev " + veth_a_,
        "ip -n " + b_ + " addr add " + ip_b_ + "/24 dev " + veth_b_,
        "ip -n " + a_ + " link set lo up",
        "ip -n " + b_ + " link set lo up",
        "ip -n " + a_ + " link set " + veth_a_ + " up",
        "ip -n " + b_ + " link set " + veth_b_ + " up",
    };
    for (const auto& s : steps) {
      if (!run(s)) {
        error_ = "failed: " + s;
        return;
      }
    }
  }
  ~NetnsPair() { cleanup(); }
  NetnsPair(const NetnsPair&) = delete;
  NetnsPair& operator=(const NetnsPair&) = delete;

  const std::string& error() const { return error_; }  ///< "" when set up
  const std::string& a() const { return a_; }
  const std::string& b() const { return b_; }
  const std::string& ipA() const { return ip_a_; }
  const std::string& ipB() const { return ip_b_; }
  const std::string& vethA() const { return veth_a_; }
  const std::string& vethB() const { return veth_b_; }
  /// argv that runs `argv` inside namespace ns.
  static std::vector<std::string> in(const std::string& ns, std::vector<std::string> argv) {
    std::vector<std::string> r = {"/usr/bin/env", "ip", "netns", "exec", ns};
    r.insert(r.end(), argv.begin(), argv.end());
    return r;
  }
  bool setLinkA(bool up) const {
    return run("ip -n " + a_ + " link set " + veth_a_ + (up ? " up" : " down"));
  }

 private:
  void cleanup() {
    run("ip netns del " + a_);
    run("ip netns del " + b_);
    run("ip link del " + veth_a_);  // only when moving it into a namespace failed
  }
  std::string a_, b_, veth_a_, veth_b_, ip_a_, ip_b_, error_;
};

/// The passivity verdicts of a run's summary.json (its monitor.json): the independent check
/// (the plant's energy against the declared budget), the balance against the declared storage
/// and the consistency check all at 0 violations, and the task potential S >= 0.
template <class Json>
void expectPassive(const Json& s) {
  EXPECT_EQ(s["passivity_source"], "monitor.json");
  EXPECT_EQ(s["independent_violations"].template get<long long>(), 0)
      << "margin min " << s["independent_margin_min"];
  EXPECT_GE(s["independent_margin_min"].template get<double>(), 0.0);
  EXPECT_EQ(s["balance_violations"].template get<long long>(), 0)
      << "storage - E_min min " << s["storage_floor_min"];
  EXPECT_EQ(s["consistency_violations"].template get<long long>(), 0);
  EXPECT_GE(s["storage_min"].template get<double>(), 0.0);
  EXPECT_TRUE(s["lambda_kp_min_eig"].is_number());
}

/// The lines of a text file.
inline std::vector<std::string> lines(const std::string& path) {
  std::vector<std::string> r;
  std::ifstream in(path);
  for (std::string l; std::getline(in, l);) r.push_back(l);
  return r;
}

/// How many lines of the file contain `needle`.
inline int countLines(const std::string& path, const std::string& needle) {
  int n = 0;
  for (const auto& l : lines(path))
    if (l.find(needle) != std::string::npos) ++n;
  return n;
}

/// Polls the file every `poll` until more than `already` lines contain `needle`; the wall time
/// it was seen, or nullopt-like Clock::time_point::max() on timeout.
inline Clock::time_point waitForLine(
    const std::string& path, const std::string& needle, int already,
    std::chrono::milliseconds timeout,
    std::chrono::microseconds poll = std::chrono::microseconds(500)) {
  const auto end = Clock::now() + timeout;
  while (Clock::now() < end) {
    if (countLines(path, needle) > already) return Clock::now();
    std::this_thread::sleep_for(poll);
  }
  return Clock::time_point::max();
}

inline double ms(Clock::duration d) {
  return std::chrono::duration<double, std::milli>(d).count();
}

}  // namespace passid::itest
