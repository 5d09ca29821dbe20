#include "problems/noisy_problem.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace walkopt {
namespace {

// SplitMix64 (Steele, Lea & Flood 2014): a local generator, because problems/ must not depend
// on optimizers/ (where walkopt::Rng lives).
uint64_t SplitMix64(uint64_t& state) {
  uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

NoisyProblem::NoisyProblem(std::unique_ptr<Problem> inner, double stddev)
    : inner_(std::move(inner)), stddev_(stddev) {
  if (!inner_) throw std::invalid_argument("noisy problem: no inner problem");
  if (!(stddev >= 0) || !std::isfinite(stddev)) {
    throw std::invalid_argument("noise stddev must be finite and >= 0");
  }
}

std::unique_ptr<Problem> NoisyProblem::Clone() const {
  return std::make_unique<NoisyProblem>(inner_->Clone(), stddev_);
}

double NoisyProblem::StandardNormal(uint64_t seed) {
  uint64_t state = seed;
  // Box-Muller from 53-bit uniforms; u1 in (0, 1] keeps the log finite.
  const double u1 = static_cast<double>((SplitMix64(state) >> 11) + 1) * 0x1.0p-53;
  const double u2 = static_cast<double>(SplitMix64(state) >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

EvaluationRecord NoisyProblem::DoEvaluate(const std::vector<double>& x, uint64_t seed) {
  EvaluationRecord record = inner_->Evaluate(x, seed);
  record.residuals.clear();
  if (record.error.empty()) record.fitness += stddev_ * StandardNormal(seed);
  return record;
}

}  // namespace walkopt
