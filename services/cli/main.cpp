// The `passid` command-line tool: one entry point for the project's commands.
#include <CLI/CLI.hpp>
#include <iostream>

#include "exit_status.hpp"
#include "json_io.hpp"
#include "model_command.hpp"
#ifdef PASSID_CLI_DDS
#include "echo_command.hpp"
#include "param_command.hpp"
#include "topics_command.hpp"
#endif
#ifdef PASSID_CLI_RUN
#include "run_command.hpp"
#endif
#include "passid/dynamics/model.hpp"

int main(int argc, char** argv) {
  CLI::App app{"passid: passive whole-body control of the TALOS humanoid"};
  app.require_subcommand(1);
  passid::cli::addModelCommand(app);
#ifdef PASSID_CLI_DDS
  passid::cli::addTopicsCommand(app);
  passid::cli::addEchoCommand(app);
  passid::cli::addParamCommand(app);
#endif
#ifdef PASSID_CLI_RUN
  passid::cli::addRunCommand(app);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const passid::dynamics::ModelError& e) {
    std::cerr << "passid: error: " << e.what() << "\n";
    return 1;
  } catch (const passid::cli::InputError& e) {
    std::cerr << "passid: error: " << e.what() << "\n";
    return 1;
  } catch (const passid::cli::ExitStatus& e) {
    return e.code;
  } catch (const std::exception& e) {
    std::cerr << "passid: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
