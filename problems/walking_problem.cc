#include "problems/walking_problem.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

#include "env/terrain_course.h"
#include "env/walking_env.h"
#include "problems/gait_library.h"
#include "problems/sinusoid_gait.h"
#include "problems/torso_attitude.h"
#include "problems/walking_objectives.h"

namespace walkopt {

WalkingProblem::WalkingProblem(EnvConfig env, GenomeSpec genome, int runs, YAML::Node settings,
                               std::vector<std::string> engines, EnginesCombine combine)
    : env_(std::move(env)),
      genome_(std::move(genome)),
      runs_(runs),
      settings_(settings),
      engines_(std::move(engines)),
      combine_(combine) {}

WalkingProblem::~WalkingProblem() = default;

int WalkingProblem::Dimension() const { return genome_.FreeCount(); }
std::vector<double> WalkingProblem::Lower() const { return genome_.FreeLower(); }
std::vector<double> WalkingProblem::Upper() const { return genome_.FreeUpper(); }
std::vector<std::string> WalkingProblem::VariableNames() const { return genome_.FreeNames(); }

std::unique_ptr<Problem> WalkingProblem::Clone() const { return CloneWalking(); }

std::unique_ptr<WalkingProblem> WalkingProblem::CloneWalking() const {
  // The environment is not copied: each clone builds its own Simbody system on first use.
  auto clone = std::make_unique<WalkingProblem>(env_, genome_, runs_, YAML::Clone(settings_),
                                                engines_, combine_);
  clone->set_objectives(spec_);
  return clone;
}

uint64_t WalkingProblem::RunSeed(uint64_t seed, int run) {
  uint64_t z = seed + 0x9E3779B97F4A7C15ULL * static_cast<uint64_t>(run + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

WalkingEnv* WalkingProblem::env() { return walking_env_.get(); }

WalkingEnv& WalkingProblem::Env() {
  if (!walking_env_) walking_env_ = std::make_unique<WalkingEnv>(env_);
  return *walking_env_;
}

WalkingEnv& WalkingProblem::EngineEnv(const std::string& engine) {
  if (engine == env_.engine) return Env();
  std::unique_ptr<WalkingEnv>& env = engine_envs_[engine];
  if (!env) {
    EnvConfig config = env_;  // as the problem stands now (a replay's overrides included)
    config.engine = engine;
    env = std::make_unique<WalkingEnv>(config);
  }
  return *env;
}

WalkingEnv& WalkingProblem::EpisodeEnv(const std::string& engine, uint64_t seed, int run) {
  if (!env_.terrain.random.per_episode) return EngineEnv(engine);
  EnvConfig config = env_;
  config.engine = engine;
  config.terrain = EpisodeTerrain(env_.terrain, seed, run);
  std::unique_ptr<WalkingEnv>& env = engine == env_.engine ? walking_env_ : engine_envs_[engine];
  if (!env || env->config().terrain.course != config.terrain.course) {
    const bool record_bodies = env && env->record_bodies();
    env = std::make_unique<WalkingEnv>(config);
    env->set_record_bodies(record_bodies);
  }
  return *env;
}

namespace {

// Where the library's senses are in the observation (env/observation_layout.h).
struct SenseIndex {
  int leg[2][3] = {{-1, -1, -1}, {-1, -1, -1}};  // hip, knee, ankle pitch; left, right
  int force[2] = {0, 0};
  explicit SenseIndex(const std::vector<std::string>& actuated) {
    const ObservationLayout layout(actuated);
    const char* joints[2][3] = {{"LHipPitch", "LKneePitch", "LAnklePitch"},
                                {"RHipPitch", "RKneePitch", "RAnklePitch"}};
    for (int side = 0; side < 2; ++side) {
      for (int j = 0; j < 3; ++j) {
        auto it = std::find(actuated.begin(), actuated.end(), joints[side][j]);
        if (it == actuated.end()) {
          throw std::invalid_argument(std::string("gait library: needs joint ") + joints[side][j] +
                                      " actuated");
        }
        leg[side][j] = layout.joint_angle(static_cast<int>(it - actuated.begin()));
      }
      force[side] = layout.foot_force(side);
    }
  }
};

// A foot bears the weight when it carries most of the contact force (single support).
constexpr double kStanceShare = 0.7;
constexpr double kStanceMinForce = 20.0;  // N; the NAO weighs ~53 N

GaitSenses ReadSenses(const std::vector<double>& o, const SenseIndex& at, const WalkingEnv& env) {
  GaitSenses s;
  const TorsoAttitude torso = TorsoAttitudeOf(o);
  s.torso_yaw = torso.yaw;
  s.lateral_offset = env.dy();
  s.torso_pitch = torso.pitch;
  s.torso_roll = torso.roll;
  const double left = o[at.force[0]], right = o[at.force[1]];
  const int foot = left >= right ? 0 : 1;
  const double load = std::max(left, right), total = left + right;
  s.stance = total > kStanceMinForce && load >= kStanceShare * total;
  // Pitch joints share the y axis: the foot's pitch is the torso's plus the leg's angles.
  s.stance_foot_pitch =
      s.torso_pitch + o[at.leg[foot][0]] + o[at.leg[foot][1]] + o[at.leg[foot][2]];
  return s;
}

// `action` with every actuated joint the gait drives (source[a] >= 0) set to its target.
std::vector<double> ActuatedTargets(const std::vector<double>& targets,
                                    const std::vector<int>& source, std::vector<double> action) {
  for (size_t a = 0; a < action.size(); ++a) {
    if (source[a] >= 0) action[a] = targets[source[a]];
  }
  return action;
}

RunRecord EpisodeRecord(const WalkingEnv& env, uint64_t seed);

}  // namespace

RunRecord WalkingProblem::RunEpisode(const std::map<std::string, double>& genes, uint64_t seed,
                                     int run, const TraceFn& trace, const StepFn& after_step) {
  return RunEpisodeIn(EpisodeEnv(env_.engine, seed, run), genes, seed, trace, after_step);
}

RunRecord WalkingProblem::RunEpisodeIn(WalkingEnv& env, const std::map<std::string, double>& genes,
                                       uint64_t seed, const TraceFn& trace,
                                       const StepFn& after_step) {
  const double tick = env_.episode.control_tick;
  const bool library = GaitLibrary::IsLibrary(genes);
  // The flat gait of a library starts the episode; its genes are the unprefixed ones.
  std::map<std::string, double> first_genes = genes;
  if (library)
    std::erase_if(first_genes,
                  [](const auto& g) { return g.first.find('.') != std::string::npos; });
  SinusoidGait gait(first_genes, tick);
  std::unique_ptr<GaitLibrary> gaits =
      library ? std::make_unique<GaitLibrary>(genes, tick) : nullptr;
  const std::vector<std::string>& gait_joints = SinusoidGait::JointNames();
  const std::vector<std::string>& actuated = env.ActuatedJoints();
  std::unique_ptr<SenseIndex> senses = library ? std::make_unique<SenseIndex>(actuated) : nullptr;
  // Gait output index of every actuated joint (-1: not driven by the gait, held).
  std::vector<int> source(actuated.size(), -1);
  for (size_t a = 0; a < actuated.size(); ++a) {
    auto it = std::find(gait_joints.begin(), gait_joints.end(), actuated[a]);
    if (it != gait_joints.end()) source[a] = static_cast<int>(it - gait_joints.begin());
  }
  std::vector<double> start_pose;
  if (env_.episode.start_pose == "gait") {
    // The gait's first targets (its neutral pose: the ramp-in factor is 0 in the first cycle),
    // from a copy so the gait itself starts at its first tick; joints it does not drive keep
    // the initial pose (NaN).
    SinusoidGait probe(first_genes, tick);
    start_pose = ActuatedTargets(
        probe.NextTargets(), source,
        std::vector<double>(actuated.size(), std::numeric_limits<double>::quiet_NaN()));
  }
  std::vector<double> observation = env.Reset(seed, start_pose).observation;
  std::vector<double> action = env.JointAngles();
  std::vector<GaitSwitch> switches;
  while (!env.done()) {
    const double t = env.time();
    std::vector<double> targets;
    if (gaits) {
      targets = gaits->NextTargets(ReadSenses(observation, *senses, env));
    } else if (gait.uses_feedback()) {
      const TorsoAttitude torso = TorsoAttitudeOf(observation);
      targets = gait.NextTargets(torso.yaw, env.dy(), torso.pitch, torso.roll);
    } else {
      targets = gait.NextTargets();
    }
    if (gaits && gaits->switches().size() > switches.size()) {
      const GaitLibrary::Switch& w = gaits->switches().back();
      switches.push_back({w.time, env.TorsoPosition()[0], GaitLibrary::TerrainName(w.to), w.slope});
    }
    if (trace) trace(t, gait_joints, targets);
    action = ActuatedTargets(targets, source, std::move(action));
    observation = env.Step(action).observation;
    if (after_step) after_step(env, action, observation);
  }
  RunRecord r = EpisodeRecord(env, seed);
  r.switches = std::move(switches);
  return r;
}

namespace {

RunRecord EpisodeRecord(const WalkingEnv& env, uint64_t seed) {
  RunRecord r;
  r.seed = seed;
  r.duration_s = env.time();
  r.dx = env.dx();
  r.dy = env.dy();
  r.distance = std::hypot(r.dx, r.dy);
  r.vx = r.duration_s > 0 ? r.dx / r.duration_s : 0.0;
  r.fell = env.info().fell;
  r.blew_up = env.info().blew_up;
  r.end_reason = env.info().end_reason;
  r.score = env.Score();
  r.along = env.along();
  r.completed = env.completed();
  const ServoWork work = env.servo_work();
  r.work_positive = work.positive;
  r.work_negative = work.negative;
  r.weight = env.weight();
  return r;
}

}  // namespace

// Every engine walks the same seeds; the runs are recorded engine by engine, in `engines` order.
EvaluationRecord WalkingProblem::EvaluateOnEngines(const std::map<std::string, double>& genes,
                                                   uint64_t seed) {
  EvaluationRecord record;
  std::vector<double> means;
  for (const std::string& engine : engines_) {
    double sum = 0;
    for (int r = 0; r < runs_; ++r) {
      const uint64_t run_seed = RunSeed(seed, r);
      record.runs.push_back(
          RunEpisodeIn(EpisodeEnv(engine, run_seed, r), genes, run_seed, nullptr, nullptr));
      sum += record.runs.back().score;
    }
    means.push_back(sum / runs_);
  }
  const size_t worst = std::min_element(means.begin(), means.end()) - means.begin();
  if (combine_ == EnginesCombine::kWorst) {
    record.fitness = means[worst];
    // Residuals as for one engine, from the worst engine's runs.
    for (int r = 0; r < runs_; ++r) {
      record.residuals.push_back(400.0 - record.runs[worst * runs_ + r].score);
    }
  } else {
    double total = 0;
    for (double m : means) total += m;
    record.fitness = total / static_cast<double>(means.size());
    // Scaled so their squares sum to the mean over engines of one engine's sum.
    const double scale = 1.0 / std::sqrt(static_cast<double>(means.size()));
    for (const RunRecord& run : record.runs)
      record.residuals.push_back(scale * (400.0 - run.score));
  }
  return record;
}

EvaluationRecord WalkingProblem::DoEvaluate(const std::vector<double>& x, uint64_t seed) {
  EvaluationRecord record;
  try {
    const std::map<std::string, double> genes = genome_.Expand(x);
    if (!engines_.empty()) {
      record = EvaluateOnEngines(genes, seed);
      SetObjectives(record);
      return record;
    }
    double sum = 0;
    for (int r = 0; r < runs_; ++r) {
      record.runs.push_back(RunEpisode(genes, RunSeed(seed, r), r));
      sum += record.runs.back().score;
    }
    record.fitness = sum / runs_;
    // Residuals for least-squares optimizers: shortfall of each run's score from a
    // generous ceiling (a 0.8 m/s, 15 s walk scores ~376), so minimising their squares
    // maximises the scores.
    for (const RunRecord& run : record.runs) record.residuals.push_back(400.0 - run.score);
    SetObjectives(record);
  } catch (const std::exception& e) {
    record = EvaluationRecord();
    record.fitness = WorstFitness();
    record.error = e.what();
  }
  return record;
}

}  // namespace walkopt
