#ifndef WALKOPT_OPTIMIZERS_GA_OPERATORS_H_
#define WALKOPT_OPTIMIZERS_GA_OPERATORS_H_

#include <cstddef>
#include <utility>

#include "optimizers/rng.h"
#include "optimizers/types.h"

namespace walkopt {

// The genetic operators of GAlib 2.4.7 that the paper's authors used, as free functions so each
// can be tested on its own. The GA itself is in ga.h.

// BLX-alpha interval for one gene: [min - alpha d, max + alpha d] with d = |a - b|.
std::pair<double, double> BlxInterval(double a, double b, double alpha);

// One blend-crossover child: every gene drawn uniformly from its BLX interval, independently of
// any other child (GARealBlendCrossover). Not clipped: the child may leave the bounds.
Vector BlxCrossover(const Vector& mom, const Vector& dad, double alpha, Rng& rng);

// GARealGaussianMutator: each gene mutates with `probability`; the new value is drawn from
// N(old, stddev[i]) and clamped to the gene's bounds. Returns the number of mutated genes.
// (GAlib switches to "mutate exactly p * n random genes" when p * n >= 1; with the paper's
// 10 genes and p = 0.05 it always flips a coin per gene, as here.)
int GaussianMutation(Vector& x, const Bounds& bounds, double probability, const Vector& stddev,
                     Rng& rng);

// Slope and intercept of GALinearScaling::evaluate: scaled = a * raw + b keeps the average,
// makes max = multiplier * average, and when that would drive the minimum below zero
// stretches instead so the minimum maps to 0. All-equal populations map to themselves.
struct LinearScalingCoefficients {
  double a = 1;
  double b = 0;
};
LinearScalingCoefficients LinearScalingPrescale(double max, double average, double min,
                                                double multiplier);

// Linear scaling of raw fitness (higher is better) for roulette selection. GAlib refuses
// negative raw scores (it zeroes every fitness, so selection turns uniform); here negative
// populations are shifted so their minimum is 0 first, which leaves GAlib's result unchanged
// for the paper's positive walking scores. Non-finite raw values (failed evaluations) get
// fitness 0 and stay out of the statistics. Negative scaled values are truncated to 0.
Vector LinearScaling(const Vector& raw_fitness, double multiplier);

// Fitness-proportionate choice; uniform when every weight is 0.
size_t RouletteWheelSelect(const Vector& weights, Rng& rng);

// `size` contestants drawn uniformly with replacement; the lowest objective wins (ties: the
// first drawn). Unlike GAlib's GATournamentSelector, which draws two by roulette, this is the
// textbook tournament whose pressure is set by the size.
size_t TournamentSelect(const Vector& objectives, int size, Rng& rng);

}  // namespace walkopt

#endif  // WALKOPT_OPTIMIZERS_GA_OPERATORS_H_
