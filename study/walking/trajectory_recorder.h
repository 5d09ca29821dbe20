#ifndef WALKOPT_STUDY_WALKING_TRAJECTORY_RECORDER_H_
#define WALKOPT_STUDY_WALKING_TRAJECTORY_RECORDER_H_

#include <filesystem>
#include <memory>

#include "problems/problem.h"
#include "problems/walking_problem.h"
#include "study/run/recorder.h"

namespace walkopt {

// trajectories/gen_<g>.csv: t,x,y,z of the torso during the first run of `best`.
void WriteTrajectory(const std::filesystem::path& path, WalkingProblem& problem,
                     const EvaluatedPoint& best);

// Writes each generation's trajectory file: one extra episode per generation, the best's first
// run again, for its torso path.
class TrajectoryRecorder : public RunRecorder {
 public:
  explicit TrajectoryRecorder(const WalkingProblem& problem);
  void OnStart(const RunStart& start) override;
  void OnGeneration(const GenerationRecord& generation) override;

 private:
  std::unique_ptr<WalkingProblem> problem_;  // its own clone: the evaluator's are busy
  Sense sense_;
  std::filesystem::path dir_;
};

// The trajectory recorder of a walking study; null for any other problem.
std::unique_ptr<RunRecorder> MakeTrajectoryRecorder(const Problem& problem);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_WALKING_TRAJECTORY_RECORDER_H_
