#include <iostream>

#include <CLI/CLI.hpp>

#include "env/config_reader.h"
#include "study/cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"walkopt study: evolve and evaluate NAO walking gaits in Simbody"};
  app.name("study");
  app.set_version_flag("--version", std::string("walkopt ") + WALKOPT_VERSION);
  app.require_subcommand(1);
  int exit_code = 0;
  walkopt::RegisterStudyCommands(app, exit_code);
  walkopt::RegisterAnalysisCommands(app, exit_code);
  walkopt::RegisterViewCommand(app, exit_code);
  walkopt::RegisterOptimizeCommand(app, exit_code);
  walkopt::RegisterEnvCommands(app, exit_code);
  walkopt::RegisterEnginesCommand(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    // CLI11 returns 0 for --help/--version; any real parse error is bad input (2).
    return code == 0 ? 0 : 2;
  } catch (const walkopt::ConfigError& e) {
    std::cerr << "study: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "study: error: " << e.what() << "\n";
    return 1;
  }
  return exit_code;
}
