// study run | validate | replay | check.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "base/config_reader.h"
#include "study/cli/commands.h"
#include "study/run/config.h"
#include "study/run/results_writer.h"
#include "study/run/runner.h"
#include "study/viewer/best_view.h"
#include "study/walking/check.h"
#include "study/walking/course_runs.h"
#include "study/walking/course_set.h"
#include "study/walking/course_set_check.h"
#include "study/walking/front_rescore.h"
#include "study/walking/replay.h"
#include "study/walking/rescore.h"
#include "study/walking/trajectory_recorder.h"

namespace walkopt {
namespace {

struct RunFlags {
  std::string config;
  int threads = -1;  // -1: the file's value
  std::string out;
  std::optional<uint64_t> seed;
  bool resume = false;
  int eval_delay_ms = 0;
  std::vector<std::string> settings;
};

StudyOverrides Overrides(const RunFlags& f) {
  StudyOverrides o;
  if (f.threads >= 0) o.threads = f.threads;
  if (!f.out.empty()) o.output = f.out;
  o.seed = f.seed;
  o.settings = f.settings;
  return o;
}

// The config's `rescore:` step. A resumed, already finished study is rescored only if it has
// not been yet, so `--resume` stays cheap.
void RescoreFinishedStudy(const StudyConfig& config, const RunOutcome& outcome) {
  if (outcome.already_finished &&
      std::filesystem::exists(std::filesystem::path(config.output) / "rescore.json")) {
    return;
  }
  RescoreOptions options;
  options.top = config.rescore->top;
  options.runs = config.rescore->runs;
  options.threads = config.threads;
  std::cerr << "rescore: walking the " << options.top << " best distinct evaluations "
            << options.runs << " times each on unseen seeds...\n";
  const RescoreReport report = RunRescore(config.output, options);
  WriteRescoreFiles(report, config.output);
  std::cerr << RescoreSummaryLine(report) << "\n";
}

void RegisterRun(CLI::App& app, int& exit_code) {
  auto flags = std::make_shared<RunFlags>();
  CLI::App* run = app.add_subcommand("run", "Run a study described by a YAML file");
  run->add_option("config", flags->config, "Study YAML file")->required();
  run->add_option("--threads", flags->threads, "Worker threads (0 = all cores)")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--out", flags->out, "Results folder (default: the file's output)");
  run->add_option("--seed", flags->seed, "Seed (replaces the file's)")
      ->check(CLI::NonNegativeNumber);
  run->add_flag("--resume", flags->resume, "Continue from the folder's last checkpoint");
  run->add_option("--set", flags->settings,
                  "KEY=VALUE inside the study's problem, e.g. env.engine=bullet (repeatable; "
                  "recorded in config.yaml)")
      ->allow_extra_args(false);
  run->add_option("--debug-eval-delay-ms", flags->eval_delay_ms,
                  "Debug: sleep this long in every evaluation (kill/resume tests)")
      ->group("");  // hidden: a test aid, not a study setting
  run->callback([flags, &exit_code] {
    const StudyConfig config = LoadStudyConfig(flags->config, Overrides(*flags));
    RunOptions options;
    options.resume = flags->resume;
    options.eval_delay_ms = flags->eval_delay_ms;
    const std::unique_ptr<RunRecorder> trajectories = MakeTrajectoryRecorder(*config.problem);
    if (trajectories) options.recorders.push_back(trajectories.get());
    const RunOutcome outcome = RunStudy(config, options);
    exit_code = outcome.result.stop_reason == StopReason::kFailure ? 1 : 0;
    if (exit_code == 0 && config.rescore) RescoreFinishedStudy(config, outcome);
  });
}

void RegisterValidate(CLI::App& app, int& exit_code) {
  auto file = std::make_shared<std::string>();
  CLI::App* validate = app.add_subcommand("validate", "Check a study YAML file; runs nothing");
  validate->add_option("config", *file, "Study YAML file")->required();
  validate->callback([file, &exit_code] {
    LoadStudyConfig(*file);
    std::cout << "ok: " << *file << "\n";
    exit_code = 0;
  });
}

struct ReplayFlags {
  std::string input;
  std::optional<int> runs;
  std::optional<std::string> terrain;
  std::optional<uint64_t> seed;
  std::string trace, record, joints;
  bool no_time_limit = false;
  std::optional<double> max_distance;
  int threads = 1;
  bool json = false;
  std::vector<std::string> settings;
  std::string courses;
};

ReplayOptions ReplayOptionsOf(const ReplayFlags& f) {
  ReplayOptions options;
  options.runs = f.runs;
  options.terrain = f.terrain;
  options.seed = f.seed ? *f.seed : DefaultReplaySeed(f.input);
  options.trace_file = f.trace;
  options.record_file = f.record;
  options.joints_file = f.joints;
  if (f.no_time_limit) options.time_limit = 0;
  options.max_distance = f.max_distance;
  options.threads = f.threads;
  options.settings = f.settings;
  return options;
}

// The replay's table (a course's where each run ended) or its JSON, on stdout.
void PrintReplay(const ReplayResult& result, bool json) {
  if (json) {
    std::cout << ReplayJson(result).dump(2) << "\n";
    return;
  }
  std::cout << result.individual << " on " << result.terrain << ", "
            << (result.engine != "simbody" ? "engine " + result.engine + ", " : "")
            << (result.time_limit > 0 ? FormatDouble(result.time_limit) + " s" : "no time limit")
            << (result.max_distance > 0 ? ", up to " + FormatDouble(result.max_distance) + " m"
                                        : "")
            << "\n\n"
            << (result.terrain == "course" ? FormatCourseTable(result.runs, result.terrain_settings)
                                           : FormatRunTable(result.runs))
            << "\nfitness (mean score): " << FormatDouble(result.fitness) << "\n";
  if (!result.joints.empty()) {
    std::cout << "\nservos, run 1 (saturated: torque at the motor's torque-speed line):\n\n"
              << FormatJointSummary(result.joints);
  }
}

void RegisterReplay(CLI::App& app, int& exit_code) {
  auto f = std::make_shared<ReplayFlags>();
  CLI::App* replay = app.add_subcommand("replay", "Replay an individual (or a study's best)");
  replay->add_option("individual", f->input, "Individual YAML file or results folder")->required();
  replay->add_option("--runs", f->runs, "Episodes (default: the individual's runs)");
  replay->add_option("--terrain", f->terrain, "flat or ramp (default: the individual's)");
  replay->add_option("--seed", f->seed,
                     "Seed; run r uses RunSeed(seed, r) (default: a results folder's best "
                     "evaluation seed, else 0)");
  replay->add_option("--trace", f->trace, "Write the gait's joint targets per tick (first run)");
  replay->add_option("--record", f->record, "Write every body's pose per tick (first run)");
  replay->add_option("--joints", f->joints,
                     "Write every joint's target, angle, speed and torque per tick (first run) "
                     "and print how often each motor is at its limit");
  replay->add_flag("--no-time-limit", f->no_time_limit, "Walk until a fall (or --max-distance)");
  replay->add_option("--max-distance", f->max_distance, "End a run after this distance (m)");
  replay->add_option("--threads", f->threads, "Runs in parallel (0 = all cores)");
  replay->add_flag("--json", f->json, "Print JSON instead of the table");
  replay->add_option("--courses", f->courses,
                     "Walk every course of a named set (random100, named), --runs runs each "
                     "(default 1), and summarise the set");
  replay
      ->add_option("--set", f->settings,
                   "KEY=VALUE inside the individual's problem, e.g. env.servo_line=dc, "
                   "episode.start_pose=gait, noise.push_stddev=1.5 (repeatable)")
      ->allow_extra_args(false);
  replay->callback([f, &exit_code] {
    const Individual individual = LoadReplayIndividual(f->input);
    const ReplayOptions options = ReplayOptionsOf(*f);
    if (!f->courses.empty()) {
      const CourseSetResult set = ReplayCourseSet(individual, f->courses, options);
      std::cout << (f->json ? CourseSetJson(set).dump(2) + "\n" : FormatCourseSetReport(set));
    } else {
      PrintReplay(Replay(individual, options), f->json);
    }
    exit_code = 0;
  });
}

// `check --courses SET`'s own flags, into `courses`; they need --courses, and the paper
// check's tests (--long-runs, ...) are refused with it.
std::vector<CLI::Option*> AddCourseSetFlags(CLI::App* check, CourseSetCheckOptions& courses) {
  check->add_option("--courses", courses.set,
                    "Instead of the paper's tests: walk every course of a named set (random100, "
                    "named) under fresh seeds on each engine of the problem and judge it against "
                    "targets; the input may then also be an individual file");
  return {check->add_option("--runs", courses.runs,
                            "--courses: runs per course (default 20 on named, else 1)"),
          check->add_option("--seed", courses.seed,
                            "--courses: seed; run k of course i uses RunSeed(seed, i * runs + k) "
                            "(default: fresh seeds derived from the study's)"),
          check->add_option("--min-completed", courses.min_completed,
                            "--courses: target fraction of runs completed at --min-speed (and of "
                            "each course's runs completed); default 0.9"),
          check->add_option("--min-speed", courses.min_speed,
                            "--courses: target speed along the course, m/s; default 0.5")};
}

void RefuseMixedCheckFlags(const CourseSetCheckOptions& courses,
                           const std::vector<CLI::Option*>& course_flags,
                           const std::vector<CLI::Option*>& paper_flags) {
  for (const CLI::Option* o : course_flags) {
    if (courses.set.empty() && o->count() > 0)
      throw ConfigError(o->get_name() + ": needs --courses");
  }
  for (const CLI::Option* o : paper_flags) {
    if (!courses.set.empty() && o->count() > 0) {
      throw ConfigError(o->get_name() + ": not with --courses (it runs none of the paper's tests)");
    }
  }
}

// `check --courses`: the course set walked under the paper check's threads, pick and settings.
void CheckCourseSet(const std::string& dir, const PaperCheckOptions& paper,
                    CourseSetCheckOptions courses, bool json) {
  courses.threads = paper.threads;
  courses.rescored = paper.rescored;
  courses.settings = paper.settings;
  const CourseSetCheckReport report = RunCourseSetCheck(dir, courses);
  WriteCourseSetCheckFiles(report);
  std::cout << (json ? CourseSetCheckJson(report).dump(2) + "\n" : CourseSetCheckMarkdown(report));
}

void RegisterCheck(CLI::App& app, int& exit_code) {
  auto dir = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto options = std::make_shared<PaperCheckOptions>();
  auto courses = std::make_shared<CourseSetCheckOptions>();
  CLI::App* check =
      app.add_subcommand("check", "Replay a study's best as the paper did and compare");
  check
      ->add_option("results", *dir,
                   "Results folder of a walking study (with --courses also an individual file)")
      ->required();
  check->add_flag("--json", *json, "Print JSON instead of Markdown");
  const std::vector<CLI::Option*> paper_flags = {
      check->add_option("--long-runs", options->long_runs,
                        "Runs of the flat long test (no time limit, 200 m; 0 skips it)"),
      check->add_option("--long-time-cap", options->long_time_cap,
                        "Simulated seconds after which a long run that has neither fallen nor "
                        "reached 200 m ends (default 2000: 200 m at 0.1 m/s)"),
      check->add_option("--fresh-runs", options->fresh_runs,
                        "Runs of 15 s under new noise seeds (0 skips them)")};
  check->add_option("--threads", options->threads, "Episodes in parallel (0 = all cores)");
  check->add_flag("--rescored", options->rescored,
                  "Check the rescore pick (best_rescored.yaml) instead of best.yaml");
  check
      ->add_option("--set", options->settings,
                   "KEY=VALUE inside the study's problem for every test, e.g. "
                   "noise.push_stddev=0 (repeatable; recorded in the report)")
      ->allow_extra_args(false);
  auto no_view = std::make_shared<bool>(false);
  CLI::Option* no_view_flag =
      check->add_flag("--no-view", *no_view,
                      "Do not write view_best.html (the checked individual's 3-D replay; not "
                      "with --courses, which writes none)");
  const std::vector<CLI::Option*> course_flags = AddCourseSetFlags(check, *courses);
  check->callback([=, &exit_code] {
    RefuseMixedCheckFlags(*courses, course_flags, paper_flags);
    if (!courses->set.empty() && no_view_flag->count() > 0) {
      throw ConfigError("--no-view: not with --courses (a course set check writes no view page)");
    }
    if (!courses->set.empty()) {
      CheckCourseSet(*dir, *options, *courses, *json);
      exit_code = 0;
      return;
    }
    if (options->long_runs < 0) throw ConfigError("--long-runs: must be >= 0");
    if (options->fresh_runs < 0) throw ConfigError("--fresh-runs: must be >= 0");
    if (!(options->long_time_cap > 0)) throw ConfigError("--long-time-cap: must be > 0");
    CheckReport report = RunCheck(*dir, *options);
    if (!*no_view) {
      const std::string checked =
          options->rescored ? (std::filesystem::path(*dir) / "best_rescored.yaml").string() : *dir;
      WriteBestView(*dir, checked, options->threads);
      report.view_page = kBestViewFile;
    }
    WriteCheckFiles(report, *dir);
    std::cout << (*json ? CheckJson(report).dump(2) + "\n" : CheckMarkdown(report));
    exit_code = 0;
  });
}

void RegisterRescore(CLI::App& app, int& exit_code) {
  auto dir = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto options = std::make_shared<RescoreOptions>();
  CLI::App* rescore = app.add_subcommand(
      "rescore", "Re-walk a study's top evaluations on unseen seeds and pick the most robust");
  rescore->add_option("results", *dir, "Results folder of a walking study")->required();
  rescore->add_option("--top", options->top, "Distinct best evaluations to rescore (default 10)");
  rescore->add_option("--runs", options->runs, "Episodes per candidate (default 10)");
  rescore->add_option("--threads", options->threads, "Episodes in parallel (0 = all cores)");
  rescore->add_flag("--json", *json, "Print JSON instead of Markdown");
  rescore->callback([dir, json, options, &exit_code] {
    const RescoreReport report = RunRescore(*dir, *options);
    WriteRescoreFiles(report, *dir);
    std::cout << (*json ? RescoreJson(report).dump(2) + "\n" : RescoreMarkdown(report));
    exit_code = 0;
  });
}

void RegisterFrontRescore(CLI::App& app, int& exit_code) {
  auto dir = std::make_shared<std::string>();
  auto options = std::make_shared<FrontRescoreOptions>();
  CLI::App* cmd = app.add_subcommand(
      "front-rescore",
      "Re-walk a multi-objective study's front on unseen seeds (and gaits beside it)");
  cmd->add_option("results", *dir, "Results folder of a multi-objective walking study")->required();
  cmd->add_option("--runs", options->runs, "Episodes per member (default 10)");
  cmd->add_option("--threads", options->threads, "Episodes in parallel (0 = all cores)");
  cmd->add_option("--gait", options->gaits,
                  "An individual file walked with the study's problem beside the front "
                  "(repeatable)");
  cmd->add_option("--gait-own", options->gaits_own_problem,
                  "An individual file walked with the problem it records (its own physics), "
                  "scored by the study's objectives (repeatable)");
  cmd->callback([dir, options, &exit_code] {
    const FrontRescoreReport report = RunFrontRescore(*dir, *options);
    WriteFrontRescoreFiles(report, *dir);
    std::cout << FrontRescoreMarkdown(report);
    exit_code = 0;
  });
}

}  // namespace

void RegisterStudyCommands(CLI::App& app, int& exit_code) {
  RegisterRun(app, exit_code);
  RegisterValidate(app, exit_code);
  RegisterReplay(app, exit_code);
  RegisterCheck(app, exit_code);
  RegisterRescore(app, exit_code);
  RegisterFrontRescore(app, exit_code);
}

}  // namespace walkopt
