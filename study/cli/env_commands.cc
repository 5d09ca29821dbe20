#include <chrono>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "base/config_reader.h"
#include "base/data_dir.h"
#include "env/walking_env.h"
#include "problems/individual.h"
#include "problems/record_json.h"
#include "problems/walking_problem.h"
#include "study/cli/commands.h"

namespace walkopt {
namespace {

// The walking problem of a study config (its problem: mapping), or the defaults.
std::unique_ptr<WalkingProblem> ProblemFrom(const std::string& config) {
  if (config.empty()) {
    return WalkingProblem::FromConfig(ConfigReader(YAML::Load("{type: walking}"), "(defaults)"));
  }
  ConfigReader root = ConfigReader::FromFile(config);
  ConfigReader problem = root.Child("problem");
  if (problem.GetString("type", "walking") != "walking") {
    problem.Fail("type", "env commands need a walking problem");
  }
  return WalkingProblem::FromConfig(problem);
}

// The env settings' table (env/settings_table.h), the other engines' sections left out; the
// profile also as the one line replays report.
nlohmann::json Settings(const EnvConfig& c) {
  nlohmann::json j = EnvSettingsTable<nlohmann::json>(c);
  if (c.engine != "mujoco") j.erase("mujoco");
  if (c.engine != "bullet") j.erase("bullet");
  j["robot"] = DescribeProfile(c.profile);
  return j;
}

double WallSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int EnvInfo(const std::string& config) {
  auto problem = ProblemFrom(config);
  WalkingEnv env(problem->env_config());
  const ModelFacts f = env.Facts();
  nlohmann::json out = {{"total_mass_kg", f.total_mass_kg},
                        {"urdf", problem->env_config().ResolvedUrdf()},
                        {"urdf_links", f.urdf_links},
                        {"bodies", f.simulated_bodies},
                        {"body_names", f.body_names},
                        {"degrees_of_freedom", f.degrees_of_freedom},
                        {"actuated_joints", f.actuated_joints},
                        {"zero_pose_torso_height_m", f.zero_pose_torso_height_m},
                        {"stand_torso_height_m", f.stand_torso_height_m},
                        {"settings", Settings(problem->env_config())}};
  std::cout << out.dump(2) << "\n";
  return 0;
}

int EnvBench(const std::string& config, const std::string& individual, int random_gaits,
             uint64_t seed) {
  auto problem = ProblemFrom(config);
  const EnvConfig& c = problem->env_config();
  nlohmann::json out = {{"settings", Settings(c)}, {"threads", 1}};

  // Standing: the initial pose held for the episode's time limit.
  {
    WalkingEnv env(c);
    auto t0 = std::chrono::steady_clock::now();
    double simulated = 0;
    for (int e = 0; e < 3; ++e) {
      env.Reset(seed + e);
      const std::vector<double> hold = env.JointAngles();
      while (!env.done()) env.Step(hold);
      simulated += env.time();
    }
    out["rtf_stand"] = simulated / WallSince(t0);
  }
  // The paper's Table 4 gait (or the given individual).
  {
    const Individual ind = LoadIndividual(individual);
    auto t0 = std::chrono::steady_clock::now();
    double simulated = 0;
    nlohmann::json runs = nlohmann::json::array();
    for (int e = 0; e < 3; ++e) {
      const RunRecord r = problem->RunEpisode(ind.genes, WalkingProblem::RunSeed(seed, e), e);
      simulated += r.duration_s + c.episode.settle_time;
      runs.push_back(RunJson(r, {"duration_s", "dx", "fell"}));
    }
    out["rtf_gait"] = simulated / WallSince(t0);
    out["gait_individual"] = individual;
    out["gait_runs"] = runs;
  }
  // Random gaits from the genome's bounds: robustness (blow-ups) and speed on the mix of
  // short falls and long walks an optimizer actually produces.
  if (random_gaits > 0) {
    std::mt19937_64 rng(seed);
    const auto lo = problem->Lower();
    const auto hi = problem->Upper();
    int blow_ups = 0, falls = 0;
    double simulated = 0;
    auto t0 = std::chrono::steady_clock::now();
    for (int e = 0; e < random_gaits; ++e) {
      std::vector<double> x(lo.size());
      for (size_t i = 0; i < x.size(); ++i) {
        x[i] = lo[i] + (hi[i] - lo[i]) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
      }
      const RunRecord r = problem->RunEpisode(problem->genome().Expand(x), rng());
      blow_ups += r.blew_up;
      falls += r.fell;
      simulated += r.duration_s + c.episode.settle_time;
    }
    out["random_gaits"] = {{"episodes", random_gaits},
                           {"blow_ups", blow_ups},
                           {"falls", falls},
                           {"rtf", simulated / WallSince(t0)}};
  }
  std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace

void RegisterEnvCommands(CLI::App& app, int& exit_code) {
  CLI::App* env = app.add_subcommand("env", "Inspect and benchmark the Simbody NAO environment");
  env->require_subcommand(1);

  auto info_config = std::make_shared<std::string>();
  CLI::App* info = env->add_subcommand("info", "Model facts as JSON");
  info->add_option("config", *info_config, "Study config whose problem settings to use");
  info->callback([&exit_code, info_config] { exit_code = EnvInfo(*info_config); });

  struct BenchArgs {
    std::string config;
    std::string individual = DataPath("configs/gaits/paper_table4_flat.yaml");
    int random_gaits = 0;
    uint64_t seed = 1;
  };
  auto args = std::make_shared<BenchArgs>();
  CLI::App* bench = env->add_subcommand("bench", "Real-time factor of standing and gait (JSON)");
  bench->add_option("config", args->config, "Study config whose problem settings to use");
  bench->add_option("--individual", args->individual, "Individual file for the gait run");
  bench
      ->add_option("--random-gaits", args->random_gaits,
                   "Also run N random gaits (counts blow-ups)")
      ->check(CLI::Range(0, 1000000));
  bench->add_option("--seed", args->seed, "Seed");
  bench->callback([&exit_code, args] {
    exit_code = EnvBench(args->config, args->individual, args->random_gaits, args->seed);
  });
}

}  // namespace walkopt
