// passid view [RUN_DIR]: starts the live or replay view, prints the page's address, serves until
// SIGINT or SIGTERM.
#include "passid/view/view_command.hpp"

#include <chrono>
#include <iostream>
#include <optional>
#include <thread>

#include "passid/config/paths.hpp"
#include "passid/dds/command_line.hpp"
#include "passid/dds/shutdown_signal.hpp"
#include "passid/view/live_view.hpp"
#include "passid/view/replay_view.hpp"

namespace passid::view {

std::string defaultWebDir() {
  const std::string installed = config::installedDataDir();
  return installed.empty() ? std::string(PASSID_VIEW_BUILD_WEB_DIR) : installed + "/view";
}

void addViewCommand(CLI::App& app) {
  struct Options {
    LiveViewOptions live;
    WebServerOptions server;
    std::string run_dir;
  };
  auto o = std::make_shared<Options>();
  o->live.dds.domain = 0;
  auto* cmd = app.add_subcommand(
      "view",
      "a web page of a live system (the domain's topics) or, given RUN_DIR, a replay of a run "
      "folder: the robot in 3D, the tank and the passivity margin as strip charts, the events, "
      "the gains (services/view/README.md)");
  cmd->add_option("RUN_DIR", o->run_dir, "a run folder (the one with topics/): replay it");
  cmd->add_option("--domain", o->live.dds.domain, "DDS domain id")->capture_default_str();
  cmd->add_option("--namespace", o->live.dds.ns, "topic namespace")->capture_default_str();
  cmd->add_option("--address", o->server.address,
                  "address to listen on (loopback unless you want other machines to see it)")
      ->capture_default_str();
  cmd->add_option("--port", o->server.port, "TCP port of the page (0: any free one)")
      ->capture_default_str();
  cmd->add_option("--web-dir", o->server.static_dir,
                  "the built page (default: " + defaultWebDir() + ")");
  cmd->add_option("--plot-hz", o->live.rates.plot_hz, "strip-chart rows per second")
      ->check(CLI::Range(1.0, 1000.0))
      ->capture_default_str();
  cmd->add_option("--pose-hz", o->live.rates.pose_hz, "robot poses per second")
      ->check(CLI::Range(1.0, 240.0))
      ->capture_default_str();
  cmd->add_option("--scenario", o->live.scenario_file,
                  "draw this scenario's world boxes (sim.bodies: the force scenario's block) while "
                  "they are in the world (a replay takes the scenario of its summary.json)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--hand-task", o->live.hand_task,
                  "the task whose reference position is drawn as the hand's target")
      ->capture_default_str();
  dds::addToolSecurityOptions(*cmd, o->live.dds, "operator");
  cmd->callback([o] {
    if (o->server.static_dir.empty()) o->server.static_dir = defaultWebDir();
    dds::ShutdownSignal::install();
    std::optional<LiveView> live;
    std::optional<ReplayView> replay;
    unsigned short port = 0;
    std::string what;
    if (o->run_dir.empty()) {
      live.emplace(o->live, o->server);
      port = live->port();
      what = "live, domain " + std::to_string(o->live.dds.domain) + " " + o->live.dds.ns;
    } else {
      replay.emplace(o->run_dir, o->live.rates, o->server);
      port = replay->port();
      what = "replay of " + o->run_dir;
    }
    std::cout << "passid view: http://" << o->server.address << ":" << port << "/ (" << what
              << "); Ctrl-C ends it" << std::endl;
    while (!dds::ShutdownSignal::waitFor(std::chrono::milliseconds(500))) {
    }
  });
}

}  // namespace passid::view
