#include "base/config_reader.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace walkopt {
namespace {

std::string Describe(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}

size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

// YAML requires a mapping's keys to be unique, but yaml-cpp keeps every pair and its lookups
// see only one of them: a pasted second `seed:` would silently win or lose. So every mapping in
// the file is scanned once, and the second occurrence of a key is an error.
void CheckUniqueKeys(const YAML::Node& node, const std::string& file, const std::string& path) {
  if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) {
      CheckUniqueKeys(node[i], file, path + "[" + std::to_string(i) + "]");
    }
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, int> first_line;
  for (const auto& kv : node) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "(complex key)";
    const std::string key_path = path.empty() ? key : path + "." + key;
    const int line = kv.first.Mark().line + 1;
    const auto [it, inserted] = first_line.emplace(key, line);
    if (!inserted) {
      throw ConfigError(file + ": line " + std::to_string(line) + ": " + key_path +
                        ": duplicate key (first at line " + std::to_string(it->second) + ")");
    }
    CheckUniqueKeys(kv.second, file, key_path);
  }
}

}  // namespace

std::string SuggestKey(const std::string& key, const std::vector<std::string>& candidates) {
  std::string best;
  size_t best_d = std::max<size_t>(2, key.size() / 3) + 1;
  for (const auto& c : candidates) {
    const size_t d = EditDistance(key, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

ConfigReader::ConfigReader(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)),
      file_(std::move(file)),
      path_(std::move(path)),
      used_(std::make_shared<std::set<std::string>>()) {}

ConfigReader ConfigReader::FromFile(const std::string& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw ConfigError(file + ": is a directory");
  // A config is a few kilobytes; a multi-megabyte file is a mistake (a results CSV, a binary)
  // and parsing it would take long and much memory before failing anyway.
  constexpr uintmax_t kMaxBytes = 4u << 20;
  const uintmax_t size = std::filesystem::file_size(file, ec);
  if (!ec && size > kMaxBytes) {
    throw ConfigError(file + ": too large for a config (" + std::to_string(size) +
                      " bytes, at most " + std::to_string(kMaxBytes) + ")");
  }
  std::ifstream in(file);
  if (!in) throw ConfigError(file + ": cannot open file: " + std::strerror(errno));
  YAML::Node root;
  try {
    root = YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file + ": line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) throw ConfigError(file + ": expected a YAML mapping at the top level");
  CheckUniqueKeys(root, file, "");
  return ConfigReader(root, file);
}

std::string ConfigReader::KeyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void ConfigReader::Fail(const std::string& key, const std::string& what) const {
  const std::string where = key.empty() ? (path_.empty() ? "(top)" : path_) : KeyPath(key);
  throw ConfigError(file_ + ": " + where + ": " + what);
}

YAML::Node ConfigReader::Get(const std::string& key) const {
  used_->insert(key);
  if (!node_.IsMap()) return YAML::Node();
  return node_[key];
}

bool ConfigReader::Has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

void ConfigReader::Allow(const std::string& key) const { used_->insert(key); }

double ConfigReader::GetDouble(const std::string& key, double fallback) const {
  YAML::Node n = Get(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  double v;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
    Fail(key, "expected a number, got " + Describe(n));
  }
  return v;
}

double ConfigReader::RequireDouble(const std::string& key) const {
  if (!Has(key)) Fail(key, "required number is missing");
  return GetDouble(key, 0);
}

int64_t ConfigReader::GetInt(const std::string& key, int64_t fallback) const {
  YAML::Node n = Get(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  int64_t v;
  if (!n.IsScalar() || !YAML::convert<int64_t>::decode(n, v)) {
    Fail(key, "expected an integer, got " + Describe(n));
  }
  return v;
}

bool ConfigReader::GetBool(const std::string& key, bool fallback) const {
  YAML::Node n = Get(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  bool v;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
    Fail(key, "expected true or false, got " + Describe(n));
  }
  return v;
}

std::string ConfigReader::GetString(const std::string& key, const std::string& fallback) const {
  YAML::Node n = Get(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  if (!n.IsScalar()) Fail(key, "expected a string, got " + Describe(n));
  return n.Scalar();
}

std::string ConfigReader::RequireString(const std::string& key) const {
  if (!Has(key)) Fail(key, "required key is missing");
  return GetString(key, "");
}

std::vector<double> ConfigReader::GetDoubleList(const std::string& key,
                                                const std::vector<double>& fallback) const {
  YAML::Node n = Get(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  if (!n.IsSequence()) Fail(key, "expected a list of numbers, got " + Describe(n));
  std::vector<double> out;
  for (size_t i = 0; i < n.size(); ++i) {
    double v;
    if (!n[i].IsScalar() || !YAML::convert<double>::decode(n[i], v) || !std::isfinite(v)) {
      Fail(key + "[" + std::to_string(i) + "]", "expected a number, got " + Describe(n[i]));
    }
    out.push_back(v);
  }
  return out;
}

std::vector<std::string> ConfigReader::GetStringList(
    const std::string& key, const std::vector<std::string>& fallback) const {
  YAML::Node n = Get(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  if (!n.IsSequence()) Fail(key, "expected a list of strings, got " + Describe(n));
  std::vector<std::string> out;
  for (size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar()) {
      Fail(key + "[" + std::to_string(i) + "]", "expected a string, got " + Describe(n[i]));
    }
    out.push_back(n[i].Scalar());
  }
  return out;
}

ConfigReader ConfigReader::Child(const std::string& key) const {
  YAML::Node n = Get(key);
  if (!n.IsDefined() || n.IsNull()) {
    return ConfigReader(YAML::Node(YAML::NodeType::Map), file_, KeyPath(key));
  }
  if (!n.IsMap()) Fail(key, "expected a mapping, got " + Describe(n));
  return ConfigReader(n, file_, KeyPath(key));
}

std::vector<std::string> ConfigReader::Keys() const {
  std::vector<std::string> keys;
  if (!node_.IsMap()) return keys;
  for (const auto& kv : node_) keys.push_back(kv.first.as<std::string>());
  return keys;
}

void ConfigReader::CheckNoUnknownKeys() const {
  if (!node_.IsMap()) return;
  std::vector<std::string> known(used_->begin(), used_->end());
  for (const auto& key : Keys()) {
    if (used_->count(key)) continue;
    const std::string suggestion = SuggestKey(key, known);
    Fail(key, "unknown key" +
                  (suggestion.empty() ? std::string() : " (did you mean '" + suggestion + "'?)"));
  }
}

}  // namespace walkopt
