#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "base/config_reader.h"
#include "study/benchmark/bench_jobs.h"
#include "study/cli/commands.h"
#include "study/tasks/cluster.h"
#include "study/walking/episode_requests.h"

namespace {

// CLI11 reports a mistyped command as "A subcommand is required"; name it instead.
std::optional<std::string> UnknownCommandMessage(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return std::nullopt;
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
  const std::string command = argv[1];
  if (std::find(names.begin(), names.end(), command) != names.end()) return std::nullopt;
  const std::string hint = walkopt::SuggestKey(command, names);
  return "unknown command '" + command + "'" +
         (hint.empty() ? std::string() : " (did you mean '" + hint + "'?)");
}

int RunCommand(int argc, char** argv) {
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
    // --help and --version print and succeed; a real parse error is bad input: one line, 2.
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "study: " << UnknownCommandMessage(app, argc, argv).value_or(e.what())
              << " (see study --help)\n";
    return 2;
  } catch (const walkopt::ConfigError& e) {
    std::cerr << "study: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "study: error: " << e.what() << "\n";
    return 1;
  }
  return exit_code;
}

}  // namespace

// Under mpirun, rank 0 runs the command and the other ranks serve its evaluations.
int main(int argc, char** argv) {
  if (const std::optional<std::string> refused = walkopt::cluster::Start(&argc, &argv)) {
    if (!refused->empty()) std::cerr << "study: " << *refused << "\n";
    return 2;
  }
  walkopt::RegisterBenchRequests();
  walkopt::RegisterEpisodeRequests();
  if (walkopt::cluster::Rank() != 0) return walkopt::cluster::Serve();
  const int exit_code = RunCommand(argc, argv);
  if (exit_code == 1 && walkopt::cluster::Size() > 1) {
    // Other ranks may still be busy with a failed run's tasks: end them all.
    walkopt::cluster::Abort(exit_code);
  }
  walkopt::cluster::Stop();
  return exit_code;
}
