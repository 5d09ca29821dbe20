#ifndef WALKOPT_OPTIMIZERS_TYPES_H_
#define WALKOPT_OPTIMIZERS_TYPES_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace walkopt {

// The optimizer framework always MINIMISES an objective. Problems that maximise (the walking
// score) are converted in exactly one place: problems/problem.h, MinimizedObjective().
using Vector = std::vector<double>;

struct Bounds {
  Vector lower;
  Vector upper;
  int Dimension() const { return static_cast<int>(lower.size()); }
  bool Contains(const Vector& x) const;
  Vector Clamp(Vector x) const;
};

enum class StopReason {
  kNone,             // still running
  kConverged,        // the optimizer's own convergence test
  kMaxEvaluations,   // evaluation budget spent
  kMaxGenerations,   // generation / iteration budget spent
  kMaxWallTime,      // wall-time budget spent
  kTargetReached,    // best objective <= target
  kStoppedByCaller,  // an observer asked to stop
  kFailure,          // the objective threw or the optimizer failed; see message
};
std::string ToString(StopReason reason);
std::optional<StopReason> StopReasonFromString(const std::string& name);

// Limits are inactive when zero (or, for target, when unset).
struct Budget {
  int64_t max_evaluations = 0;
  int64_t max_generations = 0;
  double max_wall_seconds = 0;
  std::optional<double> target;  // stop once best objective <= target
};

// An evaluated point of a multi-objective run: every objective, all minimised.
struct ParetoPoint {
  Vector x;
  Vector f;
};

// Reported to the observer after every generation (ask/tell) or iteration (loop-owning).
struct Progress {
  int64_t generation = 0;
  int64_t evaluations = 0;
  double elapsed_seconds = 0;
  double best_objective = 0;
  Vector best_x;
  Vector generation_objectives;  // objectives evaluated in this generation, in order
  // Multi-objective runs: the non-dominated set of every point evaluated so far (empty else);
  // generation_objectives and best_* then hold the first objective.
  std::vector<ParetoPoint> front;
};

struct OptimizeResult {
  std::string optimizer;
  uint64_t seed = 0;
  Vector best_x;
  double best_objective = 0;
  int64_t evaluations = 0;
  int64_t generations = 0;
  double wall_seconds = 0;
  StopReason stop_reason = StopReason::kNone;
  std::string message;             // failure text or convergence detail
  std::vector<ParetoPoint> front;  // multi-objective runs: the final non-dominated set

  // One line, as Ceres's Summary::BriefReport: "<stop reason> (<message>) after N evaluations".
  std::string BriefReport() const;
};

}  // namespace walkopt

#endif  // WALKOPT_OPTIMIZERS_TYPES_H_
