#include "optimizers/param_reader.h"

#include <cmath>
#include <limits>

#include "optimizers/registry.h"

namespace walkopt {

ParamReader::ParamReader(std::string optimizer, const nlohmann::json& params)
    : optimizer_(std::move(optimizer)),
      params_(params.is_null() ? nlohmann::json::object() : params) {
  if (!params_.is_object()) {
    throw OptimizerConfigError("", "parameters of optimizer '" + optimizer_ +
                                       "' must be a mapping, got " + params_.dump());
  }
}

const nlohmann::json* ParamReader::Find(const std::string& key) {
  known_.insert(key);
  auto it = params_.find(key);
  return it == params_.end() ? nullptr : &*it;
}

void ParamReader::Fail(const std::string& key, const std::string& what,
                       const nlohmann::json& value) const {
  throw OptimizerConfigError(key, "parameter '" + key + "' of optimizer '" + optimizer_ +
                                      "' must be " + what + ", got " + value.dump());
}

int64_t ParamReader::Int(const std::string& key, int64_t fallback, int64_t min, int64_t max) {
  const nlohmann::json* v = Find(key);
  if (!v) return fallback;
  const std::string what =
      "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  int64_t n = 0;
  if (v->is_number_integer()) {
    if (v->is_number_unsigned() &&
        v->get<uint64_t>() > static_cast<uint64_t>(std::numeric_limits<int64_t>::max())) {
      Fail(key, what, *v);
    }
    n = v->get<int64_t>();
  } else if (v->is_number_float()) {
    // YAML readers may hand over 150.0 for 150; accept exact integers only.
    const double d = v->get<double>();
    if (!(std::floor(d) == d && std::abs(d) < 9.0e15)) Fail(key, what, *v);
    n = static_cast<int64_t>(d);
  } else {
    Fail(key, what, *v);
  }
  if (n < min || n > max) Fail(key, what, *v);
  return n;
}

double ParamReader::Double(const std::string& key, double fallback, double min, double max) {
  const nlohmann::json* v = Find(key);
  if (!v) return fallback;
  const std::string what =
      "a number in [" + nlohmann::json(min).dump() + ", " + nlohmann::json(max).dump() + "]";
  if (!v->is_number()) Fail(key, what, *v);
  const double d = v->get<double>();
  if (!(d >= min && d <= max)) Fail(key, what, *v);
  return d;
}

double ParamReader::DoubleAbove(const std::string& key, double fallback, double above, double max) {
  const nlohmann::json* v = Find(key);
  if (!v) return fallback;
  const std::string what =
      "a number in (" + nlohmann::json(above).dump() + ", " + nlohmann::json(max).dump() + "]";
  if (!v->is_number()) Fail(key, what, *v);
  const double d = v->get<double>();
  if (!(d > above && d <= max)) Fail(key, what, *v);
  return d;
}

std::optional<double> ParamReader::OptionalDouble(const std::string& key) {
  const nlohmann::json* v = Find(key);
  if (!v || v->is_null()) return std::nullopt;
  if (!v->is_number() || !std::isfinite(v->get<double>())) Fail(key, "a finite number", *v);
  return v->get<double>();
}

bool ParamReader::Bool(const std::string& key, bool fallback) {
  const nlohmann::json* v = Find(key);
  if (!v) return fallback;
  if (!v->is_boolean()) Fail(key, "true or false", *v);
  return v->get<bool>();
}

std::string ParamReader::Choice(const std::string& key, const std::string& fallback,
                                const std::vector<std::string>& choices) {
  const nlohmann::json* v = Find(key);
  if (!v) return fallback;
  std::string list;
  for (const std::string& c : choices) list += (list.empty() ? "" : "|") + c;
  if (!v->is_string()) Fail(key, "one of " + list, *v);
  const std::string s = v->get<std::string>();
  for (const std::string& c : choices) {
    if (s == c) return s;
  }
  Fail(key, "one of " + list, *v);
}

void ParamReader::Finish() const {
  for (auto it = params_.begin(); it != params_.end(); ++it) {
    const std::string& key = it.key();
    if (!known_.count(key)) {
      throw OptimizerConfigError(
          key, "unknown parameter '" + key + "' for optimizer '" + optimizer_ + "'");
    }
  }
}

}  // namespace walkopt
