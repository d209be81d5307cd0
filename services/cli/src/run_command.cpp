// runCommand: validate, record, spawn the services, watch, stop them, summarise, plot.
#include "passid/cli/run_command.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "passid/cli/child_process.hpp"
#include "passid/cli/exit_status.hpp"
#include "passid/cli/plot_runner.hpp"
#include "passid/cli/recorder.hpp"
#include "passid/cli/run_folder.hpp"
#include "passid/cli/run_summary.hpp"
#include "passid/dds/shutdown_signal.hpp"
#include "passid/inprocess/run_inprocess.hpp"
#include "passid/scenario/scenario.hpp"
#include "passid/sim_bridge/plant.hpp"
#include "passid/sim_bridge/scenario_plant_config.hpp"

namespace passid::cli {
namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

struct Outcome {
  int code = 0;
  json summary;
};

/// Stops every child on the way out, also when an exception unwinds the run.
struct ChildGroup {
  std::vector<std::unique_ptr<ChildProcess>> children;
  ~ChildGroup() { stop(); }
  std::vector<std::string> stop() {
    std::vector<ChildProcess*> raw;
    for (auto& c : children) raw.push_back(c.get());
    return stopAll(raw);
  }
};

/// Every file the services will read, and every override, checked before any service starts:
/// the scenario, the plant file and the robot's URDF (the plant is built), the controller file
/// (the control cycle is built) and the plan (the planner's work is done once here).
scenario::Scenario validate(const std::string& path, const std::vector<std::string>& sets) {
  if (!fs::exists(path)) throw scenario::ScenarioError(path + ": no such scenario file");
  // a message that names its file or its --set already says where; others get the scenario's
  auto where = [&](const std::string& what) {
    const bool named = what.rfind("--set ", 0) == 0 || what.rfind('/', 0) == 0 ||
                       what.find(path) != std::string::npos;
    return named ? what : path + ": " + what;
  };
  try {
    scenario::Scenario s = scenario::loadScenario(path, sets);
    sim_bridge::Plant plant(sim_bridge::scenarioPlantConfig(s));
    inprocess::prepare(s, plant);
    return s;
  } catch (const std::exception& e) {
    throw scenario::ScenarioError(where(e.what()));
  }
}

std::vector<std::string> serviceArgs(const std::string& exe, const RunOptions& o,
                                     const std::string& scenario_file,
                                     const std::vector<std::string>& sets) {
  std::vector<std::string> a{
      exe, "--config", scenario_file, "--domain", std::to_string(o.domain), "--namespace", o.ns};
  if (!o.security_dir.empty()) a.insert(a.end(), {"--security", o.security_dir});
  for (const auto& s : sets) {
    a.push_back("--set");
    a.push_back(s);
  }
  return a;
}

void printProgress(const RecorderProgress& p) {
  if (!p.any_state) {
    std::fprintf(stderr, "\rwaiting for the first robot_state ...   ");
  } else {
    const double rtf = p.wall_time > 0.0 ? p.sim_time / p.wall_time : 0.0;
    std::fprintf(stderr, "\rt = %8.3f s   real-time factor %5.2f   E_tank %7.4f J   ", p.sim_time,
                 rtf, p.tank_energy);
  }
  std::fflush(stderr);
}

Outcome runOnce(const RunOptions& o, const scenario::Scenario& scenario,
                const std::vector<std::string>& sets, const std::string& dir) {
  makeRunFolder(dir);
  const std::string self = selfDirectory();
  struct Service {
    std::string name, exe;
    std::vector<std::string> extra;
  };
  std::vector<Service> services{
      {"monitor", "passid-monitor", {"--summary", (fs::path(dir) / "monitor.json").string()}},
      {"planner", "passid-planner", {}},
      {"controller", "passid-controller", {}},
      {"sim",
       "passid-sim",
       {"--mode", o.mode, "--wait-for", "monitor,planner,controller,recorder"}}};
  // a run arms its plant at the start unless asked not to (then: passid arm)
  if (!o.disarmed) services.back().extra.push_back("--start-armed");
  // the control loop's two processes: real-time priority and CPUs (services/README.md)
  const long cpus = std::max(1L, sysconf(_SC_NPROCESSORS_ONLN));
  for (Service& s : services) {
    if (s.name != "sim" && s.name != "controller") continue;
    if (o.rt_priority > 0)
      s.extra.insert(s.extra.end(), {"--rt-priority", std::to_string(o.rt_priority)});
    if (o.pin)
      s.extra.insert(s.extra.end(), {"--cpus", s.name == "sim" ? "0" : std::to_string(cpus - 1)});
  }
  if (o.composed) {
    // one process, the components in the same order (the sim last, waiting for the others)
    Service container{"container", "passid-container", {}};
    for (std::size_t i = 0; i < services.size(); ++i) {
      if (i > 0) container.extra.push_back(":");
      container.extra.push_back(services[i].name);
      std::vector<std::string> a = serviceArgs("", o, scenario.file, sets);
      container.extra.insert(container.extra.end(), a.begin() + 1, a.end());
      container.extra.insert(container.extra.end(), services[i].extra.begin(),
                             services[i].extra.end());
    }
    services = {container};
  }
  for (Service& s : services) {
    const std::string path = findExecutable(s.exe, self);
    if (path.empty()) {
      std::cerr << "passid: error: the service executable " << s.exe << " is neither in " << self
                << " nor on PATH (build it: ninja -C build " << s.exe << ")\n";
      return {1, nullptr};
    }
    s.exe = path;
  }

  dds::ParticipantOptions dds_options;
  dds_options.name = "recorder";
  // every sample matters here: the deep socket buffers (config/dds/passid_profiles.xml)
  dds_options.participant_profile = "passid_localhost_telemetry";
  dds_options.domain = o.domain;
  dds_options.ns = o.ns;
  dds_options.security_dir = o.security_dir;
  dds_options.identity = "operator";  // its ready event is the operator's (dds/security.cpp)
  Recorder recorder(dds_options, (fs::path(dir) / "topics").string());

  ChildGroup group;
  for (const Service& s : services) {
    std::vector<std::string> argv =
        o.composed ? std::vector<std::string>{s.exe} : serviceArgs(s.exe, o, scenario.file, sets);
    argv.insert(argv.end(), s.extra.begin(), s.extra.end());
    group.children.push_back(std::make_unique<ChildProcess>(
        s.name, argv, (fs::path(dir) / "logs" / (s.name + ".log")).string()));
  }
  if (!o.quiet)
    std::cerr << "passid: " << scenario.name << " (" << scenario.mode << ", " << o.mode << ") -> "
              << dir << "\n";

  std::string end_reason;
  int code = 0;
  const auto start = Clock::now();
  // progress is sim time moving on: a lockstep sim re-sending its state to a stopped controller
  // is no progress
  auto last_print = start, last_progress_wall = start;
  double last_sim_time = -1.0;
  while (end_reason.empty()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(recorder.readyOnceMatched() ? 50 : 5));
    const RecorderProgress p = recorder.progress();
    const auto now = Clock::now();
    if (p.any_state && p.sim_time > last_sim_time) {
      last_sim_time = p.sim_time;
      last_progress_wall = now;
    }
    if (const std::string e = recorder.writeError(); !e.empty()) {
      end_reason = "write_error";
      code = 1;
      std::cerr << "\npassid: error: the run folder cannot be written: " << e
                << "; stopping the run (incomplete)\n";
    } else if (dds::ShutdownSignal::requested()) {
      end_reason = "interrupted";
      code = 130;
    } else if (recorder.scenarioEnded()) {
      end_reason = "scenario_end";
    } else if (recorder.fellAt() >= 0.0 && p.sim_time >= recorder.fellAt() + 1.0) {
      end_reason = "fell";
    } else if (std::chrono::duration<double>(now - last_progress_wall).count() > o.stall_timeout) {
      end_reason = "stalled";
      std::cerr << "\npassid: error: no progress in sim time for " << o.stall_timeout << " s"
                << (p.any_state ? " (last robot_state at t = " + std::to_string(p.sim_time) + " s)"
                                : " (no robot_state)")
                << "\n";
      code = 1;
    } else {
      for (auto& c : group.children)
        if (c->poll()) {
          // the sim exits right after its scenario_end event: give the event a moment
          std::this_thread::sleep_for(std::chrono::milliseconds(300));
          if (recorder.scenarioEnded()) {
            end_reason = "scenario_end";
            break;
          }
          end_reason = c->name() + " exited";
          code = 1;
          std::cerr << "\npassid: error: " << c->name() << " stopped on its own ("
                    << c->describeExit() << "); the end of " << c->logPath() << ":\n"
                    << fileTail(c->logPath(), 15);
          break;
        }
    }
    if (!o.quiet && now - last_print >= std::chrono::seconds(1)) {
      printProgress(p);
      last_print = now;
    }
  }
  if (!o.quiet) {
    printProgress(recorder.progress());
    std::cerr << "\npassid: " << end_reason << "; stopping the services\n";
  }
  for (const std::string& name : group.stop())
    std::cerr << "passid: warning: " << name << " did not stop within 5 s of SIGINT: killed\n";
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const RecordedRun run = recorder.finish();

  Outcome out;
  out.code = code;
  out.summary = summaryJson(scenario, run, (fs::path(dir) / "monitor.json").string(), end_reason);
  out.summary["run_folder"] = fs::absolute(dir).string();
  try {
    writeJsonFile((fs::path(dir) / "summary.json").string(), out.summary);
  } catch (const std::exception& e) {  // the figures still reach the terminal
    std::cerr << "passid: error: " << e.what() << "\n";
    out.code = 1;
  }
  std::cout << describeSummary(out.summary);
  const std::string warning = makePlots(dir);
  if (warning.empty())
    std::cout << "plots: " << fs::absolute(fs::path(dir) / "plots").string() << "\n";
  else
    std::cerr << "passid: warning: " << warning << "\n";
  std::cout << "summary: " << fs::absolute(fs::path(dir) / "summary.json").string() << "\n";
  if (out.summary.value("dropped_samples", 0) != 0)
    std::cerr << "passid: warning: " << out.summary["dropped_samples"]
              << " samples were dropped (see summary.json topics)\n";
  return out;
}

}  // namespace

int runCommand(const RunOptions& o) {
  std::vector<std::string> passive_sets = o.sets, classic_sets = o.sets;
  passive_sets.push_back("controller.mode=passive");
  classic_sets.push_back("controller.mode=classic");
  scenario::Scenario scenario, classic;
  try {
    scenario = validate(o.scenario, o.compare ? passive_sets : o.sets);
    if (o.compare) classic = validate(o.scenario, classic_sets);
  } catch (const scenario::ScenarioError& e) {
    std::cerr << "passid: error: " << e.what() << "\n";
    return 2;
  }
  if (o.composed && (o.rt_priority > 0 || o.pin)) {
    std::cerr << "passid: error: --rt-priority and --pin set the scheduling of the sim's and the "
                 "controller's own processes; --composed runs them in one (services/README.md)\n";
    return 2;
  }
  if (o.check) {
    std::cout << scenario.file << ": valid (scenario, plant, robot, controller, plan)\n";
    return 0;
  }
  dds::ShutdownSignal::install();
  const std::string dir = o.out.empty() ? defaultRunDirectory(scenario.name) : o.out;
  try {
    if (!o.compare) return runOnce(o, scenario, o.sets, dir).code;
    const Outcome p = runOnce(o, scenario, passive_sets, (fs::path(dir) / "passive").string());
    if (p.code != 0 && p.summary.is_null()) return p.code;
    if (dds::ShutdownSignal::requested()) return 130;
    const Outcome c = runOnce(o, classic, classic_sets, (fs::path(dir) / "classic").string());
    if (!p.summary.is_null() && !c.summary.is_null()) {
      const json cmp = compareJson(p.summary, c.summary);
      writeJsonFile((fs::path(dir) / "summary.json").string(), cmp);
      std::cout << describeComparison(cmp)
                << "summary: " << fs::absolute(fs::path(dir) / "summary.json").string() << "\n"
                << "plots: " << fs::absolute(fs::path(dir) / "passive" / "plots").string() << " "
                << fs::absolute(fs::path(dir) / "classic" / "plots").string() << "\n";
    }
    return p.code != 0 ? p.code : c.code;
  } catch (const std::exception& e) {
    std::cerr << "passid: error: " << e.what() << "\n";
    return 1;
  }
}

void addRunCommand(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand(
      "run", "Run a scenario over the DDS services and write a run folder (topics, logs, plots)");
  run->add_option("scenario", o->scenario, "scenario YAML (config/scenarios/*.yaml)")->required();
  run->add_option("--set", o->sets,
                  "override key.path=value (repeatable; passed to every service)");
  run->add_option("--out", o->out, "run folder (default runs/<scenario>-<UTC time>)");
  run->add_flag("--compare", o->compare,
                "run passive then classic into DIR/passive and DIR/classic, compare them");
  run->add_option("--mode", o->mode, "the sim's clock")
      ->check(CLI::IsMember({"lockstep", "realtime"}))
      ->capture_default_str();
  run->add_option("--domain", o->domain, "DDS domain id")->capture_default_str();
  run->add_option("--namespace", o->ns, "topic namespace")->capture_default_str();
  run->add_flag("--quiet", o->quiet, "no progress line");
  run->add_flag("--check", o->check,
                "validate the scenario, every file it names and the overrides, then exit (0 or 2)");
  run->add_option("--rt-priority", o->rt_priority,
                  "SCHED_FIFO priority 1..99 of the sim and the controller (0: default)")
      ->check(CLI::Range(0, 99))
      ->capture_default_str();
  run->add_flag("--pin", o->pin, "the sim on the first CPU, the controller on the last");
  run->add_flag("--composed", o->composed,
                "the four components in one passid-container process (services/README.md)");
  run->add_flag("--disarmed", o->disarmed,
                "real time: the plant holds damping until `passid arm` (default: armed at start)");
  run->add_option("--security", o->security_dir,
                  "DDS-Security on, with the files of `passid security init DIR` (default: off)")
      ->check(CLI::ExistingDirectory);
  run->add_option("--stall-timeout", o->stall_timeout,
                  "s of wall time without progress in sim time before the run is abandoned")
      ->capture_default_str();
  run->callback([o] {
    if (const int code = runCommand(*o); code != 0) throw ExitStatus{code};
  });
}

}  // namespace passid::cli
