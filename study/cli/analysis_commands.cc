// `study bench` (optimizer comparison over seeds) and `study plot` (the paper's figures).
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <tuple>

#include "base/config_reader.h"
#include "study/benchmark/bench.h"
#include "study/cli/commands.h"
#include "study/run/gnuplot.h"
#include "study/run/results_writer.h"
#include "study/viewer/best_view.h"
#include "study/walking/plot.h"

namespace walkopt {
namespace {

struct BenchArgs {
  std::string config;
  std::string out;
  std::string threads = "0";
  bool no_plot = false;
  bool quiet = false;
  bool dry_run = false;
  bool resume = false;
};

struct PlotArgs {
  PlotOptions options;
  std::string joints;
  std::string t_from = "0";
  std::string t_to = "3";
  bool no_view = false;
};

double ParseNumberFlag(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) {
    throw ConfigError(flag + ": expected a finite number, got '" + text + "'");
  }
  return v;
}

int ParseThreads(const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0 || v < 0 || v > 1024) {
    throw ConfigError("--threads: expected 0 (all cores) .. 1024, got '" + text + "'");
  }
  return static_cast<int>(v);
}

// Runs are deterministic by seed, so a resumed bench keeps the finished rows of runs.csv;
// bench.yaml (the config as loaded) makes sure they came from the same config.
std::vector<BenchRun> ResumedRuns(const BenchConfig& config, const std::string& out) {
  std::vector<BenchRun> done;
  const std::filesystem::path dir(out);
  if (!std::filesystem::exists(dir / "bench.yaml")) return done;
  std::ifstream in(dir / "bench.yaml");
  const std::string before(std::istreambuf_iterator<char>(in), {});
  if (before != config.fingerprint) {
    throw ConfigError("--resume: " + out + " holds the results of a different config (" + out +
                      "/bench.yaml differs from " + config.file + ")");
  }
  if (std::filesystem::exists(dir / "runs.csv")) done = ReadRunsCsv((dir / "runs.csv").string());
  // The kept runs are not re-run, so their traces can only come from the old traces.csv.
  if (!done.empty() && std::filesystem::exists(dir / "traces.csv")) {
    ReadTracesCsv((dir / "traces.csv").string(), config, done);
  } else if (!done.empty()) {
    std::cerr << "study bench: --resume: no " << out << "/traces.csv, so the " << done.size()
              << " kept runs have no trace rows (nor convergence lines)\n";
  }
  return done;
}

int RunBenchCommand(const BenchArgs& args) {
  const int threads = ParseThreads(args.threads);
  const BenchConfig config = LoadBenchConfig(args.config);
  const std::string out = args.out.empty() ? "results/bench/" + config.name : args.out;
  if (args.dry_run) {  // validated; say what would run
    std::cout << config.file << ": " << config.optimizers.size() << " optimizers x "
              << config.problems.size() << " problems x " << config.seeds.size() << " seeds = "
              << config.optimizers.size() * config.problems.size() * config.seeds.size()
              << " runs of " << config.max_evaluations << " evaluations into " << out << "/\n";
    return 0;
  }
  if (!args.no_plot) GnuplotTerminal(100, 100);  // fail before hours of runs, not after
  const std::filesystem::path dir(out);
  const std::vector<BenchRun> done =
      args.resume ? ResumedRuns(config, out) : std::vector<BenchRun>{};
  std::filesystem::create_directories(dir);
  WriteFileAtomic(dir / "bench.yaml", config.fingerprint);
  const auto start = std::chrono::steady_clock::now();
  // Each run's trace rows, formatted once (on_run is called under RunBench's lock).
  std::map<std::tuple<std::string, std::string, uint64_t>, std::string> trace_rows;
  const std::vector<BenchRun> runs = RunBench(
      config, threads, args.quiet ? nullptr : &std::cerr, done,
      [&](const std::vector<BenchRun>& finished) {
        std::string traces = kTracesCsvHeader;
        for (const BenchRun& r : finished) {
          const auto [it, added] = trace_rows.try_emplace({r.optimizer, r.problem, r.seed});
          if (added) it->second = TraceRows(config, r);
          traces += it->second;
        }
        // traces.csv first, so every run of runs.csv has its trace for --resume.
        WriteFileAtomic(dir / "traces.csv", traces);
        WriteFileAtomic(dir / "runs.csv", RunsCsv(finished));
      });
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  WriteBenchResults(config, runs, out, !args.no_plot);
  std::cout << BenchTableMarkdown(config, SummarizeBench(config, runs)) << "\n"
            << "wrote " << out << "/ (" << runs.size() << " runs in " << FormatDouble(wall)
            << " s wall)\n";
  int failed = 0;
  for (const BenchRun& r : runs) failed += r.stop_reason == StopReason::kFailure;
  if (failed > 0) {
    std::cerr << "study bench: " << failed << " runs failed (see the message column of " << out
              << "/runs.csv)\n";
    return 1;
  }
  return 0;
}

int RunPlotCommand(PlotArgs args) {
  args.options.t_from = ParseNumberFlag("--t-from", args.t_from);
  args.options.t_to = ParseNumberFlag("--t-to", args.t_to);
  std::stringstream joints(args.joints);
  for (std::string j; std::getline(joints, j, ',');) {
    if (!j.empty()) args.options.joints.push_back(j);
  }
  const PlotResult result = PlotStudyResults(args.options);
  for (const std::string& png : result.written) std::cout << png << "\n";
  if (!args.no_view) {
    // Beside the figures, the best individual walking in 3-D.
    const std::string results = args.options.results_dir;
    const std::filesystem::path best = std::filesystem::path(results) / "best.yaml";
    // A test function's best (no problem settings) has no robot to show.
    const bool walking = std::filesystem::exists(best) && YAML::LoadFile(best.string())["problem"];
    if (walking) {
      std::cout << WriteBestView(results, results, 0) << "\n";
    } else if (std::filesystem::exists(best)) {
      std::cerr << "study plot: no view_best.html: " << results
                << " is not a walking study (its best.yaml has no problem settings)\n";
    } else {
      std::cerr << "study plot: no view_best.html: " << results << " has no best.yaml\n";
    }
  }
  // stdout stays a list of PNGs; what was left out goes beside the progress and errors.
  for (const std::string& note : result.skipped) std::cerr << "study plot: " << note << "\n";
  return 0;
}

}  // namespace

void RegisterAnalysisCommands(CLI::App& app, int& exit_code) {
  CLI::App* bench = app.add_subcommand("bench",
                                       "Compare optimizers over problems and seeds (runs.csv, "
                                       "table.md, ECDF and convergence plots)");
  auto b = std::make_shared<BenchArgs>();
  bench->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  bench->add_option("config", b->config, "Bench YAML file")->required();
  bench->add_option("--out", b->out, "Output folder (default results/bench/<bench>)");
  bench->add_option("--threads", b->threads, "Threads, 0 = all cores (default 0)");
  bench->add_flag("--no-plot", b->no_plot,
                  "Skip the ECDF and convergence figures (no gnuplot needed)");
  bench->add_flag("--quiet", b->quiet, "No per-run progress lines");
  bench->add_flag("--dry-run", b->dry_run, "Validate the config, print the plan, run nothing");
  bench->add_flag("--resume", b->resume,
                  "Keep the finished runs of <out>/runs.csv (same config) and run the rest");
  bench->callback([b, &exit_code] { exit_code = RunBenchCommand(*b); });

  CLI::App* plot = app.add_subcommand(
      "plot", "Draw the paper's Figures 11-14 (PNG via gnuplot) from a results folder");
  auto p = std::make_shared<PlotArgs>();
  plot->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  plot->add_option("results", p->options.results_dir, "Results folder of a study")->required();
  plot->add_option("--out", p->options.out_dir, "Output folder (default <results>/plots)");
  plot->add_option("--trace", p->options.trace,
                   "Joint trace CSV (time, one column per joint); default <results>/trace.csv");
  plot->add_option("--compare-trace", p->options.compare_trace,
                   "A second individual's joint trace, overlaid");
  plot->add_option("--trace-label", p->options.trace_label, "Legend of --trace");
  plot->add_option("--compare-label", p->options.compare_label, "Legend of --compare-trace");
  plot->add_option("--joints", p->joints,
                   "Comma-separated joints (default LHipPitch,LKneePitch,LShoulderPitch,LHipRoll)");
  plot->add_option("--t-from", p->t_from, "Start of the joint plot window, s (default 0)");
  plot->add_option("--t-to", p->t_to, "End of the joint plot window, s (default 3)");
  plot->add_flag("--no-view", p->no_view,
                 "Do not write view_best.html (the best individual's 3-D replay)");
  plot->callback([p, &exit_code] { exit_code = RunPlotCommand(*p); });
}

}  // namespace walkopt
