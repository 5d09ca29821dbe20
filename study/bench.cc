#include "study/bench.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <ostream>
#include <set>
#include <sstream>
#include <thread>

#include "env/config_reader.h"
#include "optimizers/registry.h"
#include "problems/registry.h"
#include "study/config.h"
#include "study/csv_table.h"
#include "study/gnuplot.h"
#include "study/parallel_evaluator.h"
#include "study/problem_objective.h"
#include "study/results_writer.h"

namespace walkopt {
namespace {

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string WithSuggestion(const std::string& what, const std::string& name,
                           const std::vector<std::string>& candidates) {
  const std::string s = SuggestKey(name, candidates);
  return s.empty() ? what : what + " (did you mean '" + s + "'?)";
}

std::vector<uint64_t> ReadSeeds(const ConfigReader& root) {
  if (!root.Has("seeds")) root.Fail("seeds", "required: a count (seeds 1..n) or a list");
  root.Allow("seeds");
  const YAML::Node node = root.node()["seeds"];
  std::vector<uint64_t> seeds;
  if (node.IsScalar()) {
    const int64_t count = root.GetInt("seeds", 0);
    if (count < 1 || count > 100000) root.Fail("seeds", "a count must be 1 .. 100000");
    for (int64_t s = 1; s <= count; ++s) seeds.push_back(static_cast<uint64_t>(s));
    return seeds;
  }
  if (!node.IsSequence() || node.size() == 0) {
    root.Fail("seeds", "expected a count or a non-empty list of seeds");
  }
  for (size_t i = 0; i < node.size(); ++i) {
    int64_t s = -1;
    if (!node[i].IsScalar() || !YAML::convert<int64_t>::decode(node[i], s) || s < 0) {
      root.Fail("seeds[" + std::to_string(i) + "]", "expected an integer >= 0");
    }
    if (std::find(seeds.begin(), seeds.end(), static_cast<uint64_t>(s)) != seeds.end()) {
      root.Fail("seeds[" + std::to_string(i) + "]", "duplicate seed " + std::to_string(s));
    }
    seeds.push_back(static_cast<uint64_t>(s));
  }
  return seeds;
}

// A list of mappings (or plain names, for optimizers) under `key`, one reader per entry.
std::vector<ConfigReader> ReadEntries(const ConfigReader& root, const std::string& key) {
  if (!root.Has(key)) root.Fail(key, "required list is missing");
  root.Allow(key);
  const YAML::Node node = root.node()[key];
  if (!node.IsSequence() || node.size() == 0) root.Fail(key, "expected a non-empty list");
  std::vector<ConfigReader> entries;
  for (size_t i = 0; i < node.size(); ++i) {
    YAML::Node entry = node[i];
    const std::string path = root.KeyPath(key) + "[" + std::to_string(i) + "]";
    if (key == "optimizers" && entry.IsScalar()) {
      YAML::Node map(YAML::NodeType::Map);
      map["name"] = entry.Scalar();
      entry = map;
    }
    if (!entry.IsMap()) throw ConfigError(root.file() + ": " + path + ": expected a mapping");
    entries.emplace_back(entry, root.file(), path);
  }
  return entries;
}

BenchOptimizer ReadOptimizer(const ConfigReader& entry) {
  BenchOptimizer opt;
  opt.name = entry.RequireString("name");
  opt.label = entry.GetString("label", opt.name);
  const ConfigReader params = entry.Child("params");
  opt.params = YamlToJson(params.node());
  if (opt.params.is_null()) opt.params = nlohmann::json::object();
  entry.CheckNoUnknownKeys();
  const std::vector<std::string> names = OptimizerNames();
  if (!Contains(names, opt.name)) {
    entry.Fail("name", WithSuggestion("unknown optimizer '" + opt.name + "'", opt.name, names));
  }
  try {
    MakeOptimizer(opt.name, opt.params);
  } catch (const OptimizerConfigError& e) {
    if (e.key().empty()) entry.Fail("name", e.what());
    params.Fail(e.key(), e.what());
  } catch (const std::exception& e) {
    entry.Fail("params", e.what());
  }
  return opt;
}

BenchProblem ReadProblem(const ConfigReader& entry) {
  BenchProblem p;
  if (entry.Has("target")) p.target = entry.GetDouble("target", 0);
  const std::string label = entry.GetString("label", "");
  try {
    p.problem = MakeProblem(entry);
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    entry.Fail("type", e.what());
  }
  entry.CheckNoUnknownKeys();
  p.label = label.empty() ? p.problem->Name() : label;
  // The label names the problem's ECDF file.
  if (!std::all_of(p.label.begin(), p.label.end(), [](unsigned char c) {
        return std::isalnum(c) || c == '_' || c == '-' || c == '.';
      })) {
    entry.Fail("label", "must be letters, digits, '_', '-' or '.', got '" + p.label + "'");
  }
  return p;
}

}  // namespace

TracedRun RunTraced(const Problem& problem, Optimizer& optimizer, uint64_t seed,
                    const Budget& budget, int threads) {
  optimizer.Initialize(Bounds{problem.Lower(), problem.Upper()}, seed);
  std::unique_ptr<ParallelEvaluator> evaluator;
  {
    // Bench runs share one prototype; cloning it (YAML settings included) is kept serial as
    // it is not known to be thread-safe.
    static std::mutex clone_mutex;
    std::lock_guard<std::mutex> lock(clone_mutex);
    evaluator = std::make_unique<ParallelEvaluator>(problem, threads);
  }
  ProblemObjective objective(*evaluator, seed);
  TracedRun run;
  // Every evaluation is seen here, in order, so evaluations-to-target is exact whether the
  // optimizer asks batches or owns its loop (an Observer only sees whole generations).
  int64_t count = 0, batches = 0;
  objective.set_on_batch([&](const std::vector<EvaluatedPoint>& points) {
    ++batches;
    for (const EvaluatedPoint& p : points) {
      ++count;
      const double f = MinimizedObjective(problem.sense(), p.record.fitness);
      if (std::isnan(f) || (!run.trace.empty() && f >= run.trace.back().best)) continue;
      run.trace.push_back({count, f});
      run.best = BestRecord{batches, p};
    }
  });
  run.result = optimizer.Minimize(objective, budget, nullptr);
  run.result.seed = seed;
  run.best_fitness = FitnessFromObjective(problem.sense(), run.result.best_objective);
  return run;
}

nlohmann::json RunSummaryJson(const TracedRun& run, const Problem& problem, int threads) {
  nlohmann::json out = SummaryJson("", run.result, run.result.seed, threads, problem, run.best);
  out.erase("study");
  out["dimension"] = problem.Dimension();
  if (out["best"].is_null()) out["best"] = nlohmann::json::object();
  // The optimizer's own best (what it reports) is the one to show, as a plain vector.
  out["best"]["fitness"] = std::isfinite(run.best_fitness) ? nlohmann::json(run.best_fitness)
                                                           : nlohmann::json(nullptr);
  out["best"]["x"] = run.result.best_x;
  return out;
}

BenchConfig LoadBenchConfig(const std::string& file) {
  const ConfigReader root = ConfigReader::FromFile(file);
  BenchConfig config;
  config.file = file;
  config.name = root.RequireString("bench");
  const bool valid_name =
      std::all_of(config.name.begin(), config.name.end(), [](unsigned char c) {
        return std::isalnum(c) || c == '_' || c == '-' || c == '.';
      });
  if (config.name.empty() || !valid_name || config.name[0] == '.') {
    root.Fail("bench", "name must be letters, digits, '_', '-' or '.', got '" + config.name + "'");
  }
  config.seeds = ReadSeeds(root);

  const ConfigReader budget = root.Child("budget");
  config.max_evaluations = budget.GetInt("max_evaluations", 0);
  config.stop_at_target = budget.GetBool("stop_at_target", false);
  budget.CheckNoUnknownKeys();
  if (config.max_evaluations < 1) budget.Fail("max_evaluations", "required, must be >= 1");

  std::set<std::string> labels;
  for (const ConfigReader& entry : ReadEntries(root, "optimizers")) {
    config.optimizers.push_back(ReadOptimizer(entry));
    if (!labels.insert(config.optimizers.back().label).second) {
      entry.Fail("label", "duplicate optimizer '" + config.optimizers.back().label +
                              "': give each entry a distinct label");
    }
  }
  labels.clear();
  for (const ConfigReader& entry : ReadEntries(root, "problems")) {
    config.problems.push_back(ReadProblem(entry));
    if (!labels.insert(config.problems.back().label).second) {
      entry.Fail("label", "duplicate problem '" + config.problems.back().label +
                              "': give each entry a distinct label");
    }
  }
  root.CheckNoUnknownKeys();
  config.fingerprint = YAML::Dump(root.node()) + "\n";
  return config;
}

std::vector<BenchRun> RunBench(const BenchConfig& config, int threads, std::ostream* log,
                               const std::vector<BenchRun>& done_before,
                               const BenchCheckpointFn& on_run) {
  auto key = [](const std::string& optimizer, const std::string& problem, uint64_t seed) {
    return optimizer + "\n" + problem + "\n" + std::to_string(seed);
  };
  std::map<std::string, const BenchRun*> previous;
  for (const BenchRun& r : done_before) previous[key(r.optimizer, r.problem, r.seed)] = &r;
  struct Job {
    size_t problem, optimizer;
    uint64_t seed;
  };
  std::vector<Job> jobs;
  for (size_t p = 0; p < config.problems.size(); ++p) {
    for (size_t o = 0; o < config.optimizers.size(); ++o) {
      for (uint64_t seed : config.seeds) jobs.push_back({p, o, seed});
    }
  }
  const int total_threads = ResolveThreads(threads);
  const int run_threads = static_cast<int>(std::min<size_t>(total_threads, jobs.size()));
  // Left-over cores evaluate inside the runs (a long walking bench with few runs).
  const int eval_threads = std::max(1, total_threads / std::max(1, run_threads));

  std::vector<BenchRun> rows(jobs.size());
  std::vector<bool> finished(jobs.size(), false);
  size_t done = 0;
  for (size_t i = 0; i < jobs.size(); ++i) {
    const auto it = previous.find(key(config.optimizers[jobs[i].optimizer].label,
                                      config.problems[jobs[i].problem].label, jobs[i].seed));
    if (it == previous.end()) continue;
    rows[i] = *it->second;
    finished[i] = true;
    ++done;
  }
  if (log && done > 0) *log << "resuming: " << done << " of " << jobs.size() << " runs done\n";
  auto finished_rows = [&] {
    std::vector<BenchRun> out;
    for (size_t i = 0; i < rows.size(); ++i) {
      if (finished[i]) out.push_back(rows[i]);
    }
    return out;
  };
  std::atomic<size_t> next{0};
  std::mutex mutex;  // guards rows, finished, done and the log
  auto work = [&] {
    for (size_t i = next.fetch_add(1); i < jobs.size(); i = next.fetch_add(1)) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (finished[i]) continue;
      }
      const Job& job = jobs[i];
      const BenchProblem& problem = config.problems[job.problem];
      const BenchOptimizer& spec = config.optimizers[job.optimizer];
      BenchRun row;  // filled here, stored under the lock: on_run reads all rows
      row.optimizer = spec.label;
      row.problem = problem.label;
      row.dimension = problem.problem->Dimension();
      row.seed = job.seed;
      Budget budget;
      budget.max_evaluations = config.max_evaluations;
      std::optional<double> objective_target;
      if (problem.target) {
        objective_target = MinimizedObjective(problem.problem->sense(), *problem.target);
      }
      if (config.stop_at_target) budget.target = objective_target;
      try {
        std::unique_ptr<Optimizer> optimizer = MakeOptimizer(spec.name, spec.params);
        TracedRun run = RunTraced(*problem.problem, *optimizer, job.seed, budget, eval_threads);
        row.best_fitness = run.best_fitness;
        row.evaluations = run.result.evaluations;
        row.stop_reason = run.result.stop_reason;
        row.wall_seconds = run.result.wall_seconds;
        row.message = run.result.message;
        if (objective_target) row.evals_to_target = EvaluationsToTarget(run.trace, *objective_target);
        row.trace = std::move(run.trace);
      } catch (const std::exception& e) {
        row.stop_reason = StopReason::kFailure;
        row.message = e.what();
        row.best_fitness = problem.problem->WorstFitness();
      }
      std::lock_guard<std::mutex> lock(mutex);
      rows[i] = std::move(row);
      finished[i] = true;
      ++done;
      if (on_run) on_run(finished_rows());
      if (log) {
        const BenchRun& r = rows[i];
        *log << "[" << done << "/" << jobs.size() << "] " << r.optimizer << " on " << r.problem
             << " seed " << r.seed << ": best " << r.best_fitness << " after " << r.evaluations
             << " evaluations (" << ToString(r.stop_reason) << ", " << r.wall_seconds << " s)\n"
             << std::flush;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < run_threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  return rows;
}

std::vector<BenchCell> SummarizeBench(const BenchConfig& config,
                                      const std::vector<BenchRun>& runs) {
  std::vector<BenchCell> cells;
  for (const BenchProblem& problem : config.problems) {
    for (const BenchOptimizer& opt : config.optimizers) {
      BenchCell cell;
      cell.optimizer = opt.label;
      cell.problem = problem.label;
      cell.dimension = problem.problem->Dimension();
      cell.target = problem.target;
      std::vector<double> best, wall;
      std::vector<RunLength> outcomes;
      for (const BenchRun& run : runs) {
        if (run.optimizer != opt.label || run.problem != problem.label) continue;
        ++cell.runs;
        if (run.evals_to_target) ++cell.successes;
        if (run.stop_reason == StopReason::kFailure) ++cell.failures;
        best.push_back(run.best_fitness);
        wall.push_back(run.wall_seconds);
        outcomes.push_back({run.evaluations, run.evals_to_target});
      }
      cell.best = ComputeQuartiles(best);
      cell.art = AverageRunningTime(outcomes);
      cell.median_wall_seconds = Median(wall);
      cells.push_back(cell);
    }
  }
  return cells;
}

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
  std::ostringstream csv;
  csv << "optimizer,problem,dim,seed,best_fitness,evaluations,evals_to_target,stop_reason,"
         "wall_s,message\n";
  for (const BenchRun& r : runs) {
    csv << CsvField(r.optimizer) << "," << CsvField(r.problem) << "," << r.dimension << ","
        << r.seed << "," << FormatDouble(r.best_fitness) << "," << r.evaluations << ","
        << (r.evals_to_target ? std::to_string(*r.evals_to_target) : "") << ","
        << ToString(r.stop_reason) << "," << FormatDouble(r.wall_seconds) << ","
        << CsvField(r.message) << "\n";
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
    r.seed = std::strtoull(row[c[3]].c_str(), &end, 10);  // exact: seeds exceed 2^53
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
        << (c.failures ? " (" + std::to_string(c.failures) + " failed)" : std::string())
        << " | " << (c.target ? ArtText(c.art) : std::string("-")) << " | "
        << Short(c.median_wall_seconds) << " |\n";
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
       << " using 1:2 with steps lw 2 " << SeriesStyle(i)
       << " title " << GnuplotString(series[i].label);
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

  if (!plot) return written;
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
