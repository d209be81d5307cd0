// echo: a reader whose listener queues JSON lines; the main thread prints and counts them.
#include "passid/cli/echo_command.hpp"

#include <chrono>
#include <condition_variable>
#include <deque>
#include <iostream>
#include <memory>
#include <mutex>

#include "passid/cli/exit_status.hpp"
#include "passid/cli/msg_json.hpp"
#include "passid/dds/command_line.hpp"
#include "passid/dds/reader.hpp"
#include "passid/dds/shutdown_signal.hpp"
#include "passid/dds/topics.hpp"
#include "passid_msgs/EventsPubSubTypes.h"
#include "passid_msgs/ParametersPubSubTypes.h"
#include "passid_msgs/RobotPubSubTypes.h"
#include "passid_msgs/TelemetryPubSubTypes.h"

namespace passid::cli {
namespace {

struct EchoOptions {
  std::string topic;
  int count = 0;         ///< 0: until Ctrl-C
  double timeout = 0.0;  ///< [s] 0: none
  int domain = 0;
  std::string ns = "/talos";
  dds::ParticipantOptions security;  ///< --security, --identity (observer)
};

struct Lines {
  std::mutex mutex;
  std::condition_variable cv;
  std::deque<std::string> queue;
  std::size_t dropped = 0;
  void push(std::string line) {
    {
      std::lock_guard<std::mutex> l(mutex);
      if (queue.size() >= 10000) {
        ++dropped;
        return;
      }
      queue.push_back(std::move(line));
    }
    cv.notify_one();
  }
};

template <class PST>
std::shared_ptr<void> makeReader(dds::Participant& p, const EchoOptions& o, const char* profile,
                                 Lines& lines) {
  return std::make_shared<dds::Reader<PST>>(
      p, o.topic, profile,
      [&lines](const typename PST::type& s, const eprosima::fastdds::dds::SampleInfo&) {
        lines.push(toJson(s).dump());
      });
}

int echo(const EchoOptions& o) {
  namespace t = dds::topics;
  dds::ShutdownSignal::install();
  dds::ParticipantOptions po = o.security;
  po.name = "echo";
  po.domain = o.domain;
  po.ns = o.ns;
  dds::Participant p(po);
  Lines lines;
  std::shared_ptr<void> reader;
  if (o.topic == t::kRobotState)
    reader = makeReader<msg::RobotStatePubSubType>(p, o, t::kRobotStateRecorderProfile, lines);
  else if (o.topic == t::kTankState)
    reader = makeReader<msg::TankStatePubSubType>(p, o, t::kTelemetryProfile, lines);
  else if (o.topic == t::kControllerStatus)
    reader = makeReader<msg::ControllerStatusPubSubType>(p, o, t::kTelemetryProfile, lines);
  else if (o.topic == t::kPassivityReport)
    reader = makeReader<msg::PassivityReportPubSubType>(p, o, t::kPassivityReport, lines);
  else if (o.topic == t::kEvents)
    reader = makeReader<msg::EventPubSubType>(p, o, t::kEvents, lines);
  else if (o.topic == t::kParameterEvent)
    reader = makeReader<msg::ParameterEventPubSubType>(p, o, t::kParameterEvent, lines);
  else {
    std::cerr << "passid: error: echo: topic '" << o.topic
              << "' is not robot_state, tank_state, controller_status, passivity_report, events "
                 "or parameter_event\n";
    return 2;
  }
  const auto end = std::chrono::steady_clock::now() +
                   std::chrono::milliseconds(static_cast<long long>(o.timeout * 1000.0));
  int printed = 0;
  while (o.count == 0 || printed < o.count) {
    if (dds::ShutdownSignal::requested()) break;
    if (o.timeout > 0.0 && std::chrono::steady_clock::now() >= end) break;
    std::deque<std::string> batch;
    {
      std::unique_lock<std::mutex> l(lines.mutex);
      lines.cv.wait_for(l, std::chrono::milliseconds(100), [&] { return !lines.queue.empty(); });
      batch.swap(lines.queue);
    }
    for (const std::string& line : batch) {
      std::cout << line << '\n';
      if (o.count != 0 && ++printed >= o.count) break;
    }
    std::cout.flush();
  }
  reader.reset();
  if (lines.dropped != 0) std::cerr << "passid: echo: " << lines.dropped << " samples skipped\n";
  return (o.count != 0 && printed < o.count) ? 4 : 0;
}

}  // namespace

void addEchoCommand(CLI::App& app) {
  auto o = std::make_shared<EchoOptions>();
  CLI::App* cmd = app.add_subcommand("echo", "Print a topic's samples, one JSON line each");
  cmd->add_option("topic", o->topic,
                  "robot_state | tank_state | controller_status | passivity_report | events | "
                  "parameter_event")
      ->required();
  cmd->add_option("--count", o->count, "stop after N samples (0: until Ctrl-C)");
  cmd->add_option("--timeout", o->timeout, "stop after this many seconds (0: never)");
  cmd->add_option("--domain", o->domain, "DDS domain id")->capture_default_str();
  cmd->add_option("--namespace", o->ns, "topic namespace")->capture_default_str();
  dds::addToolSecurityOptions(*cmd, o->security, "observer");
  cmd->callback([o] {
    if (const int code = echo(*o); code != 0) throw ExitStatus{code};
  });
}

}  // namespace passid::cli
