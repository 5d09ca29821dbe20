#include "env/env_spaces.h"

#include <limits>

namespace walkopt {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void Add(BoxSpace& space, std::string name, double low, double high) {
  space.names.push_back(std::move(name));
  space.low.push_back(low);
  space.high.push_back(high);
}

}  // namespace

BoxSpace MakeObservationSpace(const ObservationLayout& layout) {
  BoxSpace space;
  for (const ObservationLayout::Block& b : layout.blocks()) {
    // The quaternion is bounded and contact forces are >= 0. Joint angles may pass their
    // limits by a little (the stops are springs), so they are not bounded by them; the limits
    // are the action space's.
    double low = -kInf, high = kInf;
    if (b.name == "torso_quaternion") {
      low = -1.0;
      high = 1.0;
    }
    if (b.name == "foot_forces") low = 0.0;
    for (int i = 0; i < b.size; ++i) Add(space, layout.names()[b.offset + i], low, high);
  }
  return space;
}

BoxSpace MakeActionSpace(const std::vector<std::string>& joints, const std::vector<double>& lower,
                         const std::vector<double>& upper) {
  BoxSpace space;
  for (size_t i = 0; i < joints.size(); ++i) Add(space, "target_" + joints[i], lower[i], upper[i]);
  return space;
}

}  // namespace walkopt
