#ifndef WALKOPT_STUDY_RUN_STATISTICS_H_
#define WALKOPT_STUDY_RUN_STATISTICS_H_

#include <cstdint>
#include <optional>
#include <vector>

namespace walkopt {

// Quantile with linear interpolation between order statistics (R type 7, numpy's default):
// p = 0 is the minimum, p = 1 the maximum. NaN for an empty input.
double Quantile(std::vector<double> values, double p);
double Median(std::vector<double> values);

struct Quartiles {
  double q1 = 0;
  double median = 0;
  double q3 = 0;
};
Quartiles ComputeQuartiles(std::vector<double> values);

// Box-plot statistics with Tukey whiskers: the whiskers end at the most extreme values within
// 1.5 IQR of the box; values beyond them are outliers.
struct BoxStats {
  Quartiles quartiles;
  double whisker_low = 0;
  double whisker_high = 0;
  std::vector<double> outliers;
  int count = 0;
};
BoxStats ComputeBoxStats(std::vector<double> values);

// Best-so-far trace of one run: one point per improvement, `evaluation` counting from 1.
struct TracePoint {
  int64_t evaluation = 0;
  double best = 0;
};

// First evaluation whose best-so-far objective is <= target (minimisation), if any.
std::optional<int64_t> EvaluationsToTarget(const std::vector<TracePoint>& trace, double target);

// What aRT and the ECDF need of one run.
struct RunLength {
  int64_t evaluations = 0;                 // evaluations the run spent
  std::optional<int64_t> evals_to_target;  // set when the run reached the target
};

double SuccessRate(const std::vector<RunLength>& runs);

// COCO's average running time: evaluations summed over all runs (a successful run counts its
// evaluations to the target, an unsuccessful one all it spent) over the number of successes.
// +inf without a success (and for no runs at all).
double AverageRunningTime(const std::vector<RunLength>& runs);

// Empirical run-length distribution: after `evaluations` evaluations, `fraction` of all runs
// had reached the target. One point per distinct success count, ascending; a step function.
struct EcdfPoint {
  int64_t evaluations = 0;
  double fraction = 0;
};
std::vector<EcdfPoint> Ecdf(const std::vector<RunLength>& runs);

// About `points` evaluation counts spaced evenly in log from 1 to `max_evaluations`, rounded,
// distinct, ascending, always ending at `max_evaluations` (empty when it is < 1).
std::vector<int64_t> LogEvaluationGrid(int64_t max_evaluations, int points);

// Best-so-far of several runs compared at common evaluation counts. At a grid evaluation e, a
// run's value is that of its last trace point with evaluation <= e (a step function, carried
// flat after its last improvement); a run with no point yet is left out there, and a grid
// point no run has a value at is dropped. The values are taken as given, in either sense.
struct ConvergencePoint {
  int64_t evaluation = 0;
  int runs = 0;  // runs with a value at this evaluation
  double median = 0;
  double min = 0;
  double max = 0;
};
std::vector<ConvergencePoint> Convergence(const std::vector<std::vector<TracePoint>>& traces,
                                          const std::vector<int64_t>& grid);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_RUN_STATISTICS_H_
