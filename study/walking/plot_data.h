// What `study plot` reads from a results folder, kept apart from the gnuplot scripts that
// draw it (study/walking/plot.cc). Internal to study plot.
#ifndef WALKOPT_STUDY_WALKING_PLOT_DATA_H_
#define WALKOPT_STUDY_WALKING_PLOT_DATA_H_

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "study/run/statistics.h"
#include "study/walking/plot.h"

namespace walkopt::plot_internal {

using Points = std::vector<std::pair<double, double>>;

struct Line {
  std::string label;
  double key = 0;  // generation, for the colour scale
  Points xy;
};

struct Trace {
  std::string file;
  std::string label;
  std::vector<std::vector<double>> rows;  // time, then the selected joints
};

// One row of long_runs.csv (`study check`'s long test).
struct LongRun {
  int run = 0;
  double distance_m = 0;
  int fell = -1;  // 1 fell, 0 did not, -1 not recorded
};

struct FigureData {
  std::vector<std::pair<double, BoxStats>> boxes;  // Figure 11, by generation
  std::string boxes_source;
  std::string score_label = "fitness";
  std::vector<Line> generations;  // Figure 12
  std::vector<Line> long_runs;    // Figure 13, trajectories from long_run_*.csv
  bool has_long_runs_csv = false;
  std::vector<LongRun> long_distances;  // Figure 13, distance per run from long_runs.csv
  std::vector<std::string> joints;
  std::vector<Trace> traces;  // Figure 14
};

// Reads every figure's data from options.results_dir (and the trace flags), so bad input
// is found before anything is written. `out` (absolute) is skipped when looking for files.
// Throws ConfigError naming the file and what is wrong with it.
FigureData LoadFigureData(const PlotOptions& options, const std::filesystem::path& out);

}  // namespace walkopt::plot_internal

#endif  // WALKOPT_STUDY_WALKING_PLOT_DATA_H_
