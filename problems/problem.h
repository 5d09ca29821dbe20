#ifndef WALKOPT_PROBLEMS_PROBLEM_H_
#define WALKOPT_PROBLEMS_PROBLEM_H_

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace walkopt {

// A gait library's switch during a run (problems/gait_library.h).
struct GaitSwitch {
  double time = 0;   // s
  double x = 0;      // torso x at the switch (m): where on the course it happened
  std::string gait;  // the gait switched to: flat, up, down
  double slope = 0;  // the sensed slope that made it (rad)
};

// One episode of a walking evaluation (the columns of the paper's Tables 3 and 5).
struct RunRecord {
  uint64_t seed = 0;
  double duration_s = 0;  // simulated time survived
  double dx = 0;          // torso displacement along x (m)
  double dy = 0;          // torso displacement along y (m)
  double distance = 0;    // straight-line displacement sqrt(dx^2 + dy^2)
  double vx = 0;          // dx / duration
  bool fell = false;
  bool blew_up = false;    // simulation became non-finite or unstable; scored as a fall
  std::string end_reason;  // "time_limit", "fall", "ramp_drift", "ramp_backwards", ...
  double score = 0;        // paper equation 5; on a course, CourseScore (env/walking_env.h)
  double along = 0;        // course: distance covered along its surface (m)
  bool completed = false;  // course: the torso passed the finish
  std::vector<GaitSwitch> switches;  // gait library only
  // The servos' mechanical work over the run (J), positive and negative (as a magnitude),
  // and the robot's weight (N): what a cost of transport is made of.
  double work_positive = 0;
  double work_negative = 0;
  double weight = 0;
};

// The result of one Evaluate(): fitness in the problem's own sense plus what produced it.
struct EvaluationRecord {
  double fitness = 0;
  std::vector<RunRecord> runs;    // walking problem: one per episode; empty for test functions
  std::vector<double> residuals;  // optional least-squares residuals (Ceres path)
  // A multi-objective problem's every objective in its sense (fitness is the first); empty for
  // a problem with one objective, so its files and wire messages stay as they were.
  std::vector<double> objectives;
  std::string error;  // non-empty when the genome could not be evaluated
};

enum class Sense { kMinimize, kMaximize };

// An objective: name, dimension, bounds, Evaluate(x, seed). Each worker thread owns a Clone()
// (the walking problem owns a Simbody system, which is not shareable between threads).
class Problem {
 public:
  virtual ~Problem() = default;
  virtual std::string Name() const = 0;
  virtual int Dimension() const = 0;
  virtual std::vector<double> Lower() const = 0;
  virtual std::vector<double> Upper() const = 0;
  virtual std::vector<std::string> VariableNames() const;  // default x0, x1, ...
  virtual Sense sense() const = 0;
  // Best achievable fitness, when known (test functions).
  virtual std::optional<double> KnownOptimum() const { return std::nullopt; }
  virtual std::vector<double> KnownMinimizer() const { return {}; }
  virtual std::unique_ptr<Problem> Clone() const = 0;

  // Objectives per evaluation, each in its ObjectiveSenses() entry; 2 or more make
  // EvaluationRecord::objectives hold them all (multi-objective optimizers get them all, the others
  // the first).
  virtual int NumObjectives() const { return 1; }
  virtual std::vector<std::string> ObjectiveNames() const;  // default f1, f2, ...
  // Each objective's own sense (the first is sense()); default: all sense(). Files record
  // objectives in these senses; the front and hypervolume see them minimised.
  virtual std::vector<Sense> ObjectiveSenses() const;
  // The declared point a front's hypervolume is measured against (minimised objectives);
  // empty when the problem has one objective.
  virtual std::vector<double> ReferencePoint() const { return {}; }
  // With two or more objectives, weights (one per objective) make the fitness, and so what a
  // single-objective optimizer minimises, WeightedObjective() of the objectives; sense() must
  // then be kMinimize. Empty (default): the fitness is the first objective.
  virtual std::vector<double> ObjectiveWeights() const { return {}; }
  // The hypervolume of the true front against ReferencePoint(), when known (test problems).
  virtual std::optional<double> KnownFrontHypervolume() const { return std::nullopt; }

  // What a study's files record beyond the fitness; the defaults suit a plain function of x.
  // Every gene of x by name, free and fixed (best.yaml, summary.json); default: VariableNames().
  virtual std::map<std::string, double> NamedGenes(const std::vector<double>& x) const;
  // Whether CompressGenes reads named genes (a warm start from an individual file).
  virtual bool HasGenome() const { return false; }
  // The free variables of named genes; only when HasGenome() (throws std::logic_error if not).
  virtual std::vector<double> CompressGenes(const std::map<std::string, double>& genes) const;
  // Episodes per evaluation: evaluations.csv has run columns for each, and only a problem
  // with episodes can be replayed and rescored. 0 for a test function.
  virtual int EpisodesPerEvaluation() const { return 0; }
  // The settings that rebuild this problem exactly, as config.yaml and best.yaml record them;
  // null when the config as written is enough.
  virtual YAML::Node Settings() const { return YAML::Node(); }

  // Never throws for a bad genome: a wrong size, NaN or out-of-bounds x is scored (worst value
  // for size/NaN, evaluated as given when out of bounds) and explained in `error`.
  EvaluationRecord Evaluate(const std::vector<double>& x, uint64_t seed);

  // The worst fitness this problem hands out (for NaN or malformed genomes).
  double WorstFitness() const;

 protected:
  virtual EvaluationRecord DoEvaluate(const std::vector<double>& x, uint64_t seed) = 0;

 private:
  // Multi-objective problems: every objective present and finite, fitness the first (or the
  // weighted sum, ObjectiveWeights()).
  void CompleteObjectives(EvaluationRecord& r) const;
};

// THE one place where a problem's fitness becomes the optimizer framework's minimised
// objective: maximised fitness is negated.
double MinimizedObjective(Sense sense, double fitness);
double FitnessFromObjective(Sense sense, double objective);
// sum_i weights[i] * objectives[i] minimised by senses[i] (a maximised objective negated).
double WeightedObjective(const std::vector<Sense>& senses, const std::vector<double>& weights,
                         const std::vector<double>& objectives);
// A record's objectives (its fitness alone when it has none), each minimised by its sense.
std::vector<double> MinimizedObjectives(const std::vector<Sense>& senses,
                                        const EvaluationRecord& record);

}  // namespace walkopt

#endif  // WALKOPT_PROBLEMS_PROBLEM_H_
