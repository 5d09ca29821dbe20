#ifndef WALKOPT_OPTIMIZERS_OPTION_CHECK_H_
#define WALKOPT_OPTIMIZERS_OPTION_CHECK_H_

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "optimizers/registry.h"

namespace walkopt {

// Each optimizer's Options lists its fields once, in a `Fields(options, visitor)` function
// template: key, member, range (and for a choice, its names). Two visitors walk that list:
// ParamReader (optimizers/param_reader.h) maps a JSON object onto the fields, keeping the
// in-class defaults for absent keys, and OptionCheck tests the fields of options built in code,
// so IsValid() and FromJson() share one statement of what is valid.
class OptionCheck {
 public:
  template <class Int>
  void Integer(const char* key, Int value, int64_t min, int64_t max) {
    if (value < min || value > max) {
      Fail(key, "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]",
           std::to_string(value));
    }
  }
  void Number(const char* key, double value, double min, double max);
  void NumberAbove(const char* key, double value, double above, double max);
  void OptionalNumber(const char* key, const std::optional<double>& value);
  void Flag(const char*, bool) {}
  template <class T>
  void OneOf(const char* key, const T& value, const std::vector<std::pair<std::string, T>>& names) {
    for (const auto& [name, v] : names) {
      if (v == value) return;
    }
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : "|") + n.first;
    if constexpr (std::is_same_v<T, std::string>) {
      Fail(key, "one of " + list, "'" + value + "'");
    } else {
      Fail(key, "one of " + list, "a value without a name");
    }
  }
  // A condition across fields, reported against `key`.
  void Require(bool ok, const char* key, const std::string& what) {
    if (!ok && !failed_) {
      failed_ = true;
      why_ = what;
      key_ = key;
    }
  }

  bool ok() const { return !failed_; }
  const std::string& why() const { return why_; }  // the first failure
  const std::string& key() const { return key_; }

 private:
  void Fail(const char* key, const std::string& what, const std::string& got);

  bool failed_ = false;
  std::string why_;
  std::string key_;
};

// The IsValid() of an Options type with a Fields() function template.
template <class Options>
bool CheckOptions(const Options& options, std::string* why) {
  OptionCheck check;
  Options::Fields(options, check);
  if (!check.ok() && why) *why = check.why();
  return check.ok();
}

// A constructor's guard: options that are not valid are refused.
template <class Options>
const Options& Validated(const Options& options, const std::string& optimizer) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument(optimizer + ": " + why);
  return options;
}

// FromJson's last step, for conditions across fields (ParamReader checks each field's range as
// it reads it): throws OptimizerConfigError naming the key.
template <class Options>
void RequireValid(const Options& options) {
  OptionCheck check;
  Options::Fields(options, check);
  if (!check.ok()) throw OptimizerConfigError(check.key(), check.why());
}

}  // namespace walkopt

#endif  // WALKOPT_OPTIMIZERS_OPTION_CHECK_H_
