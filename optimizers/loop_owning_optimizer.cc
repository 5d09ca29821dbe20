#include "optimizers/loop_owning_optimizer.h"

#include <stdexcept>

#include "optimizers/state_json.h"

namespace walkopt {

void LoopOwningOptimizer::Initialize(const Bounds& bounds, uint64_t seed) {
  CheckBounds(bounds);
  bounds_ = bounds;
  seed_ = seed;
  best_ = BestPoint();
  evaluations_ = generations_ = 0;
  initialized_ = true;
}

void LoopOwningOptimizer::RequireInitialized() const {
  if (!initialized_) throw std::logic_error(Name() + ": Minimize() before Initialize()");
}

Vector LoopOwningOptimizer::StartPoint(bool random) const {
  if (start_point()) return bounds_.Clamp(*start_point());
  const int n = bounds_.Dimension();
  Vector x(n);
  // A stream of its own, so the start point does not depend on what else uses the seed.
  Rng rng(DeriveSeed(seed_, 0));
  for (int i = 0; i < n; ++i) {
    x[i] = random ? rng.Uniform(bounds_.lower[i], bounds_.upper[i])
                  : 0.5 * (bounds_.lower[i] + bounds_.upper[i]);
  }
  return x;
}

void LoopOwningOptimizer::Record(const OptimizeResult& result) {
  best_.x = result.best_x;
  best_.f = result.best_objective;
  evaluations_ = result.evaluations;
  generations_ = result.generations;
}

nlohmann::json LoopOwningOptimizer::SaveState() const {
  return {{"optimizer", Name()},  {"bounds", BoundsToJson(bounds_)}, {"seed", seed_},
          {"best", best_.Save()}, {"evaluations", evaluations_},     {"generations", generations_}};
}

void LoopOwningOptimizer::LoadState(const nlohmann::json& state) {
  CheckStateOwner(state, Name());
  Initialize(BoundsFromJson(state.at("bounds")), state.at("seed").get<uint64_t>());
  best_.Load(state.at("best"));
  evaluations_ = state.at("evaluations").get<int64_t>();
  generations_ = state.at("generations").get<int64_t>();
}

}  // namespace walkopt
