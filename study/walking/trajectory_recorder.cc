#include "study/walking/trajectory_recorder.h"

#include <string>

#include "env/walking_env.h"
#include "study/run/folder_recorders.h"
#include "study/run/results_writer.h"

namespace walkopt {

void WriteTrajectory(const std::filesystem::path& path, WalkingProblem& problem,
                     const EvaluatedPoint& best) {
  problem.RunEpisode(problem.genome().Expand(best.x), WalkingProblem::RunSeed(best.seed, 0));
  std::string out = "t,x,y,z\n";
  if (WalkingEnv* env = problem.env()) {
    for (const TorsoSample& s : env->torso_trajectory()) {
      out += FormatDouble(s.t) + "," + FormatDouble(s.x) + "," + FormatDouble(s.y) + "," +
             FormatDouble(s.z) + "\n";
    }
  }
  WriteFileAtomic(path, out);
}

TrajectoryRecorder::TrajectoryRecorder(const WalkingProblem& problem)
    : problem_(problem.CloneWalking()), sense_(problem.sense()) {}

void TrajectoryRecorder::OnStart(const RunStart& start) {
  dir_ = start.dir / "trajectories";
  std::filesystem::create_directories(dir_);
  RemoveStaleTemporaries(dir_);
}

void TrajectoryRecorder::OnGeneration(const GenerationRecord& generation) {
  const EvaluatedPoint* best = nullptr;
  for (const EvaluatedPoint& p : generation.points) {
    if (!best || Better(sense_, p.record.fitness, best->record.fitness)) best = &p;
  }
  if (!best) return;
  WriteTrajectory(dir_ / ("gen_" + std::to_string(generation.stats.generation) + ".csv"), *problem_,
                  *best);
}

std::unique_ptr<RunRecorder> MakeTrajectoryRecorder(const Problem& problem) {
  // The walking library is the one place that knows the walking problem by its type.
  const auto* walking = dynamic_cast<const WalkingProblem*>(&problem);
  if (walking == nullptr) return nullptr;
  return std::make_unique<TrajectoryRecorder>(*walking);
}

}  // namespace walkopt
