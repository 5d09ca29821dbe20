#ifndef WALKOPT_STUDY_WALKING_PLOT_H_
#define WALKOPT_STUDY_WALKING_PLOT_H_

#include <string>
#include <vector>

namespace walkopt {

// `study plot`. The CSV reader is in study/run/csv_table.h, the gnuplot helpers in
// study/run/gnuplot.h.

struct PlotOptions {
  std::string results_dir;
  std::string out_dir;        // default <results_dir>/plots
  std::string trace;          // joint-angle trace CSV (time, then one column per joint)
  std::string compare_trace;  // a second individual's trace, overlaid
  std::string trace_label = "best";
  std::string compare_label = "compare";
  std::vector<std::string> joints;  // default: LHipPitch, LKneePitch, LShoulderPitch, LHipRoll
  double t_from = 0;
  double t_to = 3;  // seconds of trace shown: the ramp-in and a few steady cycles
};

struct PlotResult {
  std::vector<std::string> written;  // the PNGs
  std::vector<std::string> skipped;  // one sentence per figure not drawn, saying why
};

// The paper's Figures 11-14 from a study's results folder, as far as its files allow. Throws
// ConfigError when the folder holds nothing to plot.
PlotResult PlotStudyResults(const PlotOptions& options);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_WALKING_PLOT_H_
