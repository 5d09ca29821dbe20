#include "problems/problem.h"

#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>
#include <string>

namespace walkopt {

std::map<std::string, double> Problem::NamedGenes(const std::vector<double>& x) const {
  std::map<std::string, double> genes;
  const std::vector<std::string> names = VariableNames();
  for (size_t i = 0; i < names.size() && i < x.size(); ++i) genes[names[i]] = x[i];
  return genes;
}

std::vector<double> Problem::CompressGenes(const std::map<std::string, double>&) const {
  throw std::logic_error(Name() + " has no genome to read named genes with");
}

std::vector<std::string> Problem::VariableNames() const {
  std::vector<std::string> names;
  for (int i = 0; i < Dimension(); ++i) names.push_back("x" + std::to_string(i));
  return names;
}

std::vector<std::string> Problem::ObjectiveNames() const {
  std::vector<std::string> names;
  for (int i = 1; i <= NumObjectives(); ++i) names.push_back("f" + std::to_string(i));
  return names;
}

std::vector<Sense> Problem::ObjectiveSenses() const {
  return std::vector<Sense>(static_cast<size_t>(NumObjectives()), sense());
}

namespace {

double WorstIn(Sense sense) {
  // The walking score is >= 1 for any episode, so 0 is below every real result.
  return sense == Sense::kMaximize ? 0.0 : std::numeric_limits<double>::max();
}

}  // namespace

double Problem::WorstFitness() const { return WorstIn(sense()); }

EvaluationRecord Problem::Evaluate(const std::vector<double>& x, uint64_t seed) {
  if (static_cast<int>(x.size()) != Dimension()) {
    EvaluationRecord r;
    r.fitness = WorstFitness();
    r.error = "genome has " + std::to_string(x.size()) + " values, problem needs " +
              std::to_string(Dimension());
    CompleteObjectives(r);
    return r;
  }
  for (double v : x) {
    if (!std::isfinite(v)) {
      EvaluationRecord r;
      r.fitness = WorstFitness();
      r.error = "genome contains a non-finite value";
      CompleteObjectives(r);
      return r;
    }
  }
  EvaluationRecord r;
  // One evaluation that throws (a bad gene combination, a simulator error) is a scored failure
  // with its message, never the end of the study running it.
  try {
    r = DoEvaluate(x, seed);
  } catch (const std::exception& e) {
    r = EvaluationRecord();
    r.fitness = WorstFitness();
    r.error = std::string("evaluation failed: ") + e.what();
  } catch (...) {
    r = EvaluationRecord();
    r.fitness = WorstFitness();
    r.error = "evaluation failed: unknown exception";
  }
  if (!std::isfinite(r.fitness)) {
    r.fitness = WorstFitness();
    if (r.error.empty()) r.error = "objective was not finite";
  }
  CompleteObjectives(r);
  return r;
}

void Problem::CompleteObjectives(EvaluationRecord& r) const {
  const int m = NumObjectives();
  if (m < 2) return;
  // A failed evaluation is the worst in every objective; a non-finite one in that objective.
  const std::vector<Sense> senses = ObjectiveSenses();
  if (!r.error.empty() || static_cast<int>(r.objectives.size()) != m) {
    r.objectives.resize(static_cast<size_t>(m));
    for (int i = 0; i < m; ++i) r.objectives[i] = WorstIn(senses[i]);
    if (r.error.empty()) r.error = "evaluation gave the wrong number of objectives";
  }
  for (int i = 0; i < m; ++i) {
    if (!std::isfinite(r.objectives[i])) r.objectives[i] = WorstIn(senses[i]);
  }
  const std::vector<double> weights = ObjectiveWeights();
  if (weights.empty()) {
    r.fitness = r.objectives.front();
    return;
  }
  // A worst objective (the largest double) weighs in as the worst fitness, not as infinity.
  r.fitness = r.error.empty() ? WeightedObjective(senses, weights, r.objectives) : WorstFitness();
  if (!std::isfinite(r.fitness)) r.fitness = WorstFitness();
}

double MinimizedObjective(Sense sense, double fitness) {
  return sense == Sense::kMaximize ? -fitness : fitness;
}

double FitnessFromObjective(Sense sense, double objective) {
  return sense == Sense::kMaximize ? -objective : objective;
}

}  // namespace walkopt

namespace walkopt {

double WeightedObjective(const std::vector<Sense>& senses, const std::vector<double>& weights,
                         const std::vector<double>& objectives) {
  double sum = 0;
  for (size_t i = 0; i < objectives.size() && i < weights.size(); ++i) {
    if (weights[i] == 0) continue;  // an unweighted objective cannot spoil the sum
    sum += weights[i] *
           MinimizedObjective(i < senses.size() ? senses[i] : senses.front(), objectives[i]);
  }
  return sum;
}

std::vector<double> MinimizedObjectives(const std::vector<Sense>& senses,
                                        const EvaluationRecord& record) {
  std::vector<double> f =
      record.objectives.empty() ? std::vector<double>{record.fitness} : record.objectives;
  for (size_t i = 0; i < f.size(); ++i) {
    f[i] = MinimizedObjective(i < senses.size() ? senses[i] : senses.front(), f[i]);
  }
  return f;
}

}  // namespace walkopt
