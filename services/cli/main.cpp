// The `passid` command-line tool: one entry point for the project's commands.
#include <CLI/CLI.hpp>
#include <iostream>

#include "passid/cli/echo_command.hpp"
#include "passid/cli/exit_status.hpp"
#include "passid/cli/json_io.hpp"
#include "passid/cli/model_command.hpp"
#include "passid/cli/param_command.hpp"
#include "passid/cli/run_command.hpp"
#include "passid/cli/security_command.hpp"
#include "passid/cli/topics_command.hpp"
#include "passid/dynamics/model.hpp"
#include "passid/view/view_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"passid: passive whole-body control of the TALOS humanoid"};
  app.set_version_flag("--version", std::string("passid ") + PASSID_VERSION);
  app.require_subcommand(1);
  passid::cli::addModelCommand(app);
  passid::cli::addTopicsCommand(app);
  passid::cli::addEchoCommand(app);
  passid::cli::addParamCommand(app);
  passid::cli::addArmCommands(app);
  passid::cli::addRunCommand(app);
  passid::cli::addSecurityCommand(app);
  passid::view::addViewCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const passid::dynamics::ModelError& e) {  // bad input: 2, as for a scenario
    std::cerr << "passid: error: " << e.what() << "\n";
    return 2;
  } catch (const passid::cli::InputError& e) {
    std::cerr << "passid: error: " << e.what() << "\n";
    return 2;
  } catch (const passid::cli::ExitStatus& e) {
    return e.code;
  } catch (const std::exception& e) {
    std::cerr << "passid: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
