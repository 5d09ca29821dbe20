#include "study/commands.h"

namespace walkopt {

// Placeholder until this command family lands.
void RegisterAnalysisCommands(CLI::App& app, int& exit_code) {
  (void)app;
  (void)exit_code;
}

}  // namespace walkopt
