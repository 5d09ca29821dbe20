#include "study/walking/replay.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "base/config_reader.h"
#include "env/walking_env.h"
#include "problems/registry.h"
#include "study/run/config.h"
#include "study/run/results_writer.h"
#include "study/run/text_format.h"
#include "study/tasks/task_scheduler.h"
#include "study/tasks/task_server.h"
#include "study/walking/course_runs.h"
#include "study/walking/episode_requests.h"

namespace walkopt {
namespace {

namespace fs = std::filesystem;

// The first run's per-tick CSVs: gait targets (--trace) and body poses (--record).
void WriteTrace(const std::string& file, const std::vector<std::string>& names,
                const std::vector<std::vector<double>>& rows) {
  std::string out = "time";
  for (const auto& n : names) out += "," + n;
  out += "\n";
  for (const auto& row : rows) {
    for (size_t i = 0; i < row.size(); ++i) out += (i ? "," : "") + FormatDouble(row[i]);
    out += "\n";
  }
  WriteFileAtomic(file, out);
}

void WriteRecord(const std::string& file, WalkingEnv& env) {
  // Copied first: Facts() may reset the env, which clears the trajectory.
  const std::vector<BodyPoses> traj = env.body_trajectory();
  const std::vector<std::string> bodies = env.Facts().body_names;
  const size_t n = traj.empty() ? bodies.size() : traj.front().poses.size();
  std::string out = "t";
  for (size_t b = 0; b < n; ++b) {
    const std::string name = b < bodies.size() ? bodies[b] : "body" + std::to_string(b);
    for (const char* c : {"x", "y", "z", "qw", "qx", "qy", "qz"}) out += "," + name + "_" + c;
  }
  out += "\n";
  for (const BodyPoses& p : traj) {
    out += FormatDouble(p.t);
    for (const auto& pose : p.poses) {
      for (double v : pose) out += "," + FormatDouble(v);
    }
    out += "\n";
  }
  WriteFileAtomic(file, out);
}

// Run 0, with its per-tick CSVs.
RunRecord RunFirst(WalkingProblem& problem, const std::map<std::string, double>& genes,
                   uint64_t seed, const ReplayOptions& options,
                   std::vector<JointServoSummary>* joints) {
  if (!options.record_file.empty()) {
    // Body recording is switched on through the env, which exists after a first episode.
    if (!problem.env()) problem.RunEpisode(genes, seed);
    problem.env()->set_record_bodies(true);
  }
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  TraceFn trace;
  if (!options.trace_file.empty()) {
    trace = [&](double t, const std::vector<std::string>& joints,
                const std::vector<double>& targets) {
      if (names.empty()) names = joints;
      std::vector<double> row = {t};
      row.insert(row.end(), targets.begin(), targets.end());
      rows.push_back(std::move(row));
    };
  }
  JointLog joint_log;
  RunRecord run = problem.RunEpisode(genes, seed, 0, trace,
                                     options.joints_file.empty() ? StepFn() : joint_log.Hook());
  if (!options.trace_file.empty()) WriteTrace(options.trace_file, names, rows);
  if (!options.joints_file.empty()) {
    joint_log.WriteCsv(options.joints_file);
    *joints = joint_log.Summary();
  }
  if (!options.record_file.empty()) WriteRecord(options.record_file, *problem.env());
  return run;
}

}  // namespace

std::unique_ptr<WalkingProblem> ReplayProblem(const Individual& individual,
                                              const ReplayOptions& options) {
  YAML::Node node = individual.problem && individual.problem.IsMap()
                        ? YAML::Clone(individual.problem)
                        : YAML::Node(YAML::NodeType::Map);
  if (!node["type"]) node["type"] = "walking";
  for (const std::string& setting : options.settings) ApplyProblemSetting(node, setting);
  const std::string where = individual.name.empty() ? "individual" : individual.name;
  const ConfigReader reader(node, where, "problem");
  if (reader.RequireString("type") != "walking") {
    MakeProblem(reader);  // an unknown type or bad setting is reported as in a study
    throw ConfigError(where + ": problem: replay needs a walking problem");
  }
  std::unique_ptr<WalkingProblem> walking = WalkingProblem::FromConfig(reader);
  EnvConfig& env = walking->mutable_env_config();
  if (options.terrain) {
    if (*options.terrain != "flat" && *options.terrain != "ramp") {
      throw ConfigError("--terrain: expected flat or ramp, got '" + *options.terrain + "'");
    }
    env.terrain.type = *options.terrain;
  }
  if (options.time_limit) env.episode.time_limit = std::max(0.0, *options.time_limit);
  if (options.max_distance) {
    if (*options.max_distance < 0) throw ConfigError("--max-distance: must be >= 0");
    env.episode.max_distance = *options.max_distance;
  }
  if (options.runs) {
    if (*options.runs < 1) throw ConfigError("--runs: must be >= 1");
    walking->set_runs(*options.runs);
  }
  return walking;
}

ReplayResult Replay(const Individual& individual, const ReplayOptions& options) {
  std::unique_ptr<WalkingProblem> prototype = ReplayProblem(individual, options);
  ReplayResult result;
  result.individual = individual.name;
  result.robot = DescribeProfile(prototype->env_config().profile);
  result.engine = prototype->env_config().engine;
  result.terrain = prototype->env_config().terrain.type;
  result.terrain_settings = prototype->env_config().terrain;
  result.time_limit = prototype->env_config().episode.time_limit;
  result.max_distance = prototype->env_config().episode.max_distance;
  const int runs = prototype->runs();
  result.runs.resize(static_cast<size_t>(runs));

  const int workers = std::min(runs, ResolveThreads(options.threads));
  std::vector<std::unique_ptr<WalkingProblem>> clones;
  for (int w = 0; w < workers; ++w) clones.push_back(prototype->CloneWalking());
  // Under mpirun the other ranks walk runs 1.. too; run 0 (traces, recordings) stays here.
  const std::unique_ptr<RemoteWorkers> remote =
      runs > 1 ? RemoteWorkers::Connect(EpisodeSpec(*prototype), options.threads) : nullptr;
  auto seed = [&](int64_t r) { return WalkingProblem::RunSeed(options.seed, static_cast<int>(r)); };
  TaskBatch batch;
  batch.total = runs;
  batch.local_workers = workers;
  batch.first_remote_task = 1;
  batch.run_local = [&](int64_t r, int worker) {
    WalkingProblem& problem = *clones[static_cast<size_t>(worker)];
    result.runs[static_cast<size_t>(r)] =
        r == 0 ? RunFirst(problem, individual.genes, seed(r), options, &result.joints)
               : problem.RunEpisode(individual.genes, seed(r), static_cast<int>(r));
  };
  batch.remote = remote.get();
  batch.request = [&](int64_t r) {
    return EpisodeRequest(individual.genes, seed(r), static_cast<int>(r));
  };
  batch.accept = [&](int64_t r, const nlohmann::json& answer) {
    result.runs[static_cast<size_t>(r)] = RunFromAnswer(answer);
  };
  RunTasks(batch);

  double sum = 0;
  for (const auto& r : result.runs) sum += r.score;
  result.fitness = runs > 0 ? sum / runs : 0;
  return result;
}

namespace {

// "yes" for a fall; the ramp's other stops, scored like a fall, are named so a table tells a
// robot that fell from one that drifted 1 m sideways.
std::string StopCell(const RunRecord& r) {
  if (!r.fell) return "no";
  if (r.end_reason == "ramp_drift") return "drift";
  if (r.end_reason == "ramp_backwards") return "back";
  if (r.end_reason == "blow_up") return "blown";  // the simulation blew up
  return "yes";
}

}  // namespace

std::string FormatRunTable(const std::vector<RunRecord>& runs) {
  const std::vector<size_t> w = {4, 8, 8, 8, 9, 5, 8};
  auto row = [&](const std::vector<std::string>& cells) {
    // Run label left-aligned, numbers right-aligned.
    std::string line = cells[0] + std::string(w[0] - std::min(w[0], cells[0].size()), ' ');
    for (size_t i = 1; i < cells.size(); ++i) line += "  " + PadLeft(cells[i], w[i]);
    return line + "\n";
  };
  std::string out = row({"Run", "T (s)", "dx (m)", "dy (m)", "Vx (m/s)", "fell", "score"});
  double t = 0, dx = 0, dy = 0, vx = 0, score = 0;
  int fell = 0;
  for (size_t i = 0; i < runs.size(); ++i) {
    const RunRecord& r = runs[i];
    out += row({std::to_string(i + 1), FormatFixed(r.duration_s, 2), FormatFixed(r.dx, 3),
                FormatFixed(r.dy, 3), FormatFixed(r.vx, 3), StopCell(r), FormatFixed(r.score, 1)});
    t += r.duration_s, dx += r.dx, dy += r.dy, vx += r.vx, score += r.score;
    fell += r.fell ? 1 : 0;
  }
  if (!runs.empty()) {
    const double n = static_cast<double>(runs.size());
    out += row({"AVG", FormatFixed(t / n, 2), FormatFixed(dx / n, 3), FormatFixed(dy / n, 3),
                FormatFixed(vx / n, 3), std::to_string(fell) + "/" + std::to_string(runs.size()),
                FormatFixed(score / n, 1)});
  }
  return out;
}

nlohmann::json ReplayJson(const ReplayResult& result) {
  nlohmann::json j;
  j["individual"] = result.individual;
  j["robot"] = result.robot;
  // Simbody, the reference engine, goes unnamed, so its replays read as they always did.
  if (result.engine != "simbody") j["engine"] = result.engine;
  j["terrain"] = result.terrain;
  j["time_limit"] = result.time_limit;
  j["max_distance"] = result.max_distance;
  j["runs"] = nlohmann::json::array();
  for (const auto& r : result.runs) j["runs"].push_back(ResultRunJson(r));
  if (result.terrain == "course")
    j["course"] = CourseRunsJson(result.runs, result.terrain_settings);
  j["fitness"] = result.fitness;
  if (!result.joints.empty()) j["joints"] = JointSummaryJson(result.joints);
  return j;
}

}  // namespace walkopt
