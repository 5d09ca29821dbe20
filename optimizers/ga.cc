#include "optimizers/ga.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "optimizers/bound_repair.h"
#include "optimizers/ga_operators.h"
#include "optimizers/param_reader.h"
#include "optimizers/state_json.h"

namespace walkopt {

int GaOptions::OffspringCount() const {
  return std::max(1, static_cast<int>(std::lround(replacement * population)));
}

GaOptions GaOptions::FromJson(const nlohmann::json& params) {
  ParamReader r("ga", params);
  GaOptions o;
  Fields(o, r);
  r.Finish();
  return o;
}

SteadyStateGa::SteadyStateGa(GaOptions options) : options_(Validated(options, "ga")) {}

void SteadyStateGa::Initialize(const Bounds& bounds, uint64_t seed) {
  CheckBounds(bounds);
  bounds_ = bounds;
  rng_ = Rng(seed);
  const int n = bounds.Dimension();
  mutation_stddev_.assign(n, options_.mutation_stddev);
  if (options_.mutation_stddev_relative) {
    for (int i = 0; i < n; ++i) mutation_stddev_[i] *= bounds.upper[i] - bounds.lower[i];
  }
  population_.clear();
  population_f_.clear();
  initial_phase_ = true;
  children_.assign(options_.population, Vector(n));
  for (Vector& x : children_) {
    for (int i = 0; i < n; ++i) x[i] = rng_.Uniform(bounds.lower[i], bounds.upper[i]);
  }
  // The warm start replaces one random member; the others keep their draws, so the rest of
  // the run's random stream is the same as without it.
  if (start_point()) children_[0] = bounds.Clamp(*start_point());
  children_f_.assign(options_.population, std::numeric_limits<double>::infinity());
  to_evaluate_.resize(options_.population);
  std::iota(to_evaluate_.begin(), to_evaluate_.end(), 0);
  told_ = asked_ = 0;
  generation_ = 0;
  best_ = BestPoint();
  last_generation_best_ = std::numeric_limits<double>::infinity();
  stalled_generations_ = 0;
  stop_ = StopReason::kNone;
  stop_message_.clear();
  initialized_ = true;
}

std::vector<Vector> SteadyStateGa::Ask(int64_t max_count) {
  if (!initialized_) throw std::logic_error("ga: Ask() before Initialize()");
  asked_ = told_;  // candidates asked but never told are handed out again
  const size_t left = to_evaluate_.size() - told_;
  const size_t count = static_cast<size_t>(std::min<int64_t>(max_count, left));
  std::vector<Vector> xs;
  xs.reserve(count);
  for (size_t k = 0; k < count; ++k) xs.push_back(children_[to_evaluate_[told_ + k]]);
  asked_ = told_ + count;
  return xs;
}

void SteadyStateGa::Tell(const std::vector<Vector>& xs, const std::vector<double>& objectives) {
  if (xs.size() != objectives.size() || told_ + xs.size() != asked_) {
    throw std::logic_error("ga: Tell() must answer exactly the candidates of the last Ask()");
  }
  for (size_t k = 0; k < xs.size(); ++k) {
    const int c = to_evaluate_[told_ + k];
    const double f =
        std::isnan(objectives[k]) ? std::numeric_limits<double>::infinity() : objectives[k];
    children_f_[c] = f;
    best_.Offer(children_[c], f);
  }
  told_ += xs.size();
  // A generation whose children are all unmutated copies needs no evaluation; finish it at
  // once (bounded, in case crossover and mutation are both switched off).
  for (int empty = 0; told_ == to_evaluate_.size() && stop_ == StopReason::kNone; ++empty) {
    if (empty == 1000) {
      stop_ = StopReason::kConverged;
      stop_message_ = "ga: 1000 generations in a row produced only unchanged copies";
      break;
    }
    FinishGeneration();
    BeginOffspringGeneration();
  }
}

void SteadyStateGa::FinishGeneration() {
  if (initial_phase_) {
    population_ = children_;
    population_f_ = children_f_;
    initial_phase_ = false;
    last_generation_best_ = *std::min_element(population_f_.begin(), population_f_.end());
    return;
  }
  Replace();
  ++generation_;
  UpdateConvergence();
}

void SteadyStateGa::Replace() {
  const size_t pop = population_.size();
  std::vector<Vector> xs = population_;
  Vector fs = population_f_;
  xs.insert(xs.end(), children_.begin(), children_.end());
  fs.insert(fs.end(), children_f_.begin(), children_f_.end());
  auto by_objective = [&](size_t a, size_t b) { return fs[a] < fs[b]; };
  std::vector<size_t> keep;
  if (options_.elitism == 0) {
    // GAlib: add all offspring, then remove the worst until the population is back to size.
    // Stable, so on ties the older individual survives.
    std::vector<size_t> order(xs.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), by_objective);
    keep.assign(order.begin(), order.begin() + pop);
  } else {
    std::vector<size_t> old(pop), young(children_.size());
    std::iota(old.begin(), old.end(), 0);
    std::iota(young.begin(), young.end(), pop);
    std::stable_sort(old.begin(), old.end(), by_objective);
    std::stable_sort(young.begin(), young.end(), by_objective);
    const size_t elite = std::min<size_t>(options_.elitism, pop);
    keep.assign(old.begin(), old.begin() + elite);
    for (size_t k = 0; k < young.size() && keep.size() < pop; ++k) keep.push_back(young[k]);
    for (size_t k = elite; k < old.size() && keep.size() < pop; ++k) keep.push_back(old[k]);
  }
  population_.clear();
  population_f_.clear();
  for (size_t k : keep) {
    population_.push_back(std::move(xs[k]));
    population_f_.push_back(fs[k]);
  }
}

void SteadyStateGa::UpdateConvergence() {
  const double best = *std::min_element(population_f_.begin(), population_f_.end());
  const double previous = last_generation_best_;
  last_generation_best_ = best;
  if (!(options_.convergence_threshold > 0)) return;
  bool improved;
  if (!std::isfinite(best)) {
    improved = false;
  } else if (!std::isfinite(previous)) {
    improved = true;
  } else {
    const double scale = std::max(std::abs(previous), std::numeric_limits<double>::min());
    improved = (previous - best) / scale >= options_.convergence_threshold;
  }
  stalled_generations_ = improved ? 0 : stalled_generations_ + 1;
  if (stalled_generations_ >= options_.convergence_generations) {
    stop_ = StopReason::kConverged;
    stop_message_ = "ga: best objective improved by less than " +
                    nlohmann::json(options_.convergence_threshold).dump() + " (relative) for " +
                    std::to_string(stalled_generations_) + " generation(s)";
  }
}

size_t SteadyStateGa::SelectParent(const Vector& scaled) {
  if (options_.selection == GaOptions::Selection::kTournament) {
    return TournamentSelect(population_f_, options_.tournament_size, rng_);
  }
  return RouletteWheelSelect(scaled, rng_);
}

Vector SteadyStateGa::Cross(const Vector& mom, const Vector& dad) {
  Vector child = BlxCrossover(mom, dad, options_.blx_alpha, rng_);
  switch (options_.bound_handling) {
    case GaOptions::BoundHandling::kNone:
      break;
    case GaOptions::BoundHandling::kClip:
      child = bounds_.Clamp(std::move(child));
      break;
    case GaOptions::BoundHandling::kReflect:
      child = ReflectIntoBounds(child, bounds_);
      break;
  }
  return child;
}

void SteadyStateGa::BeginOffspringGeneration() {
  Vector scaled;
  if (options_.selection == GaOptions::Selection::kRoulette) {
    Vector raw(population_f_.size());
    for (size_t i = 0; i < raw.size(); ++i) raw[i] = -population_f_[i];  // fitness to maximise
    scaled = LinearScaling(raw, options_.scaling_multiplier);
  }
  const int count = options_.OffspringCount();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  children_.clear();
  children_f_.clear();
  to_evaluate_.clear();
  // A child keeps its parent's objective only if it is an unmutated copy.
  auto add_child = [&](Vector x, double inherited) {
    const int mutated =
        GaussianMutation(x, bounds_, options_.mutation_probability, mutation_stddev_, rng_);
    const bool fresh = std::isnan(inherited) || mutated > 0 || options_.evaluate_copies;
    children_.push_back(std::move(x));
    children_f_.push_back(fresh ? std::numeric_limits<double>::infinity() : inherited);
    if (fresh) to_evaluate_.push_back(static_cast<int>(children_.size()) - 1);
  };
  // GASteadyStateGA::step: children in pairs from two roulette picks; an odd last child comes
  // from one crossover or a copy of a random parent.
  for (int i = 0; i < count; i += 2) {
    const size_t mom = SelectParent(scaled);
    const size_t dad = SelectParent(scaled);
    const bool cross = rng_.Uniform() < options_.crossover_probability;
    if (i + 1 < count) {
      Vector sis = cross ? Cross(population_[mom], population_[dad]) : population_[mom];
      Vector bro = cross ? Cross(population_[mom], population_[dad]) : population_[dad];
      add_child(std::move(sis), cross ? nan : population_f_[mom]);
      add_child(std::move(bro), cross ? nan : population_f_[dad]);
    } else if (cross) {
      add_child(Cross(population_[mom], population_[dad]), nan);
    } else {
      const size_t parent = rng_.UniformInt(0, 1) ? mom : dad;
      add_child(population_[parent], population_f_[parent]);
    }
  }
  told_ = asked_ = 0;
}

nlohmann::json SteadyStateGa::SaveState() const {
  if (!initialized_) throw std::logic_error("ga: SaveState() before Initialize()");
  return {{"optimizer", Name()},
          {"rng", rng_.Save()},
          {"bounds", BoundsToJson(bounds_)},
          {"population", VectorsToJson(population_)},
          {"population_objectives", VectorToJson(population_f_)},
          {"initial_phase", initial_phase_},
          {"children", VectorsToJson(children_)},
          {"children_objectives", VectorToJson(children_f_)},
          {"to_evaluate", to_evaluate_},
          {"told", told_},  // asked but untold candidates are asked again after a load
          {"generation", generation_},
          {"best", best_.Save()},
          {"last_generation_best", DoubleToJson(last_generation_best_)},
          {"stalled_generations", stalled_generations_},
          {"stop", ToString(stop_)},
          {"stop_message", stop_message_}};
}

void SteadyStateGa::LoadState(const nlohmann::json& state) {
  CheckStateOwner(state, Name());
  Bounds bounds = BoundsFromJson(state.at("bounds"));
  Initialize(bounds, 0);  // options-derived members; everything else is overwritten
  rng_.Load(state.at("rng").get<std::string>());
  population_ = VectorsFromJson(state.at("population"));
  population_f_ = VectorFromJson(state.at("population_objectives"));
  initial_phase_ = state.at("initial_phase").get<bool>();
  children_ = VectorsFromJson(state.at("children"));
  children_f_ = VectorFromJson(state.at("children_objectives"));
  to_evaluate_ = state.at("to_evaluate").get<std::vector<int>>();
  told_ = asked_ = state.at("told").get<size_t>();
  generation_ = state.at("generation").get<int64_t>();
  best_.Load(state.at("best"));
  last_generation_best_ = DoubleFromJson(state.at("last_generation_best"));
  stalled_generations_ = state.at("stalled_generations").get<int>();
  stop_ = StopReasonFromString(state.at("stop").get<std::string>()).value_or(StopReason::kNone);
  stop_message_ = state.at("stop_message").get<std::string>();
  if (!initial_phase_ && static_cast<int>(population_.size()) != options_.population) {
    throw std::invalid_argument("ga: state has a population of " +
                                std::to_string(population_.size()) + ", options say " +
                                std::to_string(options_.population));
  }
}

}  // namespace walkopt
