#ifndef WALKOPT_OPTIMIZERS_PARAM_READER_H_
#define WALKOPT_OPTIMIZERS_PARAM_READER_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace walkopt {

// Reads an optimizer's JSON parameter object with type and range checks. Every problem throws
// OptimizerConfigError naming the key, so the study can point at the offending YAML line.
// Call Finish() last: it rejects keys that no getter asked for.
class ParamReader {
 public:
  ParamReader(std::string optimizer, const nlohmann::json& params);

  // Inclusive ranges.
  int64_t Int(const std::string& key, int64_t fallback, int64_t min, int64_t max);
  double Double(const std::string& key, double fallback, double min, double max);
  // Range (above, max]: for quantities that must exceed a value, e.g. be strictly positive.
  double DoubleAbove(const std::string& key, double fallback, double above, double max);
  double PositiveDouble(const std::string& key, double fallback, double max) {
    return DoubleAbove(key, fallback, 0.0, max);
  }
  std::optional<double> OptionalDouble(const std::string& key);
  bool Bool(const std::string& key, bool fallback);
  std::string Choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& choices);
  void Finish() const;

  // The visitor form for an Options' Fields() (optimizers/option_check.h): reads `key` into
  // `value`, which keeps its in-class default when the key is absent.
  template <class T>
  void Integer(const char* key, T& value, int64_t min, int64_t max) {
    value = static_cast<T>(Int(key, value, min, max));
  }
  void Number(const char* key, double& value, double min, double max) {
    value = Double(key, value, min, max);
  }
  void NumberAbove(const char* key, double& value, double above, double max) {
    value = DoubleAbove(key, value, above, max);
  }
  void OptionalNumber(const char* key, std::optional<double>& value) {
    const bool given = params_.contains(key);
    const std::optional<double> read = OptionalDouble(key);
    if (given) value = read;
  }
  void Flag(const char* key, bool& value) { value = Bool(key, value); }
  template <class T>
  void OneOf(const char* key, T& value, const std::vector<std::pair<std::string, T>>& names) {
    std::vector<std::string> choices;
    std::string fallback;
    for (const auto& [name, v] : names) {
      choices.push_back(name);
      if (v == value) fallback = name;
    }
    const std::string chosen = Choice(key, fallback, choices);
    for (const auto& [name, v] : names) {
      if (name == chosen) value = v;
    }
  }
  // Cross-field conditions are checked after reading (IsValid), not here.
  void Require(bool, const char*, const std::string&) {}

 private:
  const nlohmann::json* Find(const std::string& key);
  [[noreturn]] void Fail(const std::string& key, const std::string& what,
                         const nlohmann::json& value) const;

  std::string optimizer_;
  nlohmann::json params_;
  std::set<std::string> known_;
};

}  // namespace walkopt

#endif  // WALKOPT_OPTIMIZERS_PARAM_READER_H_
