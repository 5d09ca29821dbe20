// Random genomes for the walking problem: drawn from the genome's box and far beyond it, some
// with NaN and inf entries. Shared by the fast and the slow random-genome tests.
#ifndef WALKOPT_TESTS_PROBLEMS_RANDOM_GENOMES_H_
#define WALKOPT_TESTS_PROBLEMS_RANDOM_GENOMES_H_

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "base/config_reader.h"
#include "problems/walking_problem.h"

namespace walkopt::random_genomes {

// Genome i: box (i % 4 == 0), 10x the box's width around it (1), 1e6 x the width (2), or one
// entry NaN, +inf or -inf (3).
inline std::vector<double> Draw(const Problem& p, int i, std::mt19937_64& rng) {
  const std::vector<double> lo = p.Lower(), hi = p.Upper();
  std::vector<double> x(lo.size());
  const double widen[] = {0.0, 10.0, 1e6, 1.0};
  for (size_t k = 0; k < x.size(); ++k) {
    const double width = std::max(hi[k] - lo[k], 1e-3);
    const double pad = widen[i % 4] * width;
    x[k] = std::uniform_real_distribution<double>(lo[k] - pad, hi[k] + pad)(rng);
  }
  if (i % 4 == 3) {
    const double specials[] = {std::numeric_limits<double>::quiet_NaN(),
                               std::numeric_limits<double>::infinity(),
                               -std::numeric_limits<double>::infinity()};
    x[rng() % x.size()] = specials[(i / 4) % 3];
  }
  return x;
}

struct Tally {
  int evaluated = 0, errors = 0, non_finite = 0, falls = 0, blow_ups = 0;
};

// The physics the genomes run under: the default (the full servo solve at the default step),
// and the cheaper diagonal servo solve at 2 ms, the one of the 10,000-genome run.
inline constexpr const char* kDefaultPhysics = "{}";
inline constexpr const char* kDiagonalAt2ms = "{servo_solve: diagonal, integrator: {step: 0.002}}";

inline void Print(const char* physics, const Tally& t) {
  std::cout << t.evaluated << " genomes under " << physics << ": " << t.errors
            << " reported in error (" << t.non_finite << " NaN/inf), " << t.falls << " falls, "
            << t.blow_ups << " blow-ups\n";
}

// Evaluates `count` genomes on short episodes under the env settings `env`; every record must
// be finite data: a finite fitness, finite run fields, and a reason for anything that did not
// walk.
inline Tally Check(int count, uint64_t seed, const std::string& env = kDiagonalAt2ms) {
  const YAML::Node node =
      YAML::Load("{type: walking, runs: 1, episode: {time_limit: 1.5}, env: " + env + "}");
  auto problem = WalkingProblem::FromConfig(ConfigReader(node, "random.yaml", "problem"));
  std::mt19937_64 rng(seed);
  Tally tally;
  for (int i = 0; i < count; ++i) {
    const std::vector<double> x = Draw(*problem, i, rng);
    const EvaluationRecord r = problem->Evaluate(x, seed + i);
    ++tally.evaluated;
    EXPECT_TRUE(std::isfinite(r.fitness)) << "genome " << i;
    if (!r.error.empty()) {
      ++tally.errors;
      tally.non_finite += i % 4 == 3;
      if (tally.errors <= 3 || i % 4 != 3) std::cout << "genome " << i << ": " << r.error << "\n";
      EXPECT_EQ(r.fitness, problem->WorstFitness()) << "genome " << i << ": " << r.error;
      continue;
    }
    for (const RunRecord& run : r.runs) {
      for (double v : {run.duration_s, run.dx, run.dy, run.distance, run.vx, run.score}) {
        EXPECT_TRUE(std::isfinite(v)) << "genome " << i << " end " << run.end_reason;
      }
      EXPECT_FALSE(run.end_reason.empty()) << "genome " << i;
      tally.falls += run.fell;
      tally.blow_ups += run.blew_up;
      if (run.blew_up) {
        EXPECT_TRUE(run.fell) << "a blow-up is scored as a fall, genome " << i;
      }
    }
    if (i % 4 == 3) {
      EXPECT_FALSE(r.error.empty()) << "non-finite genome " << i << " not reported";
    }
  }
  return tally;
}

}  // namespace walkopt::random_genomes

#endif  // WALKOPT_TESTS_PROBLEMS_RANDOM_GENOMES_H_
