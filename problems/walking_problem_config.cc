// WalkingProblem::FromConfig: the `problem` section of a walking study, read and checked.
#include <algorithm>
#include <charconv>
#include <filesystem>

#include "env/urdf_model.h"
#include "problems/individual.h"
#include "problems/walking_objectives.h"
#include "problems/walking_problem.h"

namespace walkopt {
namespace {

// The shortest text that reads back as the same double (0.001, not 0.00100000000000000002).
std::string ShortestDouble(double v) {
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, result.ptr);
}

// problem.engines and engines_combine. Each engine must take the problem's env settings as
// they are (MuJoCo refuses some): the settings' conditions are checked with env.engine set to it.
void ReadEngines(const ConfigReader& problem, const EnvConfig& env,
                 std::vector<std::string>& engines, EnginesCombine& combine) {
  engines = problem.GetStringList("engines", {});
  const std::string how = problem.GetString("engines_combine", "worst");
  if (how != "worst" && how != "mean") {
    problem.Fail("engines_combine", "must be worst or mean, got '" + how + "'");
  }
  combine = how == "mean" ? EnginesCombine::kMean : EnginesCombine::kWorst;
  if (problem.Has("engines") && engines.empty()) problem.Fail("engines", "must list an engine");
  if (problem.Has("engines_combine") && engines.empty()) {
    problem.Fail("engines_combine", "needs `engines`, a list of engines");
  }
  for (size_t i = 0; i < engines.size(); ++i) {
    const std::string key = "engines[" + std::to_string(i) + "]";
    if (engines[i] != "simbody" && engines[i] != "mujoco" && engines[i] != "bullet") {
      problem.Fail(key, "must be simbody, mujoco or bullet, got '" + engines[i] + "'");
    }
    if (std::find(engines.begin(), engines.begin() + i, engines[i]) != engines.begin() + i) {
      problem.Fail(key, "'" + engines[i] + "' is listed twice");
    }
    EnvConfig on_engine = env;
    on_engine.engine = engines[i];
    const SettingFailure f = CheckEnvCombination(on_engine);
    if (f.failed()) {
      problem.Fail(key, "engine " + engines[i] + ": " + problem.KeyPath(f.key) + ": " + f.what);
    }
  }
}

// env.actuated and env.initial_pose name movable joints of the robot's URDF.
void CheckJointsInUrdf(const ConfigReader& problem, const EnvConfig& env) {
  if (!std::filesystem::exists(env.ResolvedUrdf())) {
    problem.Child("env").Fail("urdf", "file not found: " + env.ResolvedUrdf());
  }
  const UrdfModel urdf = LoadUrdf(env.ResolvedUrdf());
  std::vector<std::string> movable;
  for (const auto& j : urdf.joints) {
    if (j.type != "fixed") movable.push_back(j.name);
  }
  const ConfigReader env_node = problem.Child("env");
  for (size_t i = 0; i < env.actuated.size(); ++i) {
    const std::string& name = env.actuated[i];
    if (std::find(movable.begin(), movable.end(), name) == movable.end()) {
      const std::string hint = SuggestKey(name, movable);
      env_node.Fail("actuated[" + std::to_string(i) + "]",
                    "no movable joint '" + name + "' in " + urdf.file +
                        (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
    }
  }
  for (const auto& [name, angle] : env.initial_pose) {
    (void)angle;
    if (std::find(movable.begin(), movable.end(), name) == movable.end()) {
      env_node.Child("initial_pose").Fail(name, "no movable joint of that name in " + urdf.file);
    }
  }
}

}  // namespace

std::unique_ptr<WalkingProblem> WalkingProblem::FromConfig(const ConfigReader& problem) {
  problem.Allow("type");
  const int64_t runs = problem.GetInt("runs", 3);
  if (runs < 1 || runs > 1000) problem.Fail("runs", "must be in [1, 1000]");
  EnvConfig env = ParseEnvConfigSections(problem);
  // The env accepts 0 (no limit) for callers that step it themselves; a problem runs each
  // episode to its end, and a gait that stands still would never end.
  if (!(env.episode.time_limit > 0 && env.episode.time_limit <= 3600)) {
    problem.Child("episode").Fail("time_limit",
                                  "must be in (0, 3600] s for the walking problem (0 means no "
                                  "limit, and an episode that never falls would never end)");
  }
  GenomeSpec genome =
      problem.Has("library")
          ? GenomeSpec::FromConfig(problem, "genome",
                                   GenomeSpec::Library(ReadGaitLibrary(problem.Child("library"))))
      : problem.Has("genome") ? GenomeSpec::FromConfig(problem, "genome")
                              : GenomeSpec::PaperDefault();
  std::vector<std::string> engines;
  EnginesCombine combine = EnginesCombine::kWorst;
  ReadEngines(problem, env, engines, combine);
  WalkingObjectiveSpec objectives = ReadWalkingObjectives(problem);
  problem.CheckNoUnknownKeys();
  // Check the robot now, naming the config key, rather than in a worker thread later.
  CheckJointsInUrdf(problem, env);
  YAML::Node settings = YAML::Clone(problem.node());
  settings["type"] = "walking";
  // The physics the result depends on most, written out even when left to the defaults, so a
  // saved individual or results folder keeps its meaning if a default changes.
  if (!settings["env"]["profile"]) settings["env"]["profile"] = env.profile.name;
  settings["env"]["servo_solve"] = ServoSolveName(env.servo_solve);
  settings["env"]["integrator"]["step"] = ShortestDouble(env.integrator.step);
  if (!engines.empty()) {
    settings["engines_combine"] = combine == EnginesCombine::kMean ? "mean" : "worst";
  }
  auto walking =
      std::make_unique<WalkingProblem>(std::move(env), std::move(genome), static_cast<int>(runs),
                                       settings, std::move(engines), combine);
  walking->set_objectives(std::move(objectives));
  return walking;
}

}  // namespace walkopt
