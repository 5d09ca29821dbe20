#ifndef WALKOPT_STUDY_PLOT_H_
#define WALKOPT_STUDY_PLOT_H_

#include <cstdint>
#include <string>
#include <vector>

#include "study/bench_stats.h"

namespace walkopt {

// --- output helpers shared by bench and plot --------------------------------------------------

// (FormatDouble and WriteFileAtomic come from study/results_writer.h.)

// A CSV file read by header name. Handles double-quoted fields; no embedded newlines.
struct CsvTable {
  std::string file;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int Column(const std::string& name) const;  // -1 if absent
  // The first present column of `names`, or -1.
  int FirstColumn(const std::vector<std::string>& names) const;
  // The cell as a number ("inf" and "nan" too); throws ConfigError naming file, line, column.
  double Number(size_t row, int column) const;
};
CsvTable ReadCsv(const std::string& file);  // throws ConfigError naming the file
std::string CsvField(const std::string& text);  // quoted when it holds ',', '"' or a newline

// --- gnuplot ---------------------------------------------------------------------------------

// "set terminal pngcairo ..." (plain `png` when cairo is unavailable). Throws
// std::runtime_error naming the package to install when gnuplot is not on PATH.
std::string GnuplotTerminal(int width, int height);
// Runs gnuplot on a script; throws std::runtime_error with gnuplot's own message on failure.
void RunGnuplot(const std::string& script_path);
// Line colour and dash of the i-th series of a figure.
std::string SeriesStyle(size_t i);
// A single-quoted gnuplot string literal.
std::string GnuplotString(const std::string& text);

// Run-length ECDF figure: fraction of runs at the target against evaluations (log x), one
// step line per series. Writes <dir>/<stem>.dat, <stem>.gp and <stem>.png; returns the PNG.
struct EcdfSeries {
  std::string label;
  std::vector<EcdfPoint> points;
};
std::string PlotEcdf(const std::vector<EcdfSeries>& series, int64_t max_evaluations,
                     const std::string& title, const std::string& dir, const std::string& stem);

// --- study plot ------------------------------------------------------------------------------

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

// The paper's Figures 11-14 from a study's results folder, as far as its files allow. Returns
// the PNGs written; throws ConfigError when the folder holds nothing to plot.
std::vector<std::string> PlotStudyResults(const PlotOptions& options);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_PLOT_H_
