#include "problems/multi_objective_functions.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace walkopt {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kFrontGridSteps = 1 << 20;

// The zdt fronts as f2 of f1 on [0, 1] (g = 1).
double ZdtFront(MultiObjectiveFunction::Kind kind, double f1) {
  using K = MultiObjectiveFunction::Kind;
  if (kind == K::kZdt1) return 1 - std::sqrt(f1);
  if (kind == K::kZdt2) return 1 - f1 * f1;
  return 1 - std::sqrt(f1) - f1 * std::sin(10 * kPi * f1);
}

// The area the curve (t, front(t)), t in [0, 1], dominates up to (r1, r2): at abscissa a, the
// region reaches down to the lowest value of the curve at t <= a (midpoint rule).
double ZdtFrontHypervolume(MultiObjectiveFunction::Kind kind, double r1, double r2) {
  if (r1 <= 0) return 0;
  const double step = r1 / kFrontGridSteps;
  double lowest = INFINITY, area = 0;
  for (int i = 0; i < kFrontGridSteps; ++i) {
    const double a = (i + 0.5) * step;
    if (a <= 1) lowest = std::min(lowest, ZdtFront(kind, a));
    area += std::max(0.0, r2 - lowest) * step;
  }
  return area;
}

}  // namespace

const std::vector<std::string>& MultiObjectiveFunction::Names() {
  static const std::vector<std::string> names = {"zdt1", "zdt2", "zdt3", "dtlz2"};  // as Kind
  return names;
}

std::vector<double> MultiObjectiveFunction::DefaultReference(int objectives) {
  return std::vector<double>(static_cast<size_t>(std::max(objectives, 0)), 1.1);
}

MultiObjectiveFunction::MultiObjectiveFunction(Kind kind, int dimension, int objectives,
                                               std::vector<double> reference)
    : kind_(kind),
      dimension_(dimension),
      objectives_(objectives),
      reference_(std::move(reference)) {
  if (kind != Kind::kDtlz2 && objectives != 2) {
    throw std::invalid_argument(Name() + " has 2 objectives, not " + std::to_string(objectives));
  }
  if (objectives < 2) {
    throw std::invalid_argument("dtlz2 needs >= 2 objectives, got " + std::to_string(objectives));
  }
  const int least = kind == Kind::kDtlz2 ? objectives : 2;
  if (dimension < least || dimension > 1000000) {
    throw std::invalid_argument(Name() + " needs a dimension between " + std::to_string(least) +
                                " and 1000000, got " + std::to_string(dimension));
  }
  if (reference_.empty()) reference_ = DefaultReference(objectives);
  if (static_cast<int>(reference_.size()) != objectives) {
    throw std::invalid_argument("reference point has " + std::to_string(reference_.size()) +
                                " values, the problem has " + std::to_string(objectives) +
                                " objectives");
  }
  for (double v : reference_) {
    if (!std::isfinite(v)) throw std::invalid_argument("reference point has a non-finite value");
  }
  known_hypervolume_ = FrontHypervolume();
}

std::unique_ptr<MultiObjectiveFunction> MultiObjectiveFunction::Create(
    const std::string& name, int dimension, int objectives, std::vector<double> reference) {
  const auto& names = Names();
  auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown multi-objective function '" + name + "' (known: " + list +
                                ")");
  }
  return std::make_unique<MultiObjectiveFunction>(static_cast<Kind>(it - names.begin()), dimension,
                                                  objectives, std::move(reference));
}

std::string MultiObjectiveFunction::Name() const { return Names()[static_cast<int>(kind_)]; }

std::unique_ptr<Problem> MultiObjectiveFunction::Clone() const {
  return std::make_unique<MultiObjectiveFunction>(*this);
}

std::optional<double> MultiObjectiveFunction::FrontHypervolume() const {
  if (kind_ != Kind::kDtlz2) return ZdtFrontHypervolume(kind_, reference_[0], reference_[1]);
  // The box [0, r] minus the unit ball's positive orthant, which it contains when r >= 1.
  double box = 1;
  for (double r : reference_) {
    if (r < 1) return std::nullopt;
    box *= r;
  }
  const double m = objectives_;
  const double ball = std::pow(kPi, m / 2) / std::tgamma(m / 2 + 1);
  return box - ball / std::pow(2.0, m);
}

std::vector<double> MultiObjectiveFunction::Values(const std::vector<double>& x) const {
  const int n = static_cast<int>(x.size());
  if (kind_ != Kind::kDtlz2) {
    double sum = 0;
    for (int i = 1; i < n; ++i) sum += x[i];
    const double g = 1 + 9 * sum / (n - 1), ratio = x[0] / g;
    double h = 1 - std::sqrt(ratio);
    if (kind_ == Kind::kZdt2) h = 1 - ratio * ratio;
    if (kind_ == Kind::kZdt3) h -= ratio * std::sin(10 * kPi * x[0]);
    return {x[0], g * h};
  }
  const int m = objectives_;
  double g = 0;
  for (int i = m - 1; i < n; ++i) g += (x[i] - 0.5) * (x[i] - 0.5);
  std::vector<double> f(static_cast<size_t>(m), 1 + g);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < m - 1 - i; ++j) f[i] *= std::cos(x[j] * kPi / 2);
    if (i > 0) f[i] *= std::sin(x[m - 1 - i] * kPi / 2);
  }
  return f;
}

EvaluationRecord MultiObjectiveFunction::DoEvaluate(const std::vector<double>& x,
                                                    uint64_t /*seed*/) {
  EvaluationRecord record;
  record.objectives = Values(x);
  record.fitness = record.objectives.front();
  return record;
}

}  // namespace walkopt
