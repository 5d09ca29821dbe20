#ifndef WALKOPT_ENV_SETTINGS_TABLE_H_
#define WALKOPT_ENV_SETTINGS_TABLE_H_

// The env settings' one table. Each settings struct (servo, contact, integrator, episode, noise,
// the robot profile's parameters, MuJoCo's, Bullet's) lists its fields once, in a
// `Fields(settings, visitor)` function template: key, member, bound (and for a choice, its
// names), and the conditions across fields. The visitors below walk that list: SettingsReader
// reads a YAML mapping onto the fields (keeping the in-class defaults for absent keys),
// SettingsCheck tests a struct's values, SettingsWriter writes them out (JSON for
// `study env info`, YAML that reads back to the same settings). The same pattern as the
// optimizers' Options (optimizers/option_check.h).

#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "base/config_reader.h"

namespace walkopt {

// The values a number may take: [min, max] with either end open, optionally 0 as well.
struct Bound {
  double min = -1e300;
  double max = 1e300;
  bool min_open = false;
  bool max_open = false;
  bool zero_ok = false;  // 0 is allowed besides the range (a "0 = automatic" setting)
  const char* unit = "";
  const char* note = "";  // said after the range, e.g. "(0 = no limit)"

  static Bound Any() { return {}; }
  static Bound AtLeast(double v) { return {v, 1e300, false, false}; }
  static Bound Above(double v) { return {v, 1e300, true, false}; }
  static Bound In(double a, double b) { return {a, b, false, false}; }
  static Bound Open(double a, double b) { return {a, b, true, true}; }
  static Bound AboveTo(double a, double b) { return {a, b, true, false}; }  // (a, b]
  Bound Unit(const char* u) const { return With(&Bound::unit, u); }
  Bound Note(const char* n) const { return With(&Bound::note, n); }
  Bound OrZero() const { return With(&Bound::zero_ok, true); }

  bool Holds(double v) const;
  std::string Describe() const;  // "must be in [0.001, 0.2] s"

 private:
  template <class T>
  Bound With(T Bound::*member, T value) const {
    Bound b = *this;
    b.*member = value;
    return b;
  }
};

// "a, b or c".
std::string ListNames(const std::vector<std::string>& names);

// The names of a choice whose values are its names.
inline std::vector<std::pair<std::string, std::string>> Names(std::vector<std::string> names) {
  std::vector<std::pair<std::string, std::string>> out;
  for (auto& n : names) out.emplace_back(n, n);
  return out;
}

// The first failing field of a settings struct, by key path inside the struct
// ("contact.mu_dynamic"); empty key: none failed.
struct SettingFailure {
  std::string key;
  std::string what;
  bool failed() const { return !what.empty(); }
};

// Tests values against the table; remembers the first failure.
class SettingsCheck {
 public:
  explicit SettingsCheck(std::string prefix = "") : prefix_(std::move(prefix)) {}

  void Number(const char* key, double value, const Bound& bound) {
    if (!bound.Holds(value)) Fail(key, bound.Describe());
  }
  template <class Int>
  void Integer(const char* key, Int value, int64_t min, int64_t max) {
    if (value < min || value > max) {
      Fail(key, "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
    }
  }
  void Flag(const char*, bool) {}
  void Text(const char*, const std::string&) {}
  void TextList(const char*, const std::vector<std::string>&) {}
  void NumberList(const char*, const std::vector<double>&) {}
  void Complete(const std::vector<double>&, size_t, const std::vector<double>&) {}
  template <class T>
  void OneOf(const char* key, const T& value, const std::vector<std::pair<std::string, T>>& names) {
    std::vector<std::string> list;
    for (const auto& [name, v] : names) {
      if (v == value) return;
      list.push_back(name);
    }
    if constexpr (std::is_same_v<T, std::string>) {
      Fail(key, "must be " + ListNames(list) + ", got '" + value + "'");
    } else {
      Fail(key, "must be " + ListNames(list));
    }
  }
  template <class S>
  void Section(const char* key, const S& section) {
    SettingsCheck child(prefix_ + key + ".");
    S::Fields(section, child);
    if (!failure_.failed()) failure_ = child.failure_;
  }
  // A condition across fields, reported against `key`.
  void Require(bool ok, const std::string& key, const std::string& what) {
    if (!ok) Fail(key, what);
  }

  const SettingFailure& failure() const { return failure_; }

 private:
  void Fail(const std::string& key, const std::string& what) {
    if (!failure_.failed()) failure_ = {prefix_ + key, what};
  }

  std::string prefix_;
  SettingFailure failure_;
};

// The first failure of a settings struct's table (none: failed() is false).
template <class S>
SettingFailure CheckSettings(const S& settings) {
  SettingsCheck check;
  S::Fields(settings, check);
  return check.failure();
}

// Reads a YAML mapping onto a settings struct: each field's type and bound as it is read, then
// the table's conditions across fields; every problem a ConfigError naming the file and key path.
// Unknown keys are refused by Read(); a Section's keys by the section itself.
class SettingsReader {
 public:
  explicit SettingsReader(const ConfigReader& r) : r_(r) {}

  // Reads every field of `settings` from `r` and checks the result; does not check for
  // unknown keys (the caller's mapping may hold more).
  template <class S>
  static void ReadFields(const ConfigReader& r, S& settings) {
    SettingsReader reader(r);
    S::Fields(settings, reader);
    const SettingFailure f = CheckSettings(settings);
    if (f.failed()) r.Fail(f.key, f.what);
  }
  // ReadFields, then refuses keys the table does not list.
  template <class S>
  static void Read(const ConfigReader& r, S& settings) {
    ReadFields(r, settings);
    r.CheckNoUnknownKeys();
  }

  void Number(const char* key, double& value, const Bound& bound) {
    value = r_.GetDouble(key, value);
    if (!bound.Holds(value)) r_.Fail(key, bound.Describe());
  }
  template <class Int>
  void Integer(const char* key, Int& value, int64_t min, int64_t max) {
    const int64_t v = r_.GetInt(key, value);
    if (v < min || v > max) {
      r_.Fail(key, "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
    }
    value = static_cast<Int>(v);
  }
  void Flag(const char* key, bool& value) { value = r_.GetBool(key, value); }
  void Text(const char* key, std::string& value) { value = r_.GetString(key, value); }
  void TextList(const char* key, std::vector<std::string>& value) {
    value = r_.GetStringList(key, value);
  }
  void NumberList(const char* key, std::vector<double>& value) {
    value = r_.GetDoubleList(key, value);
  }
  // A list given short (`short_size` numbers) is completed with `tail`.
  void Complete(std::vector<double>& list, size_t short_size, const std::vector<double>& tail) {
    if (list.size() == short_size) list.insert(list.end(), tail.begin(), tail.end());
  }
  template <class T>
  void OneOf(const char* key, T& value, const std::vector<std::pair<std::string, T>>& names) {
    if (!r_.Has(key)) return r_.Allow(key);
    const std::string got = r_.GetString(key, "");
    std::vector<std::string> list;
    for (const auto& [name, v] : names) {
      if (name == got) {
        value = v;
        return;
      }
      list.push_back(name);
    }
    const std::string hint = SuggestKey(got, list);
    r_.Fail(key, "must be " + ListNames(list) + ", got '" + got + "'" +
                     (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
  }
  template <class S>
  void Section(const char* key, S& section) {
    Read(r_.Child(key), section);
  }
  void Require(bool, const std::string&, const std::string&) {}  // checked after reading

 private:
  const ConfigReader& r_;
};

// The shortest text that reads back as the same double (0.001, not 0.00100000000000000002).
std::string ShortestNumber(double v);

// Writes a settings struct's fields into a mapping node (nlohmann::json or YAML::Node), a
// section as a nested mapping. Numbers as the shortest text that reads back the same.
template <class Node>
class SettingsWriter {
 public:
  template <class S>
  static Node Write(const S& settings) {
    SettingsWriter w;
    S::Fields(settings, w);
    return w.out_;
  }

  void Number(const char* key, double value, const Bound&) { out_[key] = NumberNode(value); }
  template <class Int>
  void Integer(const char* key, Int value, int64_t, int64_t) {
    out_[key] = static_cast<int64_t>(value);
  }
  void Flag(const char* key, bool value) { out_[key] = value; }
  void Text(const char* key, const std::string& value) { out_[key] = value; }
  void TextList(const char* key, const std::vector<std::string>& value) { out_[key] = value; }
  void NumberList(const char* key, const std::vector<double>& value) {
    Node list;
    for (double v : value) list.push_back(NumberNode(v));
    out_[key] = list;
  }
  void Complete(const std::vector<double>&, size_t, const std::vector<double>&) {}
  template <class T>
  void OneOf(const char* key, const T& value, const std::vector<std::pair<std::string, T>>& names) {
    for (const auto& [name, v] : names) {
      if (v == value) out_[key] = name;
    }
  }
  template <class S>
  void Section(const char* key, const S& section) {
    out_[key] = Write(section);
  }
  void Require(bool, const std::string&, const std::string&) {}

  // A number as a node (in YAML the shortest text that reads back the same).
  static Node NumberNode(double value) {
    Node n;
    if constexpr (std::is_same_v<Node, YAML::Node>) {
      n = ShortestNumber(value);
    } else {
      n = value;
    }
    return n;
  }

 private:
  Node out_;
};

// Each field as key and text, in the table's order (numbers as an ostream prints them): for
// one-line descriptions of what differs from the defaults (DescribeProfile).
class SettingsText {
 public:
  using Entries = std::vector<std::pair<std::string, std::string>>;
  template <class S>
  static Entries Of(const S& settings) {
    SettingsText t;
    S::Fields(settings, t);
    return t.out_;
  }

  void Number(const char* key, double value, const Bound&);
  template <class Int>
  void Integer(const char* key, Int value, int64_t, int64_t) {
    out_.emplace_back(key, std::to_string(value));
  }
  void Flag(const char* key, bool value) { out_.emplace_back(key, value ? "true" : "false"); }
  void Text(const char* key, const std::string& value) { out_.emplace_back(key, value); }
  void TextList(const char* key, const std::vector<std::string>& value);
  void NumberList(const char* key, const std::vector<double>& value);
  void Complete(const std::vector<double>&, size_t, const std::vector<double>&) {}
  template <class T>
  void OneOf(const char* key, const T& value, const std::vector<std::pair<std::string, T>>& names) {
    for (const auto& [name, v] : names) {
      if (v == value) out_.emplace_back(key, name);
    }
  }
  template <class S>
  void Section(const char* key, const S& section) {
    for (const auto& [k, v] : Of(section)) out_.emplace_back(std::string(key) + "." + k, v);
  }
  void Require(bool, const std::string&, const std::string&) {}

 private:
  Entries out_;
};

}  // namespace walkopt

#endif  // WALKOPT_ENV_SETTINGS_TABLE_H_
