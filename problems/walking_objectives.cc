#include "problems/walking_objectives.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "problems/walking_problem.h"

namespace walkopt {

namespace {

// The speed a cost of transport divides by is at least this distance per time limit: a gait
// that stands still has a finite cost, not an infinite one.
constexpr double kMinDistancePerRun = 0.1;  // m

double Mean(const std::vector<RunRecord>& runs, double (*of)(const RunRecord&, double),
            double time_limit) {
  if (runs.empty()) return 0;
  double sum = 0;
  for (const RunRecord& r : runs) sum += of(r, time_limit);
  return sum / static_cast<double>(runs.size());
}

}  // namespace

const std::vector<WalkingObjective>& WalkingObjectives() {
  static const std::vector<WalkingObjective> objectives = {
      {"score", Sense::kMaximize, 0.0},     {"distance", Sense::kMaximize, 0.0},
      {"speed", Sense::kMaximize, 0.0},     {"cost_of_transport", Sense::kMinimize, 5.0},
      {"drift", Sense::kMinimize, 1.0},     {"fall_share", Sense::kMinimize, 1.0},
      {"speed_gap", Sense::kMinimize, 1.0},
  };
  return objectives;
}

const WalkingObjective* FindWalkingObjective(const std::string& name) {
  for (const WalkingObjective& o : WalkingObjectives()) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

namespace {

std::vector<std::string> ReadNames(const ConfigReader& problem) {
  const std::vector<std::string> names = problem.GetStringList("objectives", {});
  if (names.empty()) problem.Fail("objectives", "must list at least one objective");
  std::vector<std::string> known;
  for (const WalkingObjective& o : WalkingObjectives()) known.push_back(o.name);
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string key = "objectives[" + std::to_string(i) + "]";
    if (!FindWalkingObjective(names[i])) {
      const std::string hint = SuggestKey(names[i], known);
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      problem.Fail(key, "unknown objective '" + names[i] + "'" +
                            (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                            "; known: " + list);
    }
    if (std::find(names.begin(), names.begin() + i, names[i]) != names.begin() + i) {
      problem.Fail(key, "'" + names[i] + "' is listed twice");
    }
  }
  return names;
}

// A list of one finite value per objective; `fallback` when absent.
std::vector<double> ReadPerObjective(const ConfigReader& problem, const std::string& key,
                                     size_t objectives, const std::vector<double>& fallback) {
  const std::vector<double> values = problem.GetDoubleList(key, fallback);
  if (values.size() != objectives) {
    problem.Fail(key, "has " + std::to_string(values.size()) + " values; " +
                          std::to_string(objectives) + " objectives are listed");
  }
  for (double v : values) {
    if (!std::isfinite(v)) problem.Fail(key, "holds a value that is not finite");
  }
  return values;
}

std::vector<double> ReadWeights(const ConfigReader& problem, size_t objectives) {
  if (!problem.Has("objective_weights")) return {};
  if (objectives < 2) {
    problem.Fail("objective_weights", "needs two or more objectives (one is scored as it is)");
  }
  const std::vector<double> w = ReadPerObjective(problem, "objective_weights", objectives, {});
  for (double v : w) {
    if (v < 0) problem.Fail("objective_weights", "holds a negative weight");
  }
  if (std::all_of(w.begin(), w.end(), [](double v) { return v == 0; })) {
    problem.Fail("objective_weights", "are all 0");
  }
  return w;
}

double ReadTargetSpeed(const ConfigReader& problem, const std::vector<std::string>& names) {
  const bool gap = std::find(names.begin(), names.end(), "speed_gap") != names.end();
  if (!problem.Has("target_speed")) {
    if (gap) problem.Fail("target_speed", "is required by the objective speed_gap (m/s)");
    return 0;
  }
  if (!gap) problem.Fail("target_speed", "needs the objective speed_gap in `objectives`");
  const double v = problem.GetDouble("target_speed", 0);
  if (!(v > 0 && v <= 10)) problem.Fail("target_speed", "must be in (0, 10] m/s");
  return v;
}

}  // namespace

WalkingObjectiveSpec ReadWalkingObjectives(const ConfigReader& problem) {
  WalkingObjectiveSpec spec;
  if (!problem.Has("objectives")) {
    for (const char* key : {"reference_point", "objective_weights", "target_speed"}) {
      if (problem.Has(key)) problem.Fail(key, "needs `objectives`, a list of objective names");
    }
    return spec;
  }
  spec.names = ReadNames(problem);
  std::vector<double> defaults;
  for (const std::string& n : spec.names) defaults.push_back(FindWalkingObjective(n)->reference);
  spec.reference = ReadPerObjective(problem, "reference_point", spec.names.size(), defaults);
  spec.weights = ReadWeights(problem, spec.names.size());
  spec.target_speed = ReadTargetSpeed(problem, spec.names);
  return spec;
}

double WalkingSpeed(const std::vector<RunRecord>& runs, double time_limit) {
  return Mean(
      runs,
      [](const RunRecord& r, double limit) {
        const double t = r.fell && limit > 0 ? std::max(limit, r.duration_s) : r.duration_s;
        return t > 0 ? r.dx / t : 0.0;
      },
      time_limit);
}

double CostOfTransport(const std::vector<RunRecord>& runs, double time_limit) {
  double work = 0, time = 0, weight = 0;
  for (const RunRecord& r : runs) {
    work += r.work_positive + r.work_negative;
    time += r.duration_s;
    weight += r.weight;
  }
  if (runs.empty() || time <= 0 || weight <= 0) return 0.0;
  weight /= static_cast<double>(runs.size());
  const double horizon = time_limit > 0 ? time_limit : time / static_cast<double>(runs.size());
  const double speed = std::max(WalkingSpeed(runs, time_limit), kMinDistancePerRun / horizon);
  return work / time / (weight * speed);
}

double WalkingObjectiveValue(const std::string& name, const std::vector<RunRecord>& runs,
                             double fitness, double time_limit, double target_speed) {
  if (name == "score") return fitness;
  if (name == "distance") {
    return Mean(
        runs, [](const RunRecord& r, double) { return r.distance; }, time_limit);
  }
  if (name == "speed") return WalkingSpeed(runs, time_limit);
  if (name == "speed_gap") return std::abs(WalkingSpeed(runs, time_limit) - target_speed);
  if (name == "cost_of_transport") return CostOfTransport(runs, time_limit);
  if (name == "drift") {
    return Mean(
        runs, [](const RunRecord& r, double) { return std::abs(r.dy); }, time_limit);
  }
  if (name == "fall_share") {
    return Mean(
        runs, [](const RunRecord& r, double) { return r.fell ? 1.0 : 0.0; }, time_limit);
  }
  throw std::invalid_argument("unknown walking objective '" + name + "'");
}

// WalkingProblem's objectives (problems/walking_problem.h).

void WalkingProblem::set_objectives(WalkingObjectiveSpec spec) {
  for (const std::string& n : spec.names) {
    if (!FindWalkingObjective(n)) throw std::invalid_argument("unknown walking objective " + n);
  }
  if (spec.reference.size() != spec.names.size()) {
    spec.reference.clear();
    for (const std::string& n : spec.names) {
      spec.reference.push_back(FindWalkingObjective(n)->reference);
    }
  }
  if (!spec.weights.empty() && spec.weights.size() != spec.names.size()) {
    throw std::invalid_argument("objective weights: one per objective");
  }
  spec_ = std::move(spec);
}

Sense WalkingProblem::sense() const {
  if (!spec_.weights.empty()) return Sense::kMinimize;
  return spec_.names.empty() ? Sense::kMaximize : FindWalkingObjective(spec_.names[0])->sense;
}

int WalkingProblem::NumObjectives() const {
  return std::max<int>(1, static_cast<int>(spec_.names.size()));
}

std::vector<std::string> WalkingProblem::ObjectiveNames() const {
  return spec_.names.empty() ? std::vector<std::string>{"score"} : spec_.names;
}

std::vector<Sense> WalkingProblem::ObjectiveSenses() const {
  std::vector<Sense> senses;
  for (const std::string& n : ObjectiveNames()) senses.push_back(FindWalkingObjective(n)->sense);
  return senses;
}

std::vector<double> WalkingProblem::ReferencePoint() const {
  if (spec_.names.size() < 2) return {};
  std::vector<double> minimised;
  for (size_t i = 0; i < spec_.names.size(); ++i) {
    minimised.push_back(
        MinimizedObjective(FindWalkingObjective(spec_.names[i])->sense, spec_.reference[i]));
  }
  return minimised;
}

std::vector<double> WalkingProblem::ObjectiveValues(const std::vector<RunRecord>& runs,
                                                    double score) const {
  std::vector<double> values;
  for (const std::string& n : spec_.names) {
    values.push_back(
        WalkingObjectiveValue(n, runs, score, env_.episode.time_limit, spec_.target_speed));
  }
  return values;
}

double WalkingProblem::FitnessOfRuns(const std::vector<RunRecord>& runs, double score) const {
  if (spec_.names.empty()) return score;
  const std::vector<double> values = ObjectiveValues(runs, score);
  const double f = spec_.weights.empty()
                       ? values.front()
                       : WeightedObjective(ObjectiveSenses(), spec_.weights, values);
  return std::isfinite(f) ? f : WorstFitness();
}

// The declared objectives of an evaluation scored by its mean paper score: the fitness
// becomes the first (or the weighted sum); residuals (the score's shortfalls) only stay when
// that is the score.
void WalkingProblem::SetObjectives(EvaluationRecord& record) const {
  if (spec_.names.empty() || !record.error.empty()) return;
  std::vector<double> values = ObjectiveValues(record.runs, record.fitness);
  record.fitness = spec_.weights.empty()
                       ? values.front()
                       : WeightedObjective(ObjectiveSenses(), spec_.weights, values);
  if (spec_.names.front() != "score" || !spec_.weights.empty()) record.residuals.clear();
  if (values.size() >= 2) record.objectives = std::move(values);
}

}  // namespace walkopt
