#ifndef WALKOPT_STUDY_WALKING_PARETO_PLOT_H_
#define WALKOPT_STUDY_WALKING_PARETO_PLOT_H_

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace walkopt {

// A multi-objective study's figures for `study plot`, from pareto.csv and hypervolume.csv.
struct FrontFigureData {
  std::vector<std::string> objectives;           // pareto.csv's objective columns
  std::vector<std::vector<double>> first, last;  // objectives of the first/last front
  long long first_generation = 0, last_generation = 0;
  std::vector<std::pair<double, double>> hypervolume;  // (evaluations, hypervolume)
  // pareto_rescored.csv (`study front-rescore`), when present: the members' objectives on
  // unseen runs, and each named gait's (label, objectives).
  std::vector<std::vector<double>> rescored;
  std::vector<std::pair<std::string, std::vector<double>>> gaits;
};

// Reads the folder's front files; empty data when it has none. Throws ConfigError naming the
// file for a malformed one.
FrontFigureData LoadFrontFigureData(const std::filesystem::path& dir);
// pareto_front.png (two objectives: the first and the final generation's fronts, the rescored
// members and the gaits when the folder has them) and hypervolume.png; returns the PNGs written.
std::vector<std::string> PlotFrontFigures(const std::filesystem::path& out,
                                          const FrontFigureData& data);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_WALKING_PARETO_PLOT_H_
