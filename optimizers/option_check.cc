#include "optimizers/option_check.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace walkopt {

void OptionCheck::Number(const char* key, double value, double min, double max) {
  if (!(value >= min && value <= max)) {
    Fail(key,
         "a number in [" + nlohmann::json(min).dump() + ", " + nlohmann::json(max).dump() + "]",
         nlohmann::json(value).dump());
  }
}

void OptionCheck::NumberAbove(const char* key, double value, double above, double max) {
  if (!(value > above && value <= max)) {
    Fail(key,
         "a number in (" + nlohmann::json(above).dump() + ", " + nlohmann::json(max).dump() + "]",
         nlohmann::json(value).dump());
  }
}

void OptionCheck::OptionalNumber(const char* key, const std::optional<double>& value) {
  if (value && !std::isfinite(*value)) Fail(key, "a finite number", nlohmann::json(*value).dump());
}

void OptionCheck::Fail(const char* key, const std::string& what, const std::string& got) {
  Require(false, key, std::string(key) + " must be " + what + ", got " + got);
}

}  // namespace walkopt
