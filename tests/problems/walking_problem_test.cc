#include "problems/walking_problem.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "env/walking_env.h"
#include "problems/individual.h"
#include "problems/registry.h"
#include "problems/sinusoid_gait.h"

namespace walkopt {
namespace {

std::unique_ptr<WalkingProblem> ShortProblem(int runs, double time_limit, bool noise) {
  EnvConfig env;
  env.episode.time_limit = time_limit;
  if (noise) env.noise.target_stddev = 0.01;
  return std::make_unique<WalkingProblem>(env, GenomeSpec::PaperDefault(), runs, YAML::Node());
}

std::vector<double> PaperFlatX(const WalkingProblem& p) {
  const Individual ind =
      LoadIndividual(std::string(WALKOPT_SOURCE_DIR) + "/configs/gaits/paper_table4_flat.yaml");
  return p.genome().Compress(ind.genes);
}

TEST(WalkingProblemTest, TenPaperGenesWithTheAuthorsBounds) {
  auto p = ShortProblem(3, 1.0, false);
  EXPECT_EQ(p->Dimension(), 10);
  EXPECT_EQ(p->sense(), Sense::kMaximize);
  EXPECT_EQ(p->VariableNames().front(), "T");
  EXPECT_EQ(p->Lower().front(), 200);
  EXPECT_EQ(p->Upper().front(), 600);
}

TEST(WalkingProblemTest, RunsGetDistinctReproducibleSeeds) {
  std::set<uint64_t> seeds;
  for (int r = 0; r < 3; ++r) seeds.insert(WalkingProblem::RunSeed(42, r));
  EXPECT_EQ(seeds.size(), 3u);
  EXPECT_EQ(WalkingProblem::RunSeed(42, 1), WalkingProblem::RunSeed(42, 1));
  EXPECT_NE(WalkingProblem::RunSeed(42, 0), WalkingProblem::RunSeed(43, 0));

  auto p = ShortProblem(3, 1.0, true);
  const auto x = PaperFlatX(*p);
  const EvaluationRecord a = p->Evaluate(x, 42);
  const EvaluationRecord b = p->Evaluate(x, 42);
  ASSERT_EQ(a.runs.size(), 3u);
  for (int r = 0; r < 3; ++r) {
    EXPECT_EQ(a.runs[r].seed, WalkingProblem::RunSeed(42, r));
    EXPECT_EQ(a.runs[r].dx, b.runs[r].dx);  // same seed, same episode, bit for bit
  }
  EXPECT_NE(a.runs[0].dx, a.runs[1].dx);  // with noise on, the runs differ
  double mean = 0;
  for (const auto& r : a.runs) mean += r.score / 3;
  EXPECT_DOUBLE_EQ(a.fitness, mean);
}

TEST(WalkingProblemTest, RecordHoldsThePaperTableColumns) {
  auto p = ShortProblem(1, 2.0, false);
  const EvaluationRecord e = p->Evaluate(PaperFlatX(*p), 1);
  ASSERT_EQ(e.runs.size(), 1u);
  const RunRecord& r = e.runs[0];
  EXPECT_GT(r.duration_s, 0);
  EXPECT_LE(r.duration_s, 2.0 + 1e-9);
  EXPECT_NEAR(r.distance, std::hypot(r.dx, r.dy), 1e-12);
  EXPECT_NEAR(r.vx, r.dx / r.duration_s, 1e-12);
  EXPECT_NEAR(r.score, PaperScore(static_cast<int>(std::lround(r.duration_s / 0.025)), r.dx, r.dy),
              1e-9);
  EXPECT_FALSE(r.end_reason.empty());
  EXPECT_EQ(e.residuals.size(), 1u);
}

TEST(WalkingProblemTest, BadGenomesAreScoredNotThrown) {
  auto p = ShortProblem(1, 1.0, false);
  std::vector<double> x = p->Lower();
  x[0] = std::numeric_limits<double>::quiet_NaN();
  EvaluationRecord e = p->Evaluate(x, 1);
  EXPECT_EQ(e.fitness, p->WorstFitness());
  EXPECT_FALSE(e.error.empty());
  e = p->Evaluate({1.0, 2.0}, 1);  // wrong size
  EXPECT_EQ(e.fitness, p->WorstFitness());
  // Out of bounds (as BLX children are) is evaluated as given.
  x = p->Upper();
  x[4] = 3.29;  // the paper's own knee amplitude, above the 3.1 bound
  e = p->Evaluate(x, 1);
  EXPECT_TRUE(e.error.empty());
  EXPECT_GE(e.fitness, 1.0);
  x[0] = -5;  // a negative period cannot be a gait: scored worst, with the reason
  e = p->Evaluate(x, 1);
  EXPECT_EQ(e.fitness, p->WorstFitness());
  EXPECT_FALSE(e.error.empty());
}

TEST(WalkingProblemTest, TraceGivesTheGaitTargetsBeforeClamping) {
  auto p = ShortProblem(1, 1.0, false);
  const Individual ind =
      LoadIndividual(std::string(WALKOPT_SOURCE_DIR) + "/configs/gaits/paper_table4_flat.yaml");
  std::vector<std::vector<double>> rows;
  std::vector<double> times;
  p->RunEpisode(
      ind.genes, 1, 0,
      [&](double t, const std::vector<std::string>& names, const std::vector<double>& targets) {
        EXPECT_EQ(names, SinusoidGait::JointNames());
        times.push_back(t);
        rows.push_back(targets);
      });
  SinusoidGait gait(ind.genes, 0.025);
  ASSERT_FALSE(rows.empty());
  for (size_t k = 0; k < rows.size(); ++k) {
    EXPECT_NEAR(times[k], 0.025 * k, 1e-12);
    EXPECT_EQ(rows[k], gait.NextTargets());
  }
}

TEST(WalkingProblemTest, ConfigErrorsNameTheKey) {
  auto parse = [](const std::string& yaml) {
    return WalkingProblem::FromConfig(ConfigReader(YAML::Load(yaml), "t.yaml", "problem"));
  };
  EXPECT_NO_THROW(parse("{type: walking, runs: 2, terrain: {type: ramp}}"));
  try {
    parse("{type: walking, env: {actuated: [LKneePich]}}");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("t.yaml: problem.env.actuated[0]"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("LKneePitch"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse("{type: walking, terrain: {type: hill}}"), ConfigError);
  EXPECT_THROW(parse("{type: walking, episode: {tick: 0.02}}"), ConfigError);
  EXPECT_THROW(parse("{type: walking, runs: 0}"), ConfigError);
  EXPECT_THROW(parse("{type: walking, env: {contact: {stiffness: -1}}}"), ConfigError);
  EXPECT_NO_THROW(parse("{type: walking, env: {servo_solve: coupled}}"));
  EXPECT_THROW(parse("{type: walking, env: {servo_solve: full}}"), ConfigError);
  try {
    parse("{type: walking, env: {servo_solve: coupled, integrator: {method: rk2}}}");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("t.yaml: problem.env.servo_solve"), std::string::npos)
        << e.what();
  }
}

// The problem's settings (what best.yaml and config.yaml record) name the servo solve and the
// step even when the config leaves them to the defaults, so a later change of defaults cannot
// change what a saved individual means.
// What the study's files need, through the Problem interface: no caller casts.
TEST(WalkingProblemTest, ProvidesGenesEpisodesAndSettingsThroughProblem) {
  const std::unique_ptr<Problem> p = WalkingProblem::FromConfig(
      ConfigReader(YAML::Load("{type: walking, runs: 2}"), "t.yaml", "problem"));
  EXPECT_TRUE(p->HasGenome());
  EXPECT_EQ(p->EpisodesPerEvaluation(), 2);
  EXPECT_TRUE(p->Settings().IsMap());
  EXPECT_EQ(p->Settings()["runs"].as<int>(), 2);
  const std::vector<double> x = p->Lower();
  const std::map<std::string, double> genes = p->NamedGenes(x);
  EXPECT_GE(genes.size(), x.size());  // the fixed genes too
  EXPECT_EQ(genes.at(p->VariableNames().front()), x.front());
  EXPECT_EQ(p->CompressGenes(genes), x);

  const std::unique_ptr<Problem> sphere = MakeTestProblem("sphere", 2);
  EXPECT_FALSE(sphere->HasGenome());
  EXPECT_EQ(sphere->EpisodesPerEvaluation(), 0);
  EXPECT_TRUE(sphere->Settings().IsNull());
  EXPECT_EQ(sphere->NamedGenes({1.5, 2.5}),
            (std::map<std::string, double>{{"x0", 1.5}, {"x1", 2.5}}));
  EXPECT_THROW(sphere->CompressGenes({}), std::logic_error);
}

TEST(WalkingProblemTest, SettingsRecordThePhysicsExplicitly) {
  auto settings = [](const std::string& yaml) {
    return WalkingProblem::FromConfig(ConfigReader(YAML::Load(yaml), "t.yaml", "problem"))
        ->settings();
  };
  const YAML::Node plain = settings("{type: walking, runs: 2}");
  EXPECT_EQ(plain["env"]["servo_solve"].as<std::string>(), "coupled");
  EXPECT_EQ(plain["env"]["integrator"]["step"].as<std::string>(), "0.001");
  EXPECT_EQ(plain["runs"].as<int>(), 2);
  const YAML::Node pinned = settings(
      "{type: walking, env: {servo_line: dc, servo_solve: diagonal, integrator: {step: 0.002}}}");
  EXPECT_EQ(pinned["env"]["servo_solve"].as<std::string>(), "diagonal");
  EXPECT_EQ(pinned["env"]["integrator"]["step"].as<std::string>(), "0.002");
  EXPECT_EQ(pinned["env"]["servo_line"].as<std::string>(), "dc");
  const YAML::Node simbody = settings("{type: walking, env: {integrator: {method: rk3}}}");
  EXPECT_EQ(simbody["env"]["servo_solve"].as<std::string>(), "diagonal");
  EXPECT_EQ(simbody["env"]["integrator"]["method"].as<std::string>(), "rk3");
}

// `episode.start_pose: gait`: the episode begins in the gait's neutral pose (settled), so the
// first tick does not drop the legs into the crouch; "initial" starts from straight legs.
TEST(WalkingProblemTest, StartPoseGaitSettlesInTheGaitsNeutralPose) {
  const Individual ind =
      LoadIndividual(std::string(WALKOPT_SOURCE_DIR) + "/configs/gaits/cmaes_flat_robust.yaml");
  const double knee_neutral = ind.genes.at("Oj");
  ASSERT_GT(knee_neutral, 1.0);
  for (const std::string pose : {"initial", "gait"}) {
    EnvConfig env;
    env.episode.time_limit = 0.5;
    env.episode.start_pose = pose;
    WalkingProblem problem(env, GenomeSpec::PaperDefault(), 1, YAML::Node());
    std::vector<double> knee;
    double first_speed = 0;
    problem.RunEpisode(
        ind.genes, 3, 0, nullptr,
        [&](const WalkingEnv& e, const std::vector<double>&, const std::vector<double>& o) {
          const auto& names = e.ActuatedJoints();
          const size_t k = std::find(names.begin(), names.end(), "LKneePitch") - names.begin();
          if (knee.empty()) first_speed = std::abs(o[13 + names.size() + k]);
          knee.push_back(e.JointAngles()[k]);
        });
    ASSERT_FALSE(knee.empty());
    if (pose == "gait") {
      EXPECT_NEAR(knee.front(), knee_neutral, 0.1);
      EXPECT_LT(first_speed, 2.0);
    } else {
      EXPECT_LT(knee.front(), knee_neutral - 0.5);  // still on its way down after one tick
    }
  }
  auto parse = [](const std::string& yaml) {
    return WalkingProblem::FromConfig(ConfigReader(YAML::Load(yaml), "t.yaml", "problem"));
  };
  EXPECT_NO_THROW(parse("{type: walking, episode: {start_pose: gait}}"));
  EXPECT_THROW(parse("{type: walking, episode: {start_pose: crouch}}"), ConfigError);
}

// The heading loop does what it is for: the robust flat gait, which curves when open loop,
// walks straighter with Ky = 0.1 (configs/gaits/cmaes_flat_refine_heading.yaml). Each run
// ends 20 m from the start (about 45 s); measured dx over 4 seeds: 16.2-18.9 m open loop,
// 19.0-20.0 m with the loop.
TEST(WalkingProblemTest, HeadingLoopStraightensTheRobustFlatGait) {
  EnvConfig env;
  env.servo_solve = ServoSolve::kDiagonal;  // the physics the gait was found under
  env.integrator.step = 0.002;
  env.episode.time_limit = 0;  // until the distance cap
  env.episode.max_distance = 20.0;
  env.noise.initial_joint_stddev = 0.01;
  env.noise.target_stddev = 0.005;
  env.noise.friction_rel_stddev = 0.05;
  WalkingProblem problem(env, GenomeSpec::PaperDefault(), 1, YAML::Node());
  std::map<std::string, double> genes =
      LoadIndividual(std::string(WALKOPT_SOURCE_DIR) +
                     "/configs/gaits/cmaes_flat_refine_heading.yaml")
          .genes;
  ASSERT_EQ(genes.at("Ky"), 0.1);
  auto mean_dx = [&](double ky) {
    genes["Ky"] = ky;
    double sum = 0;
    for (int r = 0; r < 4; ++r) {
      const RunRecord run = problem.RunEpisode(genes, WalkingProblem::RunSeed(11, r));
      EXPECT_FALSE(run.fell) << "Ky " << ky << " run " << r;
      sum += run.dx;
    }
    return sum / 4;
  };
  const double open_loop = mean_dx(0.0);
  const double closed_loop = mean_dx(0.1);
  EXPECT_GT(closed_loop, open_loop + 1.0);
  EXPECT_GT(closed_loop, 19.0);
}

// A committed individual's first `runs` episodes (seed 21) under the paper's noise, the default
// physics and `terrain`.
std::vector<RunRecord> RecordRuns(const std::string& individual, const std::string& terrain,
                                  int runs, double max_distance = 0) {
  const Individual ind =
      LoadIndividual(std::string(WALKOPT_SOURCE_DIR) + "/configs/gaits/" + individual);
  EnvConfig env;
  env.terrain.type = terrain;
  env.noise.initial_joint_stddev = 0.01;
  env.noise.target_stddev = 0.005;
  env.noise.friction_rel_stddev = 0.05;
  if (max_distance > 0) {
    env.episode.time_limit = 0;
    env.episode.max_distance = max_distance;
  }
  WalkingProblem problem(env, GenomeSpec::PaperDefault(), 1, YAML::Node());
  std::vector<RunRecord> out;
  for (int r = 0; r < runs; ++r) {
    out.push_back(problem.RunEpisode(ind.genes, WalkingProblem::RunSeed(21, r)));
  }
  return out;
}

// The project's flat result under the converged physics (servo_solve coupled, 1 ms: the
// defaults) walks: guards the servo solve, the stepper and the gait together. Measured: 0/20
// unseen 15 s runs fall, 0.667 m/s (docs/results/long-runs.md); here 2 runs, ~1 s of CPU.
TEST(WalkingProblemTest, CoupledServoFlatRecordWalksWithoutFalling) {
  ASSERT_EQ(EnvConfig().servo_solve, ServoSolve::kCoupled);
  ASSERT_EQ(EnvConfig().integrator.step, 0.001);
  const auto runs = RecordRuns("cmaes_flat_coupled_many.yaml", "flat", 2);
  for (size_t r = 0; r < runs.size(); ++r) {
    EXPECT_FALSE(runs[r].fell) << "run " << r;
    EXPECT_NEAR(runs[r].duration_s, 15.0, 1e-9);
    EXPECT_GT(runs[r].vx, 0.6) << "run " << r;
    EXPECT_LT(std::abs(runs[r].dy), 1.5) << "run " << r;
  }
}

// The project's ramp result with the pitch loop (genes Kp, Pr) climbs the 5-degree ramp under
// the default physics: guards the loop's wiring (torso pitch from the observation) with the
// ramp terrain. Measured: 0/110 unseen 15 s runs stopped, 0.385 m/s (docs/results/ramp.md);
// here 2 runs, ~1 s of CPU.
TEST(WalkingProblemTest, RampPitchLoopRecordClimbsWithoutStopping) {
  const auto runs = RecordRuns("cmaes_ramp_pitch.yaml", "ramp", 2);
  for (size_t r = 0; r < runs.size(); ++r) {
    EXPECT_FALSE(runs[r].fell) << "run " << r;
    EXPECT_NEAR(runs[r].duration_s, 15.0, 1e-9);
    EXPECT_GT(runs[r].vx, 0.35) << "run " << r;
  }
}

// A long ramp run climbs past 10 m of height (at x = 115 m on the 5-degree ramp), where the
// blow-up guard once measured the torso's height from z = 0 and ended every run as a blow-up
// at 111.8 m. The fastest ramp record walks 120 m (~8 s of CPU).
TEST(WalkingProblemTest, LongRampRunIsNotABlowUp) {
  const auto runs = RecordRuns("cmaes_ramp_pitch3.yaml", "ramp", 1, 120.0);
  EXPECT_FALSE(runs[0].blew_up) << runs[0].end_reason << " at dx " << runs[0].dx;
  EXPECT_FALSE(runs[0].fell) << runs[0].end_reason;
  EXPECT_GE(runs[0].dx, 119.0);
}

TEST(WalkingProblemTest, ClonesEvaluateIdentically) {
  auto p = ShortProblem(1, 1.0, false);
  auto q = p->Clone();
  const auto x = PaperFlatX(*p);
  EXPECT_EQ(p->Evaluate(x, 9).fitness, q->Evaluate(x, 9).fitness);
}

}  // namespace
}  // namespace walkopt
