#include "optimizers/random_search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "optimizers/param_reader.h"
#include "optimizers/state_json.h"

namespace walkopt {

RandomSearchOptions RandomSearchOptions::FromJson(const nlohmann::json& params) {
  ParamReader r("random", params);
  RandomSearchOptions o;
  Fields(o, r);
  r.Finish();
  return o;
}

void RandomSearch::Initialize(const Bounds& bounds, uint64_t seed) {
  CheckBounds(bounds);
  bounds_ = bounds;
  rng_ = Rng(seed);
  best_ = BestPoint();
  start_pending_ = start_point().has_value();
  initialized_ = true;
}

std::vector<Vector> RandomSearch::Ask(int64_t max_count) {
  if (!initialized_) throw std::logic_error("random: Ask() before Initialize()");
  const int64_t count = std::min<int64_t>(max_count, options_.batch_size);
  std::vector<Vector> xs(count, Vector(bounds_.Dimension()));
  for (Vector& x : xs) {
    for (int i = 0; i < bounds_.Dimension(); ++i) {
      x[i] = rng_.Uniform(bounds_.lower[i], bounds_.upper[i]);
    }
  }
  // The warm start is the first candidate; it replaces a draw, so later draws do not shift.
  if (start_pending_ && !xs.empty()) {
    xs[0] = bounds_.Clamp(*start_point());
    start_pending_ = false;
  }
  return xs;
}

void RandomSearch::Tell(const std::vector<Vector>& xs, const std::vector<double>& objectives) {
  if (xs.size() != objectives.size()) {
    throw std::logic_error("random: Tell() needs one objective per candidate");
  }
  for (size_t k = 0; k < xs.size(); ++k) {
    best_.Offer(
        xs[k], std::isnan(objectives[k]) ? std::numeric_limits<double>::infinity() : objectives[k]);
  }
}

nlohmann::json RandomSearch::SaveState() const {
  if (!initialized_) throw std::logic_error("random: SaveState() before Initialize()");
  return {{"optimizer", Name()},
          {"rng", rng_.Save()},
          {"bounds", BoundsToJson(bounds_)},
          {"best", best_.Save()},
          {"start_pending", start_pending_}};
}

void RandomSearch::LoadState(const nlohmann::json& state) {
  CheckStateOwner(state, Name());
  Initialize(BoundsFromJson(state.at("bounds")), 0);
  rng_.Load(state.at("rng").get<std::string>());
  best_.Load(state.at("best"));
  start_pending_ = state.value("start_pending", false);
}

}  // namespace walkopt
