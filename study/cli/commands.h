#ifndef WALKOPT_STUDY_CLI_COMMANDS_H_
#define WALKOPT_STUDY_CLI_COMMANDS_H_

#include <CLI/CLI.hpp>

namespace walkopt {

// Each sub-command family registers itself on the app; the callback sets the exit code.
// Exit codes: 0 success, 1 run failure, 2 bad input (config, file, flags).
void RegisterEnvCommands(CLI::App& app, int& exit_code);       // study env info|bench
void RegisterOptimizeCommand(CLI::App& app, int& exit_code);   // study optimize
void RegisterStudyCommands(CLI::App& app, int& exit_code);     // run, validate, replay, check
void RegisterAnalysisCommands(CLI::App& app, int& exit_code);  // bench, plot
void RegisterViewCommand(CLI::App& app, int& exit_code);       // view
void RegisterEnginesCommand(CLI::App& app, int& exit_code);    // engines

}  // namespace walkopt

#endif  // WALKOPT_STUDY_CLI_COMMANDS_H_
