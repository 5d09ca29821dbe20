#ifndef WALKOPT_OPTIMIZERS_STATE_JSON_H_
#define WALKOPT_OPTIMIZERS_STATE_JSON_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "optimizers/types.h"

namespace walkopt {

// JSON encoding for optimizer state. nlohmann writes infinities and NaN as null, which would
// lose failed evaluations (objective +inf) on a save/load round trip, so non-finite values are
// written as the strings "inf", "-inf" and "nan". Finite doubles round-trip bit-exactly.
nlohmann::json DoubleToJson(double value);
double DoubleFromJson(const nlohmann::json& value);
nlohmann::json VectorToJson(const Vector& values);
Vector VectorFromJson(const nlohmann::json& values);
nlohmann::json VectorsToJson(const std::vector<Vector>& rows);
std::vector<Vector> VectorsFromJson(const nlohmann::json& rows);
nlohmann::json BoundsToJson(const Bounds& bounds);
Bounds BoundsFromJson(const nlohmann::json& value);

// Throws std::invalid_argument unless state["optimizer"] == name, so a state file cannot be
// loaded into the wrong algorithm.
void CheckStateOwner(const nlohmann::json& state, const std::string& name);

// Throws std::invalid_argument if the bounds are malformed (sizes differ, empty, lower > upper,
// not finite). Every optimizer calls it in Initialize().
void CheckBounds(const Bounds& bounds);

}  // namespace walkopt

#endif  // WALKOPT_OPTIMIZERS_STATE_JSON_H_
