// `study bench` convergence output: traces.csv (every run's best-so-far, written and read back
// for --resume) and the per-problem convergence figures drawn from it.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <tuple>
#include <utility>

#include "base/config_reader.h"
#include "study/benchmark/bench.h"
#include "study/run/csv_table.h"
#include "study/run/gnuplot.h"
#include "study/run/results_writer.h"

namespace walkopt {
namespace {

// Grid points of the convergence figures; the budget is always one of them.
constexpr int kGridPoints = 60;

const BenchProblem* FindProblem(const BenchConfig& config, const std::string& label) {
  for (const BenchProblem& p : config.problems) {
    if (p.label == label) return &p;
  }
  return nullptr;
}

Sense SenseOf(const BenchConfig& config, const std::string& label) {
  const BenchProblem* p = FindProblem(config, label);
  return p ? p->problem->sense() : Sense::kMinimize;
}

uint64_t ParseSeed(const CsvTable& t, size_t row, int column) {
  const std::string& text = t.rows[row][column];
  char* end = nullptr;
  const uint64_t seed = std::strtoull(text.c_str(), &end, 10);  // exact: seeds exceed 2^53
  if (text.empty() || *end != '\0') t.Number(row, column);      // throws, naming the cell
  return seed;
}

}  // namespace

std::string TraceRows(const BenchConfig& config, const BenchRun& run) {
  const Sense sense = SenseOf(config, run.problem);
  const std::string head =
      CsvField(run.optimizer) + "," + CsvField(run.problem) + "," + std::to_string(run.seed) + ",";
  std::string rows;
  for (const TracePoint& p : run.trace) {
    rows += head + std::to_string(p.evaluation) + "," +
            FormatDouble(FitnessFromObjective(sense, p.best)) + "\n";
  }
  return rows;
}

std::string TracesCsv(const BenchConfig& config, const std::vector<BenchRun>& runs) {
  std::string csv = kTracesCsvHeader;
  for (const BenchRun& r : runs) csv += TraceRows(config, r);
  return csv;
}

int ReadTracesCsv(const std::string& file, const BenchConfig& config, std::vector<BenchRun>& runs) {
  const CsvTable t = ReadCsv(file);
  std::vector<int> c;
  for (const char* name : {"optimizer", "problem", "seed", "evaluation", "best_fitness"}) {
    c.push_back(t.Column(name));
    if (c.back() < 0) throw ConfigError(file + ": no '" + name + "' column");
  }
  using Key = std::tuple<std::string, std::string, uint64_t>;
  std::map<Key, std::vector<TracePoint>> traces;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const auto& row = t.rows[i];
    std::vector<TracePoint>& trace = traces[{row[c[0]], row[c[1]], ParseSeed(t, i, c[2])}];
    const double evaluation = t.Number(i, c[3]);
    if (evaluation < 1 || (!trace.empty() && evaluation <= trace.back().evaluation)) {
      throw ConfigError(file + ": line " + std::to_string(i + 2) +
                        ": evaluations must increase from 1 within a run");
    }
    trace.push_back({static_cast<int64_t>(evaluation),
                     MinimizedObjective(SenseOf(config, row[c[1]]), t.Number(i, c[4]))});
  }
  int found = 0;
  for (BenchRun& r : runs) {
    const auto it = traces.find({r.optimizer, r.problem, r.seed});
    if (it == traces.end()) continue;
    r.trace = std::move(it->second);
    ++found;
  }
  return found;
}

namespace {

// The convergence figure's .dat blocks (per optimizer: median line, then its min..max band)
// and what the script needs to know of them.
struct ConvergenceData {
  std::string text;
  std::vector<std::pair<size_t, std::string>> series;  // optimizer index (its colour), label
  bool all_positive = true;                            // every plotted value (and target) > 0
};

ConvergenceData ConvergenceBlocks(const BenchConfig& config, const BenchProblem& problem,
                                  const std::vector<BenchRun>& runs,
                                  const std::vector<int64_t>& grid) {
  const Sense sense = problem.problem->sense();
  ConvergenceData out;
  std::ostringstream data;
  out.all_positive = !problem.target || *problem.target > 0;
  for (size_t o = 0; o < config.optimizers.size(); ++o) {
    const BenchOptimizer& opt = config.optimizers[o];
    std::vector<std::vector<TracePoint>> traces;
    for (const BenchRun& r : runs) {
      if (r.optimizer != opt.label || r.problem != problem.label) continue;
      // In the problem's sense, so the figure reads like runs.csv (median is sense-neutral).
      std::vector<TracePoint> trace = r.trace;
      for (TracePoint& p : trace) p.best = FitnessFromObjective(sense, p.best);
      traces.push_back(std::move(trace));
    }
    std::vector<ConvergencePoint> points;
    for (const ConvergencePoint& p : Convergence(traces, grid)) {
      // gnuplot cannot draw an infinite fitness; the line starts where values are finite.
      if (!std::isfinite(p.median) || !std::isfinite(p.min) || !std::isfinite(p.max)) continue;
      out.all_positive = out.all_positive && p.min > 0;
      points.push_back(p);
    }
    // Optimizers without a point (every run failed) get no blocks: gnuplot's index counts
    // only non-empty data sets.
    if (points.empty()) continue;
    data << "# " << opt.label << ": evaluation median min max runs\n";
    for (const ConvergencePoint& p : points) {
      data << p.evaluation << " " << FormatDouble(p.median) << " " << FormatDouble(p.min) << " "
           << FormatDouble(p.max) << " " << p.runs << "\n";
    }
    // filledcurves joins its points by straight lines: the band gets the steps' corners.
    data << "\n\n# " << opt.label << ": min..max band as steps: evaluation min max\n";
    for (size_t i = 0; i < points.size(); ++i) {
      const std::string band = FormatDouble(points[i].min) + " " + FormatDouble(points[i].max);
      data << points[i].evaluation << " " << band << "\n";
      if (i + 1 < points.size()) data << points[i + 1].evaluation << " " << band << "\n";
    }
    data << "\n\n";
    out.series.emplace_back(o, opt.label);
  }
  out.text = data.str();
  return out;
}

// The plot command's items: per series its band and median line, then the target.
std::string ConvergencePlots(const BenchProblem& problem, const ConvergenceData& data,
                             const std::string& stem) {
  std::string plots;
  auto add = [&plots](const std::string& item) {
    plots += (plots.empty() ? " " : ", \\\n     ") + item;
  };
  for (size_t i = 0; i < data.series.size(); ++i) {
    const std::string style = SeriesStyle(data.series[i].first);
    const std::string colour = style.substr(0, style.find(" dt"));
    const std::string index = GnuplotString(stem + ".dat") + " index ";
    // The band has no key entry: the median line names the optimizer.
    add(index + std::to_string(2 * i + 1) + " using 1:2:3 with filledcurves " + colour +
        " notitle");
    add(index + std::to_string(2 * i) + " using 1:2 with steps lw 2 " + style + " title " +
        GnuplotString(data.series[i].second));
  }
  if (problem.target) {
    add(FormatDouble(*problem.target) + " with lines dt 2 lw 1 lc rgb 'black' title " +
        GnuplotString("target " + FormatDouble(*problem.target)));
  }
  return plots.empty() ? " 0 notitle" : plots;
}

}  // namespace

std::string PlotConvergence(const BenchConfig& config, const BenchProblem& problem,
                            const std::vector<BenchRun>& runs, const std::string& dir) {
  const std::string stem = "convergence_" + problem.label;
  const int64_t budget = std::max<int64_t>(config.max_evaluations, 2);
  const ConvergenceData data =
      ConvergenceBlocks(config, problem, runs, LogEvaluationGrid(budget, kGridPoints));
  WriteFileAtomic(dir + "/" + stem + ".dat", data.text);

  const bool minimise = problem.problem->sense() == Sense::kMinimize;
  std::ostringstream gp;
  gp << GnuplotTerminal(900, 560) << "\nset output " << GnuplotString(stem + ".png") << "\n"
     << "set title "
     << GnuplotString(problem.label + ": median best-so-far over " +
                      std::to_string(config.seeds.size()) +
                      (config.seeds.size() == 1 ? " seed" : " seeds") + " (band: min..max)")
     << "\nset logscale x\nset xrange [1:" << budget << "]\n"
     << (minimise && data.all_positive && !data.series.empty()
             ? "set logscale y\nset format y '%.0e'\n"
             : "")
     // Margins keep a target at the edge of the data off the frame.
     << "set offsets 0, 0, graph 0.05, graph 0.05\n"
     << "set grid\nset key outside right top\nset xlabel 'evaluations'\n"
     << "set ylabel "
     << GnuplotString(minimise ? "best fitness (minimised)" : "best fitness (maximised)")
     << "\nset style fill transparent solid 0.15 noborder\n";
  gp << "plot" << ConvergencePlots(problem, data, stem) << "\n";
  const std::string script = dir + "/" + stem + ".gp";
  WriteFileAtomic(script, gp.str());
  RunGnuplot(script);
  return dir + "/" + stem + ".png";
}

}  // namespace walkopt
