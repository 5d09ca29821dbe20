// `study bench` output: runs.csv (written and read back), the results tables and the ECDF
// figures. traces.csv and the convergence figures are in study/benchmark/bench_traces.cc.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "base/config_reader.h"
#include "study/benchmark/bench.h"
#include "study/run/csv_table.h"
#include "study/run/gnuplot.h"
#include "study/run/results_writer.h"

namespace walkopt {
namespace {

std::string Short(double v) {
  if (!std::isfinite(v)) return FormatDouble(v);
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3g", v);
  return buf;
}

std::string ArtText(double art) {
  if (!std::isfinite(art)) return "inf";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.0f", art);
  return buf;
}

}  // namespace

std::string RunsCsv(const std::vector<BenchRun>& runs) {
  // A hypervolume column only when a run has one, so single-objective files stay as they were.
  bool hypervolume = false;
  for (const BenchRun& r : runs) hypervolume = hypervolume || r.hypervolume.has_value();
  std::ostringstream csv;
  csv << "optimizer,problem,dim,seed,best_fitness,evaluations,evals_to_target,stop_reason,"
         "wall_s,message"
      << (hypervolume ? ",hypervolume" : "") << "\n";
  for (const BenchRun& r : runs) {
    csv << CsvField(r.optimizer) << "," << CsvField(r.problem) << "," << r.dimension << ","
        << r.seed << "," << FormatDouble(r.best_fitness) << "," << r.evaluations << ","
        << (r.evals_to_target ? std::to_string(*r.evals_to_target) : "") << ","
        << ToString(r.stop_reason) << "," << FormatDouble(r.wall_seconds) << ","
        << CsvField(r.message);
    if (hypervolume) csv << "," << (r.hypervolume ? FormatDouble(*r.hypervolume) : "");
    csv << "\n";
  }
  return csv.str();
}

std::vector<BenchRun> ReadRunsCsv(const std::string& file) {
  const CsvTable t = ReadCsv(file);
  std::vector<int> c;
  for (const char* name : {"optimizer", "problem", "dim", "seed", "best_fitness", "evaluations",
                           "evals_to_target", "stop_reason", "wall_s", "message"}) {
    c.push_back(t.Column(name));
    if (c.back() < 0) throw ConfigError(file + ": no '" + name + "' column");
  }
  std::vector<BenchRun> runs;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const auto& row = t.rows[i];
    BenchRun r;
    r.optimizer = row[c[0]];
    r.problem = row[c[1]];
    r.dimension = static_cast<int>(t.Number(i, c[2]));
    char* end = nullptr;
    r.seed = std::strtoull(row[c[3]].c_str(), &end, 10);       // exact: seeds exceed 2^53
    if (row[c[3]].empty() || *end != '\0') t.Number(i, c[3]);  // throws, naming the cell
    r.best_fitness = t.Number(i, c[4]);
    r.evaluations = static_cast<int64_t>(t.Number(i, c[5]));
    if (!row[c[6]].empty()) r.evals_to_target = static_cast<int64_t>(t.Number(i, c[6]));
    const auto reason = StopReasonFromString(row[c[7]]);
    if (!reason) {
      throw ConfigError(file + ": line " + std::to_string(i + 2) + ": unknown stop_reason '" +
                        row[c[7]] + "'");
    }
    r.stop_reason = *reason;
    r.wall_seconds = t.Number(i, c[8]);
    r.message = row[c[9]];
    if (const int hv = t.Column("hypervolume"); hv >= 0 && !row[hv].empty()) {
      r.hypervolume = t.Number(i, hv);
    }
    runs.push_back(std::move(r));
  }
  return runs;
}

std::string BenchTableMarkdown(const BenchConfig& config, const std::vector<BenchCell>& cells) {
  std::ostringstream out;
  out << "# Bench `" << config.name << "`\n\n"
      << "Config `" << config.file << "`: " << config.seeds.size() << " seeds, budget "
      << config.max_evaluations << " evaluations per run"
      << (config.stop_at_target ? ", runs stop at the target" : "") << ".\n"
      << "Best fitness at the end of the run: median [q1, q3] over seeds. Success: runs whose "
         "best reached the target. aRT: COCO average running time (evaluations over all runs, "
         "to the target for successes, all spent for failures, per success).\n";
  std::string problem;
  for (const BenchCell& c : cells) {
    if (c.problem != problem) {
      problem = c.problem;
      out << "\n## " << c.problem << " (dimension " << c.dimension << ", target "
          << (c.target ? Short(*c.target) : std::string("none")) << ")\n\n"
          << "| optimizer | median best | q1 | q3 | success | aRT | median wall (s) |\n"
          << "|---|---:|---:|---:|---:|---:|---:|\n";
    }
    out << "| " << c.optimizer << " | " << Short(c.best.median) << " | " << Short(c.best.q1)
        << " | " << Short(c.best.q3) << " | "
        << (c.target ? std::to_string(c.successes) + "/" + std::to_string(c.runs)
                     : std::string("-"))
        << (c.failures ? " (" + std::to_string(c.failures) + " failed)" : std::string()) << " | "
        << (c.target ? ArtText(c.art) : std::string("-")) << " | " << Short(c.median_wall_seconds)
        << " |\n";
  }
  return out.str();
}

std::string PlotEcdf(const std::vector<EcdfSeries>& series, int64_t max_evaluations,
                     const std::string& title, const std::string& dir, const std::string& stem) {
  const std::string terminal = GnuplotTerminal(900, 560);
  std::ostringstream data;
  for (const EcdfSeries& s : series) {
    // Each line starts at 0 and is carried flat to the budget after its last success.
    data << "# " << s.label << "\n1 0\n";
    double last = 0;
    for (const EcdfPoint& p : s.points) {
      data << p.evaluations << " " << FormatDouble(p.fraction) << "\n";
      last = p.fraction;
    }
    data << std::max<int64_t>(max_evaluations, 2) << " " << FormatDouble(last) << "\n\n\n";
  }
  WriteFileAtomic(dir + "/" + stem + ".dat", data.str());

  std::ostringstream gp;
  gp << terminal << "\nset output " << GnuplotString(stem + ".png") << "\n"
     << "set title " << GnuplotString(title) << "\n"
     << "set logscale x\nset xrange [1:" << std::max<int64_t>(max_evaluations, 2) << "]\n"
     << "set yrange [-0.02:1.02]\nset grid\nset key outside right top\n"
     << "set xlabel 'evaluations'\nset ylabel 'fraction of runs that reached the target'\n"
     << "plot";
  for (size_t i = 0; i < series.size(); ++i) {
    gp << (i ? ", \\\n     " : " ") << GnuplotString(stem + ".dat") << " index " << i
       << " using 1:2 with steps lw 2 " << SeriesStyle(i) << " title "
       << GnuplotString(series[i].label);
  }
  if (series.empty()) gp << " 0 notitle";
  gp << "\n";
  const std::string script = dir + "/" + stem + ".gp";
  WriteFileAtomic(script, gp.str());
  RunGnuplot(script);
  return dir + "/" + stem + ".png";
}

std::vector<std::string> WriteBenchResults(const BenchConfig& config,
                                           const std::vector<BenchRun>& runs,
                                           const std::string& dir, bool plot) {
  std::filesystem::create_directories(dir);
  std::vector<std::string> written;
  auto write = [&](const std::string& name, const std::string& text) {
    WriteFileAtomic(dir + "/" + name, text);
    written.push_back(dir + "/" + name);
  };

  // traces.csv first: every run listed in runs.csv then has its trace on disk (for --resume).
  write("traces.csv", TracesCsv(config, runs));
  write("runs.csv", RunsCsv(runs));

  const std::vector<BenchCell> cells = SummarizeBench(config, runs);
  std::ostringstream table;
  table << "problem,dim,target,optimizer,runs,successes,success_rate,best_median,best_q1,"
           "best_q3,art,wall_median_s,failures\n";
  for (const BenchCell& c : cells) {
    table << CsvField(c.problem) << "," << c.dimension << ","
          << (c.target ? FormatDouble(*c.target) : "") << "," << CsvField(c.optimizer) << ","
          << c.runs << "," << c.successes << ","
          << (c.target ? FormatDouble(c.runs ? double(c.successes) / c.runs : 0.0) : "") << ","
          << FormatDouble(c.best.median) << "," << FormatDouble(c.best.q1) << ","
          << FormatDouble(c.best.q3) << "," << (c.target ? FormatDouble(c.art) : "") << ","
          << FormatDouble(c.median_wall_seconds) << "," << c.failures << "\n";
  }
  write("table.csv", table.str());
  write("table.md", BenchTableMarkdown(config, cells));
  if (const std::string hv = HypervolumeTableCsv(config, runs); !hv.empty()) {
    write("table_hypervolume.csv", hv);
    write("table_hypervolume.md", HypervolumeTableMarkdown(config, runs));
  }

  if (!plot) return written;
  for (const BenchProblem& p : config.problems) {
    written.push_back(PlotConvergence(config, p, runs, dir));
  }
  // One ECDF over every problem with a target (as COCO aggregates functions), then one each.
  auto series_for = [&](const std::string& only_problem) {
    std::vector<EcdfSeries> series;
    for (const BenchOptimizer& opt : config.optimizers) {
      std::vector<RunLength> outcomes;
      for (const BenchProblem& p : config.problems) {
        if (!p.target || (!only_problem.empty() && p.label != only_problem)) continue;
        for (const BenchRun& r : runs) {
          if (r.optimizer == opt.label && r.problem == p.label) {
            outcomes.push_back({r.evaluations, r.evals_to_target});
          }
        }
      }
      if (!outcomes.empty()) series.push_back({opt.label, Ecdf(outcomes)});
    }
    return series;
  };
  const auto all = series_for("");
  if (all.empty()) return written;  // no problem has a target: nothing to reach
  written.push_back(PlotEcdf(all, config.max_evaluations,
                             config.name + ": all problems with a target", dir, "ecdf"));
  for (const BenchProblem& p : config.problems) {
    if (!p.target) continue;
    written.push_back(PlotEcdf(series_for(p.label), config.max_evaluations,
                               p.label + " (target " + Short(*p.target) + ")", dir,
                               "ecdf_" + p.label));
  }
  return written;
}

}  // namespace walkopt
