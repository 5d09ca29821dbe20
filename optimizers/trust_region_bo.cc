#include "optimizers/trust_region_bo.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "optimizers/gaussian_process.h"
#include "optimizers/param_reader.h"
#include "optimizers/registry.h"
#include "optimizers/state_json.h"

namespace walkopt {
namespace {

nlohmann::json ValuesToJson(const std::vector<double>& values) {
  nlohmann::json out = nlohmann::json::array();
  for (double v : values) out.push_back(DoubleToJson(v));
  return out;
}

std::vector<double> ValuesFromJson(const nlohmann::json& values) {
  std::vector<double> out;
  for (const auto& v : values) out.push_back(DoubleFromJson(v));
  return out;
}

// Acklam's rational approximation of the standard normal quantile (relative error < 1.2e-9).
double NormalQuantile(double p) {
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  const double low = 0.02425;
  if (p < low) {
    const double q = std::sqrt(-2 * std::log(p));
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  if (p > 1 - low) return -NormalQuantile(1 - p);
  const double q = p - 0.5;
  const double r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
}

// Each value replaced by the normal quantile of its mid-rank (ties share their mean rank).
Eigen::VectorXd RankTransform(const Eigen::VectorXd& y) {
  const Eigen::Index n = y.size();
  std::vector<Eigen::Index> order(n);
  for (Eigen::Index k = 0; k < n; ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&y](Eigen::Index a, Eigen::Index b) { return y[a] < y[b]; });
  Eigen::VectorXd out(n);
  for (Eigen::Index lo = 0; lo < n;) {
    Eigen::Index hi = lo;
    while (hi + 1 < n && y[order[hi + 1]] == y[order[lo]]) ++hi;
    const double rank = 0.5 * static_cast<double>(lo + hi);  // 0-based mean rank of the tie
    const double z = NormalQuantile((rank + 0.5) / static_cast<double>(n));
    for (Eigen::Index k = lo; k <= hi; ++k) out[order[k]] = z;
    lo = hi + 1;
  }
  return out;
}

// The GP's targets: values_[first..], a failed (non-finite) evaluation counted as the worst
// value seen.
Eigen::VectorXd ModelTargets(const std::vector<double>& values, size_t first) {
  double worst = -std::numeric_limits<double>::infinity();
  for (double v : values) {
    if (std::isfinite(v)) worst = std::max(worst, v);
  }
  if (!std::isfinite(worst)) worst = 0;
  Eigen::VectorXd y(static_cast<Eigen::Index>(values.size() - first));
  for (Eigen::Index k = 0; k < y.size(); ++k) {
    const double v = values[first + static_cast<size_t>(k)];
    y[k] = std::isfinite(v) ? v : worst;
  }
  return y;
}

// Joint samples need a factor of the posterior covariance; it is singular in exact
// arithmetic for close candidates, so a growing jitter makes it positive definite.
Eigen::LLT<Eigen::MatrixXd> FactorWithJitter(const Eigen::MatrixXd& cov) {
  const double scale = std::max(cov.diagonal().maxCoeff(), 1e-12);
  Eigen::LLT<Eigen::MatrixXd> chol;
  for (double jitter = 1e-8; jitter < 1.0; jitter *= 10) {
    Eigen::MatrixXd c = cov;
    c.diagonal().array() += jitter * scale;
    chol.compute(c);
    if (chol.info() == Eigen::Success) break;
  }
  if (chol.info() != Eigen::Success) throw std::runtime_error("turbo: posterior not factorised");
  return chol;
}

}  // namespace

TrustRegionBoOptions TrustRegionBoOptions::FromJson(const nlohmann::json& params) {
  ParamReader r("turbo", params);
  TrustRegionBoOptions o;
  Fields(o, r);
  r.Finish();
  RequireValid(o);  // the cross-field condition
  return o;
}

Vector TrustRegionBo::ToUnit(const Vector& x) const {
  Vector u(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    const double span = bounds_.upper[i] - bounds_.lower[i];
    u[i] = span > 0 ? std::clamp((x[i] - bounds_.lower[i]) / span, 0.0, 1.0) : 0.5;
  }
  return u;
}

Vector TrustRegionBo::FromUnit(const Vector& u) const {
  Vector x(u.size());
  for (size_t i = 0; i < u.size(); ++i) {
    x[i] = bounds_.lower[i] + u[i] * (bounds_.upper[i] - bounds_.lower[i]);
  }
  return x;
}

void TrustRegionBo::Initialize(const Bounds& bounds, uint64_t seed) {
  CheckBounds(bounds);
  bounds_ = bounds;
  rng_ = Rng(seed);
  best_ = BestPoint();
  initialized_ = true;
  StartDesign();
  restarts_ = 0;  // StartDesign() counts restarts; the first design is not one
  pending_.clear();
  batch_size_ = 0;
  batch_told_ = 0;
  if (start_point() && !design_.empty()) design_[0] = ToUnit(bounds_.Clamp(*start_point()));
}

void TrustRegionBo::StartDesign() {
  const int d = bounds_.Dimension();
  const int n =
      options_.initial_points > 0 ? std::max(2, options_.initial_points) : std::max(2, 2 * d);
  // Latin hypercube: each coordinate's n strata used once, in a random order.
  design_.assign(n, Vector(d));
  std::vector<int> strata(n);
  for (int i = 0; i < d; ++i) {
    for (int k = 0; k < n; ++k) strata[k] = k;
    for (int k = n - 1; k > 0; --k) std::swap(strata[k], strata[rng_.UniformInt(0, k)]);
    for (int k = 0; k < n; ++k) design_[k][i] = (strata[k] + rng_.Uniform()) / n;
  }
  unit_x_.clear();
  values_.clear();
  start_best_ = BestPoint();
  length_ = options_.length_init;
  successes_ = 0;
  failures_ = 0;
  ++restarts_;
}

std::vector<Vector> TrustRegionBo::Ask(int64_t max_count) {
  if (!initialized_) throw std::logic_error("turbo: Ask() before Initialize()");
  // A batch is made whole and handed out in as many Asks as the budget needs, so a run cut
  // into pieces (a resumed study) asks the same points as an uninterrupted one.
  if (pending_.empty() && batch_told_ == batch_size_) {
    batch_from_design_ = !design_.empty();
    if (batch_from_design_) {
      const size_t take = std::min(design_.size(), static_cast<size_t>(options_.batch_size));
      pending_.assign(design_.begin(), design_.begin() + take);
      design_.erase(design_.begin(), design_.begin() + take);
    } else {
      pending_ = ProposeInRegion(options_.batch_size);
    }
    batch_size_ = static_cast<int>(pending_.size());
    batch_told_ = 0;
    batch_start_best_ = start_best_.f;
  }
  const size_t take =
      std::min(pending_.size(), static_cast<size_t>(std::max<int64_t>(max_count, 0)));
  std::vector<Vector> xs;
  for (size_t k = 0; k < take; ++k) xs.push_back(FromUnit(pending_[k]));
  pending_.erase(pending_.begin(), pending_.begin() + take);
  return xs;
}

std::vector<Vector> TrustRegionBo::ProposeInRegion(int count) {
  const int d = bounds_.Dimension();
  const size_t first = unit_x_.size() > static_cast<size_t>(options_.max_model_points)
                           ? unit_x_.size() - options_.max_model_points
                           : 0;
  const Eigen::Index n = static_cast<Eigen::Index>(unit_x_.size() - first);
  Eigen::MatrixXd x(n, d);
  for (Eigen::Index k = 0; k < n; ++k) {
    for (int i = 0; i < d; ++i) x(k, i) = unit_x_[first + k][i];
  }
  Eigen::VectorXd y = ModelTargets(values_, first);
  if (options_.output_transform == "rank") y = RankTransform(y);
  GaussianProcess gp(options_.kernel == "ard");
  gp.Fit(x, y);

  Vector center = start_best_.x.empty() ? unit_x_.back() : start_best_.x;
  if (options_.center == "best_mean") {
    Eigen::VectorXd fitted;
    Eigen::MatrixXd unused;
    gp.Posterior(x, &fitted, &unused);
    Eigen::Index at = 0;
    fitted.minCoeff(&at);
    center = unit_x_[first + at];
  }
  // Box sides: the cube's, or stretched by the ARD length scales at the cube's volume.
  Eigen::VectorXd side = Eigen::VectorXd::Constant(d, length_);
  if (options_.kernel == "ard") {
    const Eigen::VectorXd log_l = gp.length_scales().array().log();
    side = length_ * (log_l.array() - log_l.mean()).exp();
  }
  const int m = options_.candidates;
  Eigen::MatrixXd candidates(m, d);
  for (int i = 0; i < d; ++i) {
    const double lo = std::max(0.0, center[i] - side[i] / 2);
    const double hi = std::min(1.0, center[i] + side[i] / 2);
    for (int k = 0; k < m; ++k) candidates(k, i) = rng_.Uniform(lo, hi);
  }
  Eigen::VectorXd mean;
  Eigen::MatrixXd cov;
  gp.Posterior(candidates, &mean, &cov);
  const Eigen::LLT<Eigen::MatrixXd> chol = FactorWithJitter(cov);
  std::vector<bool> taken(m, false);
  std::vector<Vector> out;
  for (int s = 0; s < count && s < m; ++s) {
    Eigen::VectorXd z(m);
    for (int k = 0; k < m; ++k) z[k] = rng_.Normal();
    const Eigen::VectorXd sample = mean + chol.matrixL() * z;
    int pick = -1;
    for (int k = 0; k < m; ++k) {
      if (!taken[k] && (pick < 0 || sample[k] < sample[pick])) pick = k;
    }
    taken[pick] = true;
    Vector u(d);
    for (int i = 0; i < d; ++i) u[i] = candidates(pick, i);
    out.push_back(u);
  }
  return out;
}

void TrustRegionBo::Tell(const std::vector<Vector>& xs, const std::vector<double>& objectives) {
  if (xs.size() != objectives.size()) {
    throw std::logic_error("turbo: Tell() needs one objective per candidate");
  }
  for (size_t k = 0; k < xs.size(); ++k) {
    const double f =
        std::isnan(objectives[k]) ? std::numeric_limits<double>::infinity() : objectives[k];
    best_.Offer(xs[k], f);
    const Vector u = ToUnit(xs[k]);
    unit_x_.push_back(u);
    values_.push_back(f);
    start_best_.Offer(u, f);
  }
  batch_told_ += static_cast<int>(xs.size());
  if (batch_told_ < batch_size_ || batch_from_design_) return;
  // A whole trust-region batch is in: did it improve on the best before it?
  const int d = bounds_.Dimension();
  const int failure_tolerance =
      options_.failure_tolerance > 0
          ? options_.failure_tolerance
          : static_cast<int>(
                std::ceil(std::max(4.0, static_cast<double>(d)) / options_.batch_size));
  if (start_best_.f < batch_start_best_ - 1e-3 * std::abs(batch_start_best_)) {
    ++successes_;
    failures_ = 0;
  } else {
    ++failures_;
    successes_ = 0;
  }
  if (successes_ >= options_.success_tolerance) {
    length_ = std::min(2 * length_, options_.length_max);
    successes_ = 0;
  } else if (failures_ >= failure_tolerance) {
    length_ /= 2;
    failures_ = 0;
  }
  if (length_ < options_.length_min) StartDesign();
}

nlohmann::json TrustRegionBo::SaveState() const {
  if (!initialized_) throw std::logic_error("turbo: SaveState() before Initialize()");
  return {{"optimizer", Name()},
          {"rng", rng_.Save()},
          {"bounds", BoundsToJson(bounds_)},
          {"design", VectorsToJson(design_)},
          {"unit_x", VectorsToJson(unit_x_)},
          {"values", ValuesToJson(values_)},
          {"pending", VectorsToJson(pending_)},
          {"batch_from_design", batch_from_design_},
          {"batch_size", batch_size_},
          {"batch_told", batch_told_},
          {"batch_start_best", DoubleToJson(batch_start_best_)},
          {"length", DoubleToJson(length_)},
          {"successes", successes_},
          {"failures", failures_},
          {"restarts", restarts_},
          {"best", best_.Save()},
          {"start_best", start_best_.Save()}};
}

void TrustRegionBo::LoadState(const nlohmann::json& state) {
  CheckStateOwner(state, Name());
  bounds_ = BoundsFromJson(state.at("bounds"));
  CheckBounds(bounds_);
  rng_.Load(state.at("rng").get<std::string>());
  design_ = VectorsFromJson(state.at("design"));
  unit_x_ = VectorsFromJson(state.at("unit_x"));
  values_ = ValuesFromJson(state.at("values"));
  pending_ = VectorsFromJson(state.at("pending"));
  batch_from_design_ = state.at("batch_from_design").get<bool>();
  batch_size_ = state.at("batch_size").get<int>();
  batch_told_ = state.at("batch_told").get<int>();
  batch_start_best_ = DoubleFromJson(state.at("batch_start_best"));
  length_ = DoubleFromJson(state.at("length"));
  successes_ = state.at("successes").get<int>();
  failures_ = state.at("failures").get<int>();
  restarts_ = state.at("restarts").get<int>();
  best_.Load(state.at("best"));
  start_best_.Load(state.at("start_best"));
  initialized_ = true;
}

}  // namespace walkopt
