// `study view`: which episodes to walk, and walking them with every body's pose recorded.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>

#include "base/config_reader.h"
#include "env/terrain.h"
#include "problems/walking_problem.h"
#include "study/run/config.h"
#include "study/run/csv_table.h"
#include "study/tasks/task_scheduler.h"
#include "study/viewer/view.h"
#include "study/walking/replay.h"

namespace walkopt {
namespace {

namespace fs = std::filesystem;

// Each generation's best evaluation of a results folder, as individuals of its best.yaml's
// problem with that evaluation's free genes. Empty when the folder has no evaluations.csv.
std::vector<ViewJob> GenerationBests(const std::string& dir, const Individual& best) {
  const fs::path file = fs::path(dir) / "evaluations.csv";
  if (!fs::exists(file)) return {};
  const CsvTable table = ReadCsv(file.string());
  const int index_col = table.Column("index");
  const int generation_col = table.Column("generation");
  const int seed_col = table.Column("seed");
  const int fitness_col = table.Column("fitness");
  if (index_col < 0 || generation_col < 0 || seed_col < 0 || fitness_col < 0) {
    throw ConfigError(table.file + ": needs the columns index, generation, seed and fitness");
  }
  std::vector<std::pair<std::string, int>> gene_cols;
  for (const auto& [name, value] : best.genes) {
    if (const int c = table.Column(name); c >= 0) gene_cols.emplace_back(name, c);
  }
  std::map<int64_t, size_t> best_row;  // generation -> row; walking fitness is maximised
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const double fitness = table.Number(r, fitness_col);
    if (!std::isfinite(fitness)) continue;
    const auto generation = static_cast<int64_t>(table.Number(r, generation_col));
    auto it = best_row.find(generation);
    if (it == best_row.end() || fitness > table.Number(it->second, fitness_col)) {
      best_row[generation] = r;
    }
  }
  std::vector<ViewJob> jobs;
  for (const auto& [generation, r] : best_row) {
    ViewJob job;
    job.individual = best;
    for (const auto& [name, c] : gene_cols) job.individual.genes[name] = table.Number(r, c);
    const auto index = static_cast<int64_t>(table.Number(r, index_col));
    job.individual.name = best.name + "_eval" + std::to_string(index);
    job.individual.fitness = table.Number(r, fitness_col);
    job.label = "generation " + std::to_string(generation);
    // The seed column holds the full 64-bit seed; a double would round it.
    const std::string& seed_text = table.rows[r][static_cast<size_t>(seed_col)];
    try {
      job.seed = std::stoull(seed_text);
    } catch (const std::exception&) {
      throw ConfigError(table.file + ": row " + std::to_string(r + 2) + ": seed '" + seed_text +
                        "' is not an unsigned integer");
    }
    jobs.push_back(std::move(job));
  }
  return jobs;
}

ViewTerrain TerrainOf(const EnvConfig& env) {
  ViewTerrain t;
  t.type = env.terrain.type;
  if (t.type == "ramp") {
    t.ramp_angle_deg = env.terrain.ramp_angle_deg;
    t.ramp_start_x = env.terrain.ramp_start_x;
  }
  t.profile = Terrain(env.terrain).vertices();
  return t;
}

ReplayOptions ProblemOptions(const ViewOptions& options) {
  ReplayOptions replay;
  replay.settings = options.settings;
  return replay;
}

}  // namespace

std::vector<ViewJob> ViewJobs(const std::string& input, const ViewOptions& options) {
  if (options.runs && *options.runs < 1) throw ConfigError("--runs: must be >= 1");
  const Individual best = LoadReplayIndividual(input);
  std::vector<ViewJob> jobs;
  if (fs::is_directory(input) && !options.best_only) jobs = GenerationBests(input, best);
  if (jobs.empty()) {
    ViewJob job;
    job.individual = best;
    job.label = best.name;
    job.seed = DefaultReplaySeed(input);
    // An individual's own run count, as `study replay` walks it.
    job.runs = ReplayProblem(best, ProblemOptions(options))->runs();
    jobs.push_back(std::move(job));
  }
  for (ViewJob& job : jobs) {
    if (options.runs) job.runs = *options.runs;
    if (options.seed) job.seed = *options.seed;
  }
  return jobs;
}

std::vector<ViewEpisode> RecordEpisodes(const std::vector<ViewJob>& jobs,
                                        const ViewOptions& options) {
  struct Task {
    size_t job;
    int run;
  };
  std::vector<Task> tasks;
  for (size_t j = 0; j < jobs.size(); ++j) {
    for (int r = 0; r < jobs[j].runs; ++r) tasks.push_back({j, r});
  }
  // One prototype per distinct problem (a results folder's generations share one), built
  // before any thread starts so bad settings fail here; each worker clones it once.
  std::vector<std::unique_ptr<WalkingProblem>> prototypes;
  std::vector<size_t> group(jobs.size());
  std::map<std::string, size_t> groups;
  for (size_t j = 0; j < jobs.size(); ++j) {
    const YAML::Node& problem = jobs[j].individual.problem;
    const auto [it, added] = groups.emplace(problem ? EmitYaml(problem) : "", prototypes.size());
    if (added) prototypes.push_back(ReplayProblem(jobs[j].individual, ProblemOptions(options)));
    group[j] = it->second;
  }
  std::vector<ViewEpisode> episodes(tasks.size());
  const int workers = std::min(static_cast<int>(tasks.size()), ResolveThreads(options.threads));
  // Per worker and problem group, a clone with recording switched on.
  std::vector<std::map<size_t, std::unique_ptr<WalkingProblem>>> own(
      static_cast<size_t>(std::max(1, workers)));
  TaskBatch batch;
  batch.total = static_cast<int64_t>(tasks.size());
  batch.local_workers = workers;
  batch.run_local = [&](int64_t task, int worker) {
    const size_t i = static_cast<size_t>(task);
    const ViewJob& job = jobs[tasks[i].job];
    std::unique_ptr<WalkingProblem>& slot = own[static_cast<size_t>(worker)][group[tasks[i].job]];
    if (!slot) slot = prototypes[group[tasks[i].job]]->CloneWalking();
    WalkingProblem& problem = *slot;
    const uint64_t seed = WalkingProblem::RunSeed(job.seed, tasks[i].run);
    problem.Env().set_record_bodies(true);
    ViewEpisode& e = episodes[i];
    e.run = problem.RunEpisode(job.individual.genes, seed, tasks[i].run);
    e.label = job.runs > 1 ? job.label + ", run " + std::to_string(tasks[i].run + 1) : job.label;
    e.individual = job.individual.name;
    e.seed = seed;
    e.control_tick = problem.env_config().episode.control_tick;
    e.terrain = TerrainOf(problem.env()->config());  // the episode's own course, if drawn
    e.model = problem.env()->Geometry();
    e.frames = problem.env()->body_trajectory();
    if (e.frames.empty()) {  // the only way: a blow-up while settling, before frame 0
      throw std::runtime_error(e.label + ": the simulation blew up before the first tick");
    }
  };
  RunTasks(batch);
  return episodes;
}

}  // namespace walkopt
