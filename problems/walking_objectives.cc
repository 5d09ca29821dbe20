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
      {"score", Sense::kMaximize, 0.0}, {"distance", Sense::kMaximize, 0.0},
      {"speed", Sense::kMaximize, 0.0}, {"cost_of_transport", Sense::kMinimize, 5.0},
      {"drift", Sense::kMinimize, 1.0}, {"fall_share", Sense::kMinimize, 1.0},
  };
  return objectives;
}

const WalkingObjective* FindWalkingObjective(const std::string& name) {
  for (const WalkingObjective& o : WalkingObjectives()) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

std::vector<std::string> ReadWalkingObjectives(const ConfigReader& problem,
                                               std::vector<double>* reference) {
  if (!problem.Has("objectives")) {
    if (problem.Has("reference_point")) {
      problem.Fail("reference_point", "needs `objectives`, a list of objective names");
    }
    return {};
  }
  const std::vector<std::string> names = problem.GetStringList("objectives", {});
  if (names.empty()) problem.Fail("objectives", "must list at least one objective");
  std::vector<std::string> known;
  for (const WalkingObjective& o : WalkingObjectives()) known.push_back(o.name);
  std::vector<double> defaults;
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string key = "objectives[" + std::to_string(i) + "]";
    const WalkingObjective* o = FindWalkingObjective(names[i]);
    if (!o) {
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
    defaults.push_back(o->reference);
  }
  const std::vector<double> ref = problem.GetDoubleList("reference_point", defaults);
  if (ref.size() != names.size()) {
    problem.Fail("reference_point", "has " + std::to_string(ref.size()) + " values; " +
                                        std::to_string(names.size()) + " objectives are listed");
  }
  for (double v : ref) {
    if (!std::isfinite(v)) problem.Fail("reference_point", "holds a value that is not finite");
  }
  if (reference) *reference = ref;
  return names;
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
                             double fitness, double time_limit) {
  if (name == "score") return fitness;
  if (name == "distance") {
    return Mean(
        runs, [](const RunRecord& r, double) { return r.distance; }, time_limit);
  }
  if (name == "speed") return WalkingSpeed(runs, time_limit);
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

void WalkingProblem::set_objectives(std::vector<std::string> names, std::vector<double> reference) {
  for (const std::string& n : names) {
    if (!FindWalkingObjective(n)) throw std::invalid_argument("unknown walking objective " + n);
  }
  if (reference.size() != names.size()) {
    reference.clear();
    for (const std::string& n : names) reference.push_back(FindWalkingObjective(n)->reference);
  }
  objectives_ = std::move(names);
  reference_ = std::move(reference);
}

Sense WalkingProblem::sense() const {
  return objectives_.empty() ? Sense::kMaximize : FindWalkingObjective(objectives_[0])->sense;
}

int WalkingProblem::NumObjectives() const {
  return std::max<int>(1, static_cast<int>(objectives_.size()));
}

std::vector<std::string> WalkingProblem::ObjectiveNames() const {
  return objectives_.empty() ? std::vector<std::string>{"score"} : objectives_;
}

std::vector<Sense> WalkingProblem::ObjectiveSenses() const {
  std::vector<Sense> senses;
  for (const std::string& n : ObjectiveNames()) senses.push_back(FindWalkingObjective(n)->sense);
  return senses;
}

std::vector<double> WalkingProblem::ReferencePoint() const {
  if (objectives_.size() < 2) return {};
  std::vector<double> minimised;
  for (size_t i = 0; i < objectives_.size(); ++i) {
    minimised.push_back(
        MinimizedObjective(FindWalkingObjective(objectives_[i])->sense, reference_[i]));
  }
  return minimised;
}

// The declared objectives of an evaluation scored by its mean paper score: the fitness
// becomes the first; residuals (the score's shortfalls) only stay when that is the score.
void WalkingProblem::SetObjectives(EvaluationRecord& record) const {
  if (objectives_.empty() || !record.error.empty()) return;
  std::vector<double> values;
  for (const std::string& n : objectives_) {
    values.push_back(
        WalkingObjectiveValue(n, record.runs, record.fitness, env_.episode.time_limit));
  }
  record.fitness = values.front();
  if (objectives_.front() != "score") record.residuals.clear();
  if (values.size() >= 2) record.objectives = std::move(values);
}

}  // namespace walkopt
