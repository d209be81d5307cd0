// passid-container: any set of the four components in one process (composed mode,
// services/README.md).
#include <CLI/CLI.hpp>

#include <chrono>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <fastrtps/attributes/LibrarySettingsAttributes.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include "passid/controller/controller_component.hpp"
#include "passid/dds/command_line.hpp"
#include "passid/dds/shutdown_signal.hpp"
#include "passid/passivity_monitor/monitor_component.hpp"
#include "passid/planner_bridge/planner_component.hpp"
#include "passid/sim_bridge/sim_component.hpp"

namespace {

namespace sim_bridge = passid::sim_bridge;
namespace controller = passid::controller;
namespace passivity_monitor = passid::passivity_monitor;
namespace planner_bridge = passid::planner_bridge;

const char* kUsage =
    "usage: passid-container NAME [OPTIONS...] [: NAME [OPTIONS...]]...\n"
    "  NAME: sim, controller, monitor or planner; each with the options of its own executable\n"
    "  (passid-NAME --help), started together and stopped in the reverse order.\n"
    "  The process ends when a component stops on its own (the sim at the scenario's end) or on\n"
    "  SIGINT / SIGTERM.\n";

// --rt-priority and --cpus set a whole process's scheduling: in a container they would apply
// to every component at once, so they are refused (run such components as their own services).
bool schedulingRefused(const passid::dds::ComponentOptions& o, const std::string& name, int& code) {
  if (o.scheduling.rt_priority == 0 && o.scheduling.cpus.empty()) return false;
  std::cerr << "passid-container: " << name
            << ": --rt-priority and --cpus set a whole process's scheduling; run this component as "
               "passid-"
            << name << " for them\n";
  code = 2;
  return true;
}

// One component of type C from its options type O (added to app by addOptions, then parsed).
template <class C, class O, class Parse>
std::unique_ptr<passid::dds::Component> make(CLI::App& app, void (*addOptions)(CLI::App&, O&),
                                             Parse& parse, const std::string& name, int& code) {
  O o;
  addOptions(app, o);
  if (!parse() || schedulingRefused(o.common, name, code)) return nullptr;
  return std::make_unique<C>(o);
}

// Parses one component's options (argv[0] is its name) and builds it; nullptr after an error
// (printed), or with help shown (`help` set).
std::unique_ptr<passid::dds::Component> build(std::vector<std::string> args, bool& help,
                                              int& code) {
  const std::string name = args.front();
  CLI::App app{"passid-container: " + name};
  app.name(name);
  std::vector<std::string> reversed(args.rbegin(), args.rend() - 1);  // CLI11 parses reversed
  auto parse = [&]() -> bool {
    try {
      app.parse(reversed);
      return true;
    } catch (const CLI::ParseError& e) {
      code = app.exit(e);
      help = e.get_exit_code() == 0;
      return false;
    }
  };
  if (name == "sim")
    return make<sim_bridge::SimComponent>(app, &sim_bridge::addSimOptions, parse, name, code);
  if (name == "controller")
    return make<controller::ControllerComponent>(app, &controller::addControllerOptions, parse,
                                                 name, code);
  if (name == "monitor")
    return make<passivity_monitor::MonitorComponent>(app, &passivity_monitor::addMonitorOptions,
                                                     parse, name, code);
  if (name == "planner")
    return make<planner_bridge::PlannerComponent>(app, &planner_bridge::addPlannerOptions, parse,
                                                  name, code);
  std::cerr << "passid-container: unknown component '" << name
            << "' (sim, controller, monitor, planner)\n"
            << kUsage;
  code = 2;
  return nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::vector<std::string>> groups(1);
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == ":") {
      groups.emplace_back();
    } else if (groups.back().empty() && (a == "-h" || a == "--help")) {
      std::cout << kUsage;
      return 0;
    } else {
      groups.back().push_back(a);
    }
  }
  std::vector<std::unique_ptr<passid::dds::Component>> components;
  for (auto& g : groups) {
    if (g.empty()) {
      std::cerr << "passid-container: an empty component (two ':' in a row, or none given)\n"
                << kUsage;
      return 2;
    }
    bool help = false;
    int code = 0;
    auto c = build(g, help, code);
    if (!c) return help ? 0 : (code != 0 ? code : 2);
    components.push_back(std::move(c));
  }
  // Fast DDS delivers between the endpoints of one process synchronously, in the writer's call
  // (intra-process delivery, its default): a lockstep cycle is then one thread's call chain,
  // state -> controller -> command -> sim, with no wake-up; the sim takes a command delivered
  // inside its own state write once the write returns (SimComponent::lockstepStep).
  eprosima::fastrtps::LibrarySettingsAttributes library;
  library.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_FULL;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(library);
  passid::dds::ShutdownSignal::install();
  // Started together, each on its own thread, as separate processes would be: a component may
  // wait in its start for another (the sim for the others' readiness, the planner for the
  // robot's description).
  std::vector<char> started(components.size(), 0);
  {
    std::vector<std::thread> threads;
    for (std::size_t i = 0; i < components.size(); ++i)
      threads.emplace_back([&, i] { started[i] = components[i]->start() ? 1 : 0; });
    for (auto& t : threads) t.join();
  }
  bool ok = true;
  for (char s : started) ok = ok && s;
  while (ok && !passid::dds::ShutdownSignal::waitFor(std::chrono::milliseconds(100))) {
    bool all = true;
    for (auto& c : components) all = c->step() && all;
    if (!all) break;  // one stopped on its own: the process ends, as that process would
  }
  for (std::size_t i = components.size(); i-- > 0;)
    if (started[i]) ok = components[i]->stop() && ok;
  return ok ? 0 : 1;
}
