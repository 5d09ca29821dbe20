// The paper's GA (optimizers/ga.*) against GAlib 2.4.7 itself (Debian's libga-dev) on the same
// settings: GASteadyStateGA, population 150, replacement 0.8, crossover 0.9 (BLX-0.5,
// GARealBlendCrossover), per-gene Gaussian mutation 0.05 with unit steps clamped to the bounds
// (GARealGaussianMutator), roulette selection on linear scaling 1.2, unmutated copies not
// evaluated again. Both maximise the same score, 1 / (1 + f) (positive, as GAlib's scaling
// requires), over 11 seeds; the median best f of each must be within kRatio of the other.
#define INSTANTIATE_REAL_GENOME  // this file holds GAlib's float-genome specialisations
#include <ga/GARealGenome.h>
#include <ga/GASStateGA.h>
#include <ga/GAScaling.h>
#include <ga/GASelector.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <numbers>
#include <vector>

#include "optimizers/ga.h"
#include "tests/optimizers/test_objectives.h"

namespace walkopt {
namespace {

constexpr int kDimension = 10;  // the paper's genome has 10 genes
constexpr int kGenerations = 30;
constexpr int kSeeds = 11;
// Medians of 11 runs of two implementations of one stochastic algorithm, with different random
// streams (GAlib's genes are floats). Measured: walkopt / GAlib = 1.03 (sphere), 1.13
// (Rastrigin), 1.03 (Rosenbrock). Within 1.5 either way. Changing one of walkopt's settings
// breaks that on at least one function: BLX-0 (0.30 on the sphere), tournament selection
// (0.17), elitism 10 (6.9), mutation 0.1 (1.8). Linear scaling 1.2 selects so weakly that
// leaving it out (1.19) is not detected.
constexpr double kRatio = 1.5;

using Function = std::function<double(const Vector&)>;

double Rastrigin(const Vector& x) {
  double s = 10.0 * static_cast<double>(x.size());
  for (double v : x) s += v * v - 10.0 * std::cos(2 * std::numbers::pi * v);
  return s;
}

const Function* galib_function = nullptr;  // GAlib's objective is a plain function pointer

float GalibScore(GAGenome& g) {
  const auto& genome = static_cast<GARealGenome&>(g);
  Vector x(genome.length());
  for (int i = 0; i < genome.length(); ++i) x[i] = genome.gene(i);
  return static_cast<float>(1.0 / (1.0 + (*galib_function)(x)));
}

double GalibBest(const Function& f, double lo, double hi, unsigned seed) {
  galib_function = &f;
  GARandomSeed(seed);
  GARealAlleleSet alleles(static_cast<float>(lo), static_cast<float>(hi));
  GARealGenome genome(kDimension, alleles, GalibScore);
  genome.crossover(GARealBlendCrossover);
  genome.mutator(GARealGaussianMutator);
  GASteadyStateGA ga(genome);
  ga.populationSize(150);
  ga.pReplacement(0.8);
  ga.pCrossover(0.9);
  ga.pMutation(0.05);
  ga.scaling(GALinearScaling(1.2));
  ga.selector(GARouletteWheelSelector());
  ga.nGenerations(kGenerations);
  ga.evolve(seed);
  const auto& best = static_cast<const GARealGenome&>(ga.statistics().bestIndividual());
  Vector x(best.length());
  for (int i = 0; i < best.length(); ++i) x[i] = best.gene(i);
  return f(x);
}

double WalkoptBest(const Function& f, double lo, double hi, uint64_t seed) {
  SteadyStateGa ga;  // the defaults are the settings above
  ga.Initialize(testing::Box(kDimension, lo, hi), seed);
  while (ga.generation() < kGenerations) {
    const std::vector<Vector> xs = ga.Ask(std::numeric_limits<int64_t>::max());
    std::vector<double> objectives;
    for (const Vector& x : xs) objectives.push_back(-1.0 / (1.0 + f(x)));
    ga.Tell(xs, objectives);
  }
  return f(ga.BestX());
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void ExpectMediansAgree(const char* name, const Function& f, double lo, double hi) {
  std::vector<double> galib, walkopt;
  for (int s = 1; s <= kSeeds; ++s) {
    galib.push_back(GalibBest(f, lo, hi, 1000 + s));
    walkopt.push_back(WalkoptBest(f, lo, hi, 1000 + s));
  }
  const double g = Median(galib), w = Median(walkopt);
  std::cout << name << ": median best after " << kGenerations << " generations, " << kSeeds
            << " seeds: GAlib " << g << ", walkopt " << w << " (ratio " << w / g << ")\n";
  EXPECT_LT(w, kRatio * g) << name;
  EXPECT_GT(w, g / kRatio) << name;
}

TEST(GalibReferenceTest, ShiftedSphereMedianBestMatchesGalibs) {
  ExpectMediansAgree("shifted sphere", testing::ShiftedSphere, -5, 5);
}

TEST(GalibReferenceTest, RastriginMedianBestMatchesGalibs) {
  ExpectMediansAgree("Rastrigin", Rastrigin, -5.12, 5.12);
}

TEST(GalibReferenceTest, RosenbrockMedianBestMatchesGalibs) {
  ExpectMediansAgree("Rosenbrock", testing::Rosenbrock, -2, 2);
}

}  // namespace
}  // namespace walkopt
