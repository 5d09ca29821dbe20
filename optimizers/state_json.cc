#include "optimizers/state_json.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace walkopt {

nlohmann::json DoubleToJson(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return value;
}

double DoubleFromJson(const nlohmann::json& value) {
  if (value.is_number()) return value.get<double>();
  if (value.is_string()) {
    const std::string s = value.get<std::string>();
    if (s == "inf") return std::numeric_limits<double>::infinity();
    if (s == "-inf") return -std::numeric_limits<double>::infinity();
    if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  }
  throw std::invalid_argument("optimizer state: expected a number, got " + value.dump());
}

nlohmann::json VectorToJson(const Vector& values) {
  nlohmann::json out = nlohmann::json::array();
  for (double v : values) out.push_back(DoubleToJson(v));
  return out;
}

Vector VectorFromJson(const nlohmann::json& values) {
  Vector out;
  out.reserve(values.size());
  for (const auto& v : values) out.push_back(DoubleFromJson(v));
  return out;
}

nlohmann::json VectorsToJson(const std::vector<Vector>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const Vector& row : rows) out.push_back(VectorToJson(row));
  return out;
}

std::vector<Vector> VectorsFromJson(const nlohmann::json& rows) {
  std::vector<Vector> out;
  out.reserve(rows.size());
  for (const auto& row : rows) out.push_back(VectorFromJson(row));
  return out;
}

nlohmann::json BoundsToJson(const Bounds& bounds) {
  return {{"lower", VectorToJson(bounds.lower)}, {"upper", VectorToJson(bounds.upper)}};
}

Bounds BoundsFromJson(const nlohmann::json& value) {
  return Bounds{VectorFromJson(value.at("lower")), VectorFromJson(value.at("upper"))};
}

void CheckStateOwner(const nlohmann::json& state, const std::string& name) {
  const std::string owner = state.value("optimizer", std::string());
  if (owner != name) {
    throw std::invalid_argument("optimizer state belongs to '" + owner + "', not '" + name + "'");
  }
}

void CheckBounds(const Bounds& bounds) {
  if (bounds.lower.empty() || bounds.lower.size() != bounds.upper.size()) {
    throw std::invalid_argument("bounds: lower and upper must be non-empty and of equal size");
  }
  for (size_t i = 0; i < bounds.lower.size(); ++i) {
    if (!std::isfinite(bounds.lower[i]) || !std::isfinite(bounds.upper[i]) ||
        bounds.lower[i] > bounds.upper[i]) {
      throw std::invalid_argument("bounds: coordinate " + std::to_string(i) +
                                  " needs finite lower <= upper");
    }
  }
}

}  // namespace walkopt
