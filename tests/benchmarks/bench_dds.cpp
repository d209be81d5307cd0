// DDS round trip between two processes (or two participants of one): RobotState out, the
// JointCommand answering it back (to its arrival in the listener), at 1 kHz over the default
// localhost profile (best-effort as configured for the 1 kHz topics), unsecured or with
// DDS-Security (authenticated, access-controlled, encrypted).
#include <benchmark/benchmark.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <fastrtps/attributes/LibrarySettingsAttributes.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include "passid/cli/security_command.hpp"
#include "passid/dds/participant.hpp"
#include "passid/dds/reader.hpp"
#include "passid/dds/shutdown_signal.hpp"
#include "passid/dds/topics.hpp"
#include "passid/dds/writer.hpp"
#include "passid_msgs/RobotPubSubTypes.h"

extern char** environ;

namespace pd = passid::dds;
namespace pm = passid::msg;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kDomain = 140;

// security_dir "": unsecured; else the participant has that identity of the directory
pd::ParticipantOptions options(const char* name, const std::string& security_dir = "",
                               const char* identity = "") {
  pd::ParticipantOptions o;
  o.name = name;
  o.domain = kDomain;
  o.security_dir = security_dir;
  o.identity = identity;
  return o;
}

// The responder: answers every state with a command of the same seq, from the listener.
class Echo {
 public:
  explicit Echo(const std::string& security_dir = "")
      : p_(options("bench_echo", security_dir, "controller")),
        command_(p_, pd::topics::kJointCommand, pd::topics::kJointCommand),
        state_(
            p_, pd::topics::kRobotState, pd::topics::kRobotState,
            [this](const pm::RobotState& s, const eprosima::fastdds::dds::SampleInfo&) {
              c_.seq(s.seq());
              c_.t(s.t());
              for (int i = 0; i < 32; ++i)
                c_.tau()[static_cast<size_t>(i)] = -s.q()[static_cast<size_t>(i)];
              command_.write(c_);
            },
            true) {
    c_.nj(32);
  }

 private:
  pd::Participant p_;
  pd::Writer<pm::JointCommandPubSubType> command_;
  pm::JointCommand c_;
  pd::Reader<pm::RobotStatePubSubType> state_;
};

// The other process of BM_DdsRoundTrip.
int runEcho(const std::string& security_dir) {
  pd::ShutdownSignal::install();
  Echo echo(security_dir);
  while (!pd::ShutdownSignal::waitFor(std::chrono::milliseconds(100))) {
  }
  return 0;
}

std::string g_self;

// 1 kHz round trips against a responder (another process or this one): counters median_us,
// p99_us, max_us, lost (no answer in 50 ms).
void measureRoundTrips(benchmark::State& st, const std::string& security_dir = "") {
  pd::Participant p(options("bench_loop", security_dir, "sim"));
  std::mutex m;
  std::condition_variable cv;
  uint64_t answered = ~0ULL;
  Clock::time_point arrived{};
  // The round trip ends where the command arrives, in the listener: that is where the
  // lockstep sim steps the plant (sim_component.cpp); the wake-up of this waiting thread,
  // which only paces the loop, is not part of it.
  pd::Reader<pm::JointCommandPubSubType> command(
      p, pd::topics::kJointCommand, pd::topics::kJointCommand,
      [&](const pm::JointCommand& c, const eprosima::fastdds::dds::SampleInfo&) {
        const auto now = Clock::now();
        std::lock_guard<std::mutex> l(m);
        answered = c.seq();
        arrived = now;
        cv.notify_one();
      });
  pd::Writer<pm::RobotStatePubSubType> state(p, pd::topics::kRobotState, pd::topics::kRobotState);
  if (!state.waitForReaders(1, std::chrono::seconds(20)) ||
      !command.waitForWriters(1, std::chrono::seconds(20))) {
    st.SkipWithError("the responder did not match");
    return;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // reader side matched too
  pm::RobotState s;
  s.nj(32);
  std::vector<double> rtt;
  rtt.reserve(200000);
  uint64_t seq = 0;
  long lost = 0;
  auto next = Clock::now();
  for (auto _ : st) {
    next += std::chrono::milliseconds(1);  // 1 kHz, as the control loop
    std::this_thread::sleep_until(next);
    ++seq;
    s.seq(seq);
    s.q()[0] = static_cast<double>(seq);
    const auto t0 = Clock::now();
    state.write(s);
    std::unique_lock<std::mutex> l(m);
    if (!cv.wait_for(l, std::chrono::milliseconds(50), [&] { return answered == seq; })) {
      ++lost;
      continue;
    }
    rtt.push_back(std::chrono::duration<double, std::micro>(arrived - t0).count());
    st.SetIterationTime(rtt.back() * 1e-6);
  }
  std::sort(rtt.begin(), rtt.end());
  if (!rtt.empty()) {
    st.counters["median_us"] = rtt[rtt.size() / 2];
    st.counters["p99_us"] = rtt[std::min(rtt.size() - 1, rtt.size() * 99 / 100)];
    st.counters["max_us"] = rtt.back();
  }
  st.counters["lost"] = static_cast<double>(lost);
}

// The round trips against an echo process (security_dir "": unsecured).
void roundTripsWithAnEchoProcess(benchmark::State& st, const std::string& security_dir) {
  pid_t child = -1;
  std::vector<const char*> argv{g_self.c_str(), "--echo"};
  if (!security_dir.empty()) argv.push_back(security_dir.c_str());
  argv.push_back(nullptr);
  if (posix_spawn(&child, g_self.c_str(), nullptr, nullptr, const_cast<char**>(argv.data()),
                  environ) != 0) {
    st.SkipWithError("cannot spawn the echo process");
    return;
  }
  measureRoundTrips(st, security_dir);
  kill(child, SIGTERM);
  int status = 0;
  waitpid(child, &status, 0);
}

void BM_DdsRoundTrip(benchmark::State& st) {
  roundTripsWithAnEchoProcess(st, "");
}
// 5,000 round trips per repetition at 1 kHz: 5 s each.
BENCHMARK(BM_DdsRoundTrip)->Iterations(5000)->UseManualTime()->Unit(benchmark::kMicrosecond);

// The same with DDS-Security on (a directory of `passid security init`, made once): the loop as
// the sim identity, the echo as the controller; every sample encrypted (AES-GCM) and signed.
std::string g_security_dir;  // made by the first BM_DdsRoundTripSecure, removed by main

void BM_DdsRoundTripSecure(benchmark::State& st) {
  if (g_security_dir.empty()) {
    g_security_dir = "/tmp/passid_bench_security_" + std::to_string(::getpid());
    passid::cli::securityInit(g_security_dir, true, 2);
  }
  roundTripsWithAnEchoProcess(st, g_security_dir);
}
BENCHMARK(BM_DdsRoundTripSecure)->Iterations(5000)->UseManualTime()->Unit(benchmark::kMicrosecond);

// The same with the responder on its own participant in this process, as in passid-container:
// /0 with Fast DDS's intra-process delivery off (shared memory and loopback UDP between the
// participants), /1 with it on (synchronous delivery in the writer's call, the container's
// setting: services/README.md, "Composed mode").
void BM_DdsRoundTripComposed(benchmark::State& st) {
  eprosima::fastrtps::LibrarySettingsAttributes library;
  library.intraprocess_delivery = st.range(0) == 1 ? eprosima::fastrtps::INTRAPROCESS_FULL
                                                   : eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(library);
  {
    Echo echo;
    measureRoundTrips(st);
  }
  library.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_FULL;  // Fast DDS's default
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(library);
}
BENCHMARK(BM_DdsRoundTripComposed)
    ->Arg(0)
    ->Arg(1)
    ->Iterations(5000)
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--echo") == 0) return runEcho(i + 1 < argc ? argv[i + 1] : "");
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  g_self = std::string(buf, n > 0 ? static_cast<size_t>(n) : 0);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (!g_security_dir.empty()) std::filesystem::remove_all(g_security_dir);
  return 0;
}
