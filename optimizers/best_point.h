#ifndef WALKOPT_OPTIMIZERS_BEST_POINT_H_
#define WALKOPT_OPTIMIZERS_BEST_POINT_H_

#include <limits>
#include <nlohmann/json.hpp>

#include "optimizers/state_json.h"
#include "optimizers/types.h"

namespace walkopt {

// The best evaluated point so far. The first point offered is kept even if its objective is
// +inf, so BestX() is never empty once anything was evaluated.
struct BestPoint {
  Vector x;
  double f = std::numeric_limits<double>::infinity();

  bool Offer(const Vector& candidate, double value) {
    if (x.empty() || value < f) {
      x = candidate;
      f = value;
      return true;
    }
    return false;
  }
  nlohmann::json Save() const { return {{"x", VectorToJson(x)}, {"f", DoubleToJson(f)}}; }
  void Load(const nlohmann::json& state) {
    x = VectorFromJson(state.at("x"));
    f = DoubleFromJson(state.at("f"));
  }
};

}  // namespace walkopt

#endif  // WALKOPT_OPTIMIZERS_BEST_POINT_H_
