#include "study/run/statistics.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>

namespace walkopt {

double Quantile(std::vector<double> values, double p) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double h = std::clamp(p, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(h));
  const size_t hi = std::min(lo + 1, values.size() - 1);
  const double frac = h - static_cast<double>(lo);
  // Written so that equal neighbours (including infinities) give that value, not NaN.
  if (frac == 0 || values[lo] == values[hi]) return values[lo];
  return values[lo] + frac * (values[hi] - values[lo]);
}

double Median(std::vector<double> values) { return Quantile(std::move(values), 0.5); }

Quartiles ComputeQuartiles(std::vector<double> values) {
  Quartiles q;
  q.q1 = Quantile(values, 0.25);
  q.median = Quantile(values, 0.5);
  q.q3 = Quantile(std::move(values), 0.75);
  return q;
}

BoxStats ComputeBoxStats(std::vector<double> values) {
  BoxStats box;
  box.count = static_cast<int>(values.size());
  if (values.empty()) return box;
  std::sort(values.begin(), values.end());
  box.quartiles = ComputeQuartiles(values);
  const double iqr = box.quartiles.q3 - box.quartiles.q1;
  const double lo_fence = box.quartiles.q1 - 1.5 * iqr;
  const double hi_fence = box.quartiles.q3 + 1.5 * iqr;
  box.whisker_low = box.quartiles.q1;
  box.whisker_high = box.quartiles.q3;
  for (double v : values) {
    if (v < lo_fence || v > hi_fence) {
      box.outliers.push_back(v);
    } else {
      box.whisker_low = std::min(box.whisker_low, v);
      box.whisker_high = std::max(box.whisker_high, v);
    }
  }
  return box;
}

std::optional<int64_t> EvaluationsToTarget(const std::vector<TracePoint>& trace, double target) {
  for (const TracePoint& p : trace) {
    if (p.best <= target) return p.evaluation;
  }
  return std::nullopt;
}

double SuccessRate(const std::vector<RunLength>& runs) {
  if (runs.empty()) return 0;
  const auto successes =
      std::count_if(runs.begin(), runs.end(), [](const RunLength& r) { return r.evals_to_target; });
  return static_cast<double>(successes) / static_cast<double>(runs.size());
}

double AverageRunningTime(const std::vector<RunLength>& runs) {
  double total = 0;
  int successes = 0;
  for (const RunLength& r : runs) {
    if (r.evals_to_target) {
      total += static_cast<double>(*r.evals_to_target);
      ++successes;
    } else {
      total += static_cast<double>(r.evaluations);
    }
  }
  if (successes == 0) return std::numeric_limits<double>::infinity();
  return total / successes;
}

std::vector<EcdfPoint> Ecdf(const std::vector<RunLength>& runs) {
  std::map<int64_t, int> hits;  // ordered: the ECDF is cumulative in evaluations
  for (const RunLength& r : runs) {
    if (r.evals_to_target) ++hits[*r.evals_to_target];
  }
  std::vector<EcdfPoint> points;
  int cumulative = 0;
  for (const auto& [evals, count] : hits) {
    cumulative += count;
    points.push_back({evals, static_cast<double>(cumulative) / static_cast<double>(runs.size())});
  }
  return points;
}

std::vector<int64_t> LogEvaluationGrid(int64_t max_evaluations, int points) {
  std::vector<int64_t> grid;
  if (max_evaluations < 1) return grid;
  const double log_max = std::log(static_cast<double>(max_evaluations));
  for (int k = 0; k < points; ++k) {
    const double t = points > 1 ? static_cast<double>(k) / (points - 1) : 1.0;
    const int64_t e = std::clamp<int64_t>(std::llround(std::exp(t * log_max)), 1, max_evaluations);
    if (grid.empty() || e > grid.back()) grid.push_back(e);
  }
  if (grid.empty() || grid.back() != max_evaluations) grid.push_back(max_evaluations);
  return grid;
}

std::vector<ConvergencePoint> Convergence(const std::vector<std::vector<TracePoint>>& traces,
                                          const std::vector<int64_t>& grid) {
  std::vector<ConvergencePoint> out;
  std::vector<double> values;
  for (const int64_t e : grid) {
    values.clear();
    for (const std::vector<TracePoint>& trace : traces) {
      // The trace is ascending in evaluation: the last point at or before e holds the value.
      const auto after = std::upper_bound(
          trace.begin(), trace.end(), e,
          [](int64_t evaluation, const TracePoint& p) { return evaluation < p.evaluation; });
      if (after != trace.begin()) values.push_back(std::prev(after)->best);
    }
    if (values.empty()) continue;
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    out.push_back({e, static_cast<int>(values.size()), Median(values), *lo, *hi});
  }
  return out;
}

}  // namespace walkopt
