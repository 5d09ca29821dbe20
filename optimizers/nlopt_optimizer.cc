#include "optimizers/nlopt_optimizer.h"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "optimizers/loop_evaluator.h"
#include "optimizers/param_reader.h"
#include "optimizers/registry.h"

namespace walkopt {
namespace {

struct AlgorithmInfo {
  const char* name;
  nlopt_algorithm id;
  const char* description;
};

// Derivative-free algorithms that honour bound constraints. Left out: LN_NEWUOA (no bounds),
// LN_AUGLAG* / AUGLAG (only useful with nonlinear constraints), and everything needing a
// gradient.
const std::vector<AlgorithmInfo>& Table() {
  static const std::vector<AlgorithmInfo> table = {
      {"LN_BOBYQA", NLOPT_LN_BOBYQA, "local: Powell's BOBYQA, quadratic-model trust region"},
      {"LN_COBYLA", NLOPT_LN_COBYLA, "local: Powell's COBYLA, linear-model trust region"},
      {"LN_NELDERMEAD", NLOPT_LN_NELDERMEAD, "local: Nelder-Mead simplex"},
      {"LN_SBPLX", NLOPT_LN_SBPLX, "local: Subplex, Nelder-Mead on subspaces (Rowan)"},
      {"LN_NEWUOA_BOUND", NLOPT_LN_NEWUOA_BOUND, "local: Powell's NEWUOA with bounds"},
      {"LN_PRAXIS", NLOPT_LN_PRAXIS, "local: Brent's principal-axis method"},
      {"GN_DIRECT", NLOPT_GN_DIRECT, "global: DIRECT, dividing rectangles (Jones)"},
      {"GN_DIRECT_L", NLOPT_GN_DIRECT_L, "global: DIRECT-L, locally biased DIRECT"},
      {"GN_DIRECT_L_RAND", NLOPT_GN_DIRECT_L_RAND, "global: DIRECT-L with randomised splits"},
      {"GN_DIRECT_NOSCAL", NLOPT_GN_DIRECT_NOSCAL, "global: DIRECT without rescaling"},
      {"GN_DIRECT_L_NOSCAL", NLOPT_GN_DIRECT_L_NOSCAL, "global: DIRECT-L without rescaling"},
      {"GN_DIRECT_L_RAND_NOSCAL", NLOPT_GN_DIRECT_L_RAND_NOSCAL,
       "global: randomised DIRECT-L without rescaling"},
      {"GN_ORIG_DIRECT", NLOPT_GN_ORIG_DIRECT, "global: original Fortran DIRECT (Gablonsky)"},
      {"GN_ORIG_DIRECT_L", NLOPT_GN_ORIG_DIRECT_L, "global: original Fortran DIRECT-L"},
      {"GN_CRS2_LM", NLOPT_GN_CRS2_LM, "global: controlled random search with local mutation"},
      {"GN_ISRES", NLOPT_GN_ISRES, "global: improved stochastic ranking evolution strategy"},
      {"GN_ESCH", NLOPT_GN_ESCH, "global: ESCH evolutionary algorithm (da Silva Santos)"},
      {"GN_MLSL", NLOPT_GN_MLSL, "global: multi-level single-linkage, random starts"},
      {"GN_MLSL_LDS", NLOPT_GN_MLSL_LDS, "global: multi-level single-linkage, Sobol starts"},
      {"GN_AGS", NLOPT_GN_AGS, "global: AGS, Hilbert-curve reduction (Sergeyev), n <= 10"},
  };
  return table;
}

// Debian's NLopt 2.7.1 is built without AGS (its name reads "AGS (NOT COMPILED)"), so
// algorithms are offered only if this libnlopt has them.
bool Compiled(const AlgorithmInfo& a) {
  const char* name = nlopt_algorithm_name(a.id);
  return name && std::string(name).find("NOT COMPILED") == std::string::npos;
}

const AlgorithmInfo* Find(const std::string& name) {
  for (const AlgorithmInfo& a : Table()) {
    if (name == a.name && Compiled(a)) return &a;
  }
  return nullptr;
}

struct OptDeleter {
  void operator()(nlopt_opt opt) const { nlopt_destroy(opt); }
};
using OptHandle = std::unique_ptr<std::remove_pointer_t<nlopt_opt>, OptDeleter>;

struct CallbackContext {
  LoopEvaluator* evaluator;
  const Bounds* bounds;
  nlopt_opt opt;
  // NLopt 2.7.1's translated Fortran DIRECT (GN_ORIG_DIRECT*) reads past an array and may
  // crash when forced to stop during its very first evaluation (e.g. a target met at the
  // centre). For it the stop waits for the next call, which then evaluates nothing.
  bool defer_first_stop = false;
  int64_t calls = 0;
};

// Never throws (C frames above); every way to stop goes through nlopt_force_stop.
double Callback(unsigned n, const double* x, double* /*grad*/, void* data) noexcept {
  auto* ctx = static_cast<CallbackContext*>(data);
  // What NLopt sees for points that are not evaluated once the run is stopping. Finite on
  // purpose: NEWUOA given +inf spends tens of seconds in its model before it notices the
  // forced stop.
  const double best = ctx->evaluator->best().f;
  const double idle_value = std::isfinite(best) ? best : 0.0;
  try {
    ++ctx->calls;
    if (ctx->evaluator->stopped()) {
      nlopt_force_stop(ctx->opt);
      return idle_value;
    }
    // PRAXIS, pressed against a bound, degenerates into NaN points: never hand those to the
    // objective, end the run as converged with a note instead.
    for (unsigned i = 0; i < n; ++i) {
      if (!std::isfinite(x[i])) {
        ctx->evaluator->Stop(StopReason::kConverged,
                             "nlopt: the algorithm produced a non-finite point (an optimum on "
                             "a bound?)");
        nlopt_force_stop(ctx->opt);
        return idle_value;
      }
    }
    // Bounded NLopt algorithms stay inside; the clamp guards against rounding at the ends.
    const Vector point = ctx->bounds->Clamp(Vector(x, x + n));
    const std::vector<double> fs = ctx->evaluator->Evaluate({point});
    const bool defer = ctx->defer_first_stop && ctx->calls == 1;
    if (ctx->evaluator->stopped() && !defer) nlopt_force_stop(ctx->opt);
    return fs.empty() ? idle_value : fs[0];
  } catch (...) {
    ctx->evaluator->Stop(StopReason::kFailure, "nlopt callback: unexpected exception");
    nlopt_force_stop(ctx->opt);
    return idle_value;
  }
}

void Check(nlopt_result r, const char* what) {
  if (r < 0) throw std::runtime_error(std::string("nlopt: ") + what + " failed");
}

// What ended nlopt_optimize, when the evaluator did not stop it itself.
StopReason StopReasonOf(nlopt_result r) {
  switch (r) {
    case NLOPT_STOPVAL_REACHED:
      return StopReason::kTargetReached;
    case NLOPT_MAXEVAL_REACHED:
      return StopReason::kMaxEvaluations;
    case NLOPT_MAXTIME_REACHED:
      return StopReason::kMaxWallTime;
    case NLOPT_FAILURE:
    case NLOPT_INVALID_ARGS:
    case NLOPT_OUT_OF_MEMORY:
    case NLOPT_FORCED_STOP:  // forced only by the callback, which recorded why
      return StopReason::kFailure;
    default:
      return StopReason::kConverged;  // success, ftol, xtol, roundoff-limited: its own end
  }
}

// The evaluation and wall-time budget (the target is set apart: see GN_ORIG_DIRECT).
void SetBudget(nlopt_opt opt, const Budget& budget) {
  if (budget.max_evaluations > 0) {
    Check(nlopt_set_maxeval(opt,
                            static_cast<int>(std::min<int64_t>(budget.max_evaluations, INT32_MAX))),
          "set_maxeval");
  }
  if (budget.max_wall_seconds > 0) {
    Check(nlopt_set_maxtime(opt, budget.max_wall_seconds), "set_maxtime");
  }
}

}  // namespace

const std::vector<std::string>& NloptOptimizer::Algorithms() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const AlgorithmInfo& a : Table()) {
      if (Compiled(a)) out.push_back(a.name);
    }
    return out;
  }();
  return names;
}

std::string NloptOptimizer::Describe(const std::string& algorithm) {
  const AlgorithmInfo* a = Find(algorithm);
  return a ? std::string("NLopt ") + a->description : "";
}

bool NloptOptimizer::IsAlgorithm(const std::string& algorithm) { return Find(algorithm); }

bool NloptOptimizer::IsLocal(const std::string& algorithm) {
  return algorithm.rfind("LN_", 0) == 0;
}

bool NloptOptimizer::IsMlsl(const std::string& algorithm) {
  return algorithm == "GN_MLSL" || algorithm == "GN_MLSL_LDS";
}

bool NloptOptimizer::TakesPopulation(const std::string& algorithm) {
  return algorithm == "GN_CRS2_LM" || algorithm == "GN_ISRES" || algorithm == "GN_ESCH" ||
         IsMlsl(algorithm);
}

NloptOptions NloptOptions::FromJson(const std::string& algorithm, const nlohmann::json& params) {
  if (!Find(algorithm)) {
    throw OptimizerConfigError("", "unknown NLopt algorithm '" + algorithm + "'");
  }
  ParamReader r("nlopt:" + algorithm, params);
  NloptOptions o;
  o.algorithm = algorithm;
  Fields(o, r);
  r.Finish();
  return o;
}

OptimizeResult NloptOptimizer::Minimize(BatchObjective& objective, const Budget& budget,
                                        Observer* observer) {
  RequireInitialized();
  const unsigned n = static_cast<unsigned>(bounds_.Dimension());
  const int64_t interval =
      options_.observer_interval > 0 ? options_.observer_interval : static_cast<int64_t>(n) + 1;
  LoopEvaluator evaluator(objective, budget, observer, interval);

  Vector step(n);
  for (unsigned i = 0; i < n; ++i) {
    step[i] = options_.initial_step * (bounds_.upper[i] - bounds_.lower[i]);
    if (!(step[i] > 0)) step[i] = options_.initial_step;  // degenerate range
  }
  OptHandle opt(nlopt_create(Find(options_.algorithm)->id, n));
  OptHandle local;
  if (!opt) throw std::runtime_error("nlopt: cannot create " + options_.algorithm);
  CallbackContext ctx{&evaluator, &bounds_, opt.get()};
  Check(nlopt_set_lower_bounds(opt.get(), bounds_.lower.data()), "set_lower_bounds");
  Check(nlopt_set_upper_bounds(opt.get(), bounds_.upper.data()), "set_upper_bounds");
  Check(nlopt_set_min_objective(opt.get(), Callback, &ctx), "set_min_objective");
  Check(nlopt_set_xtol_rel(opt.get(), options_.xtol_rel), "set_xtol_rel");
  Check(nlopt_set_ftol_rel(opt.get(), options_.ftol_rel), "set_ftol_rel");
  Check(nlopt_set_ftol_abs(opt.get(), options_.ftol_abs), "set_ftol_abs");
  if (IsLocal(options_.algorithm)) {
    Check(nlopt_set_initial_step(opt.get(), step.data()), "set_initial_step");
  }
  SetBudget(opt.get(), budget);
  // GN_ORIG_DIRECT* (see CallbackContext) stops on the target through the evaluator alone,
  // so its first-evaluation stop can be deferred.
  const bool orig_direct = options_.algorithm.rfind("GN_ORIG_DIRECT", 0) == 0;
  ctx.defer_first_stop = orig_direct;
  if (budget.target && !orig_direct) {
    Check(nlopt_set_stopval(opt.get(), *budget.target), "set_stopval");
  }
  if (options_.population > 0) {
    Check(nlopt_set_population(opt.get(), static_cast<unsigned>(options_.population)),
          "set_population");
  }
  if (IsMlsl(options_.algorithm)) {
    local.reset(nlopt_create(Find(options_.local_algorithm)->id, n));
    Check(nlopt_set_xtol_rel(local.get(), options_.local_xtol_rel), "local set_xtol_rel");
    Check(nlopt_set_ftol_rel(local.get(), options_.local_ftol_rel), "local set_ftol_rel");
    Check(nlopt_set_initial_step(local.get(), step.data()), "local set_initial_step");
    Check(nlopt_set_local_optimizer(opt.get(), local.get()), "set_local_optimizer");
  }

  Vector x = StartPoint(options_.random_start);
  double minf = 0;
  nlopt_srand(static_cast<unsigned long>(seed_));
  const nlopt_result r = nlopt_optimize(opt.get(), x.data(), &minf);

  const std::string message = std::string("nlopt: ") + nlopt_result_to_string(r);
  const StopReason fallback = StopReasonOf(r);
  OptimizeResult result = evaluator.Finish(Name(), seed_, fallback, message);
  Record(result);
  return result;
}

}  // namespace walkopt
