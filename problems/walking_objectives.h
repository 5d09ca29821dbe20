#ifndef WALKOPT_PROBLEMS_WALKING_OBJECTIVES_H_
#define WALKOPT_PROBLEMS_WALKING_OBJECTIVES_H_

#include <string>
#include <vector>

#include "base/config_reader.h"
#include "problems/problem.h"

namespace walkopt {

// What a walking evaluation can be judged by (problem.objectives), each over all the runs of
// one evaluation (docs/optimizers.md, "Walking objectives"):
//   score              the problem's fitness: the mean paper score (equation 5), as without
//                      objectives (with problem.engines, combined as engines_combine says). max
//   distance           mean straight-line displacement of the torso (m). max
//   speed              mean forward speed (m/s), dx over the run's time, where a run that stopped
//                      (a fall or any other stop) counts its whole time limit: it stood still
//                      after the fall, so a lunge that falls is not fast. max
//   cost_of_transport  the servos' mechanical power over weight times speed: the runs' positive
//                      + negative work over their time, over (weight x `speed` above, at least
//                      0.1 m per time limit). For runs that all last the time limit this is
//                      the work over weight times the forward distance; a run that stopped is
//                      costed at its rate while it lasted over the speed its whole time limit
//                      gave, as `speed` counts it, so a gait that falls early is not cheap.
//                      Braking counts like driving: the NAO's geared DC servos recover nothing
//                      when braking. min
//   drift              mean |dy|, the lateral displacement (m). min
//   fall_share         the share of runs that fell or stopped. min
//   speed_gap          |speed - problem.target_speed| (m/s), `speed` as above: how far the
//                      gait misses a declared speed, so a study can ask what a speed costs. min
struct WalkingObjective {
  std::string name;
  Sense sense;
  double reference;  // the default reference point value (hypervolume), in the objective's units
};

const std::vector<WalkingObjective>& WalkingObjectives();
// The objective of that name, or null.
const WalkingObjective* FindWalkingObjective(const std::string& name);

// What problem.objectives declares, with the keys that go with it.
struct WalkingObjectiveSpec {
  std::vector<std::string> names;  // empty: the paper score alone
  std::vector<double> reference;   // one per name, in its own units
  // problem.objective_weights, one per name (>= 0, not all 0): single-objective optimizers
  // minimise sum_i w_i m_i, m_i objective i minimised (a maximised one negated). Empty:
  // they take the first objective.
  std::vector<double> weights;
  double target_speed = 0;  // problem.target_speed (m/s), what speed_gap measures against
};

// problem.objectives (a list of names, at least one, none twice), problem.reference_point (one
// value per objective, in its own units; the defaults of WalkingObjectives() when absent),
// problem.objective_weights (one per objective, with two or more) and problem.target_speed
// (required by speed_gap, refused without it). Fails with the key path for a bad name, length
// or value. Empty names when problem.objectives is absent.
WalkingObjectiveSpec ReadWalkingObjectives(const ConfigReader& problem);

// The value of one objective for the runs of an evaluation whose fitness (its score) is
// `fitness`; `time_limit` is the episode's (s), `target_speed` speed_gap's (m/s).
double WalkingObjectiveValue(const std::string& name, const std::vector<RunRecord>& runs,
                             double fitness, double time_limit, double target_speed = 0);

// The speed and cost_of_transport objectives of the runs.
double WalkingSpeed(const std::vector<RunRecord>& runs, double time_limit);
double CostOfTransport(const std::vector<RunRecord>& runs, double time_limit);

}  // namespace walkopt

#endif  // WALKOPT_PROBLEMS_WALKING_OBJECTIVES_H_
