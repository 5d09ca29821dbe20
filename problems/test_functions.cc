#include "problems/test_functions.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace walkopt {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kSchwefelConstant = 418.9829;
constexpr double kSchwefelMinimizer = 420.9687;
constexpr double kStyblinskiMinimum = -39.16617;  // per dimension
constexpr double kStyblinskiMinimizer = -2.903534;
constexpr double kEllipsoidCondition = 1e6;

struct Bounds {
  double lower, upper;
};

Bounds BoundsOf(TestFunction::Kind kind) {
  using K = TestFunction::Kind;
  switch (kind) {
    case K::kSphere:
    case K::kEllipsoid:
    case K::kRastrigin:
      return {-5.12, 5.12};
    case K::kRosenbrock:
      return {-5.0, 10.0};
    case K::kAckley:
      return {-32.768, 32.768};
    case K::kGriewank:
      return {-600.0, 600.0};
    case K::kSchwefel:
      return {-500.0, 500.0};
    case K::kStyblinskiTang:
      return {-5.0, 5.0};
  }
  return {0, 0};
}

// Ellipsoid weight of coordinate i: condition number 1e6 between the first and the last.
double EllipsoidWeight(int i, int n) {
  return n == 1 ? 1.0 : std::pow(kEllipsoidCondition, static_cast<double>(i) / (n - 1));
}

}  // namespace

TestFunction::TestFunction(Kind kind, int dimension) : kind_(kind), dimension_(dimension) {
  if (dimension < 1) {
    throw std::invalid_argument("test function dimension must be >= 1, got " +
                                std::to_string(dimension));
  }
}

const std::vector<std::string>& TestFunction::Names() {
  // Same order as Kind.
  static const std::vector<std::string> names = {"sphere",    "ellipsoid",      "rosenbrock",
                                                 "rastrigin", "ackley",         "griewank",
                                                 "schwefel",  "styblinski_tang"};
  return names;
}

std::unique_ptr<TestFunction> TestFunction::Create(const std::string& name, int dimension) {
  const auto& names = Names();
  auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown test function '" + name + "' (known: " + list + ")");
  }
  return std::make_unique<TestFunction>(static_cast<Kind>(it - names.begin()), dimension);
}

std::string TestFunction::Name() const { return Names()[static_cast<int>(kind_)]; }

std::vector<double> TestFunction::Lower() const {
  return std::vector<double>(dimension_, BoundsOf(kind_).lower);
}

std::vector<double> TestFunction::Upper() const {
  return std::vector<double>(dimension_, BoundsOf(kind_).upper);
}

std::optional<double> TestFunction::KnownOptimum() const {
  return kind_ == Kind::kStyblinskiTang ? kStyblinskiMinimum * dimension_ : 0.0;
}

std::vector<double> TestFunction::KnownMinimizer() const {
  double v = 0.0;
  if (kind_ == Kind::kRosenbrock) v = 1.0;
  if (kind_ == Kind::kSchwefel) v = kSchwefelMinimizer;
  if (kind_ == Kind::kStyblinskiTang) v = kStyblinskiMinimizer;
  return std::vector<double>(dimension_, v);
}

std::unique_ptr<Problem> TestFunction::Clone() const {
  return std::make_unique<TestFunction>(*this);
}

double TestFunction::Value(const std::vector<double>& x) const {
  const int n = static_cast<int>(x.size());
  double sum = 0.0;
  switch (kind_) {
    case Kind::kSphere:
      for (double v : x) sum += v * v;
      return sum;
    case Kind::kEllipsoid:
      for (int i = 0; i < n; ++i) sum += EllipsoidWeight(i, n) * x[i] * x[i];
      return sum;
    case Kind::kRosenbrock:
      if (n == 1) return (1 - x[0]) * (1 - x[0]);
      for (int i = 0; i + 1 < n; ++i) {
        const double a = x[i + 1] - x[i] * x[i];
        sum += 100 * a * a + (1 - x[i]) * (1 - x[i]);
      }
      return sum;
    case Kind::kRastrigin:
      for (double v : x) sum += v * v - 10 * std::cos(kTwoPi * v);
      return 10.0 * n + sum;
    case Kind::kAckley: {
      double squares = 0.0, cosines = 0.0;
      for (double v : x) {
        squares += v * v;
        cosines += std::cos(kTwoPi * v);
      }
      // Grouped so that the value at 0 is exactly 0 rather than a rounding residue.
      const double e = std::exp(1.0);
      return 20.0 * (1.0 - std::exp(-0.2 * std::sqrt(squares / n))) + (e - std::exp(cosines / n));
    }
    case Kind::kGriewank: {
      double product = 1.0;
      for (int i = 0; i < n; ++i) {
        sum += x[i] * x[i] / 4000.0;
        product *= std::cos(x[i] / std::sqrt(i + 1.0));
      }
      return 1.0 + sum - product;
    }
    case Kind::kSchwefel:
      for (double v : x) sum += v * std::sin(std::sqrt(std::abs(v)));
      return kSchwefelConstant * n - sum;
    case Kind::kStyblinskiTang:
      for (double v : x) sum += v * v * v * v - 16 * v * v + 5 * v;
      return 0.5 * sum;
  }
  return 0.0;
}

std::vector<double> TestFunction::Residuals(const std::vector<double>& x, double value) const {
  const int n = static_cast<int>(x.size());
  std::vector<double> r;
  switch (kind_) {
    case Kind::kSphere:
      return x;
    case Kind::kEllipsoid:
      for (int i = 0; i < n; ++i) r.push_back(std::sqrt(EllipsoidWeight(i, n)) * x[i]);
      return r;
    case Kind::kRosenbrock:
      if (n == 1) return {1 - x[0]};
      for (int i = 0; i + 1 < n; ++i) {
        r.push_back(10 * (x[i + 1] - x[i] * x[i]));
        r.push_back(1 - x[i]);
      }
      return r;
    default:
      // Clamped: outside the bounds schwefel (and rounding elsewhere) can dip below f_opt.
      return {std::sqrt(std::max(0.0, value - *KnownOptimum()))};
  }
}

EvaluationRecord TestFunction::DoEvaluate(const std::vector<double>& x, uint64_t /*seed*/) {
  EvaluationRecord record;
  record.fitness = Value(x);
  record.residuals = Residuals(x, record.fitness);
  return record;
}

}  // namespace walkopt
