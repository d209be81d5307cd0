// The `passid` command-line tool: one entry point for the project's commands.
#include <CLI/CLI.hpp>
#include <iostream>

#include "json_io.hpp"
#include "model_command.hpp"
#include "passid/dynamics/model.hpp"

int main(int argc, char** argv) {
  CLI::App app{"passid: passive whole-body control of the TALOS humanoid"};
  app.require_subcommand(1);
  passid::cli::addModelCommand(app);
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
  }
  return 0;
}
