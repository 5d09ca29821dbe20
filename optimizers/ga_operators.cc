#include "optimizers/ga_operators.h"

#include <algorithm>
#include <cmath>

namespace walkopt {

std::pair<double, double> BlxInterval(double a, double b, double alpha) {
  const double d = std::abs(a - b);
  return {std::min(a, b) - alpha * d, std::max(a, b) + alpha * d};
}

Vector BlxCrossover(const Vector& mom, const Vector& dad, double alpha, Rng& rng) {
  Vector child(mom.size());
  for (size_t i = 0; i < mom.size(); ++i) {
    const auto [lo, hi] = BlxInterval(mom[i], dad[i], alpha);
    child[i] = rng.Uniform(lo, hi);
  }
  return child;
}

int GaussianMutation(Vector& x, const Bounds& bounds, double probability, const Vector& stddev,
                     Rng& rng) {
  if (probability <= 0) return 0;
  int mutated = 0;
  // GAlib walks the genes from last to first; the order only matters for the random stream.
  for (size_t k = x.size(); k-- > 0;) {
    if (rng.Uniform() < probability) {
      x[k] = std::clamp(x[k] + stddev[k] * rng.Normal(), bounds.lower[k], bounds.upper[k]);
      ++mutated;
    }
  }
  return mutated;
}

LinearScalingCoefficients LinearScalingPrescale(double max, double average, double min,
                                                double multiplier) {
  const double c = multiplier;
  LinearScalingCoefficients k;
  if (average == max) return k;  // all the same: no scaling
  if (min > (c * average - max) / (c - 1.0)) {
    const double delta = max - average;
    k.a = (c - 1.0) * average / delta;
    k.b = average * (max - c * average) / delta;
  } else {  // stretch so the minimum maps to 0
    const double delta = average - min;
    k.a = average / delta;
    k.b = -min * average / delta;
  }
  return k;
}

Vector LinearScaling(const Vector& raw_fitness, double multiplier) {
  double lo = 0, hi = 0, sum = 0;
  int finite = 0;
  for (double r : raw_fitness) {
    if (!std::isfinite(r)) continue;
    lo = finite == 0 ? r : std::min(lo, r);
    hi = finite == 0 ? r : std::max(hi, r);
    sum += r;
    ++finite;
  }
  Vector scaled(raw_fitness.size(), 0.0);
  if (finite == 0) return scaled;
  const double shift = lo < 0 ? -lo : 0.0;
  const double avg = sum / finite + shift;
  const LinearScalingCoefficients k =
      LinearScalingPrescale(hi + shift, avg, lo + shift, multiplier);
  for (size_t i = 0; i < raw_fitness.size(); ++i) {
    if (!std::isfinite(raw_fitness[i])) continue;
    scaled[i] = std::max(0.0, k.a * (raw_fitness[i] + shift) + k.b);
  }
  return scaled;
}

size_t RouletteWheelSelect(const Vector& weights, Rng& rng) {
  double total = 0;
  for (double w : weights) total += w;
  if (!(total > 0)) return static_cast<size_t>(rng.UniformInt(0, weights.size() - 1));
  const double cutoff = rng.Uniform() * total;
  double cumulative = 0;
  for (size_t i = 0; i < weights.size(); ++i) {
    cumulative += weights[i];
    if (cutoff < cumulative) return i;
  }
  // Rounding can leave the cutoff at the very end: take the last individual with weight.
  for (size_t i = weights.size(); i-- > 0;) {
    if (weights[i] > 0) return i;
  }
  return weights.size() - 1;
}

size_t TournamentSelect(const Vector& objectives, int size, Rng& rng) {
  const int64_t last = static_cast<int64_t>(objectives.size()) - 1;
  size_t winner = static_cast<size_t>(rng.UniformInt(0, last));
  for (int k = 1; k < size; ++k) {
    const size_t other = static_cast<size_t>(rng.UniformInt(0, last));
    if (objectives[other] < objectives[winner]) winner = other;
  }
  return winner;
}

}  // namespace walkopt
