#ifndef WALKOPT_BASE_CONFIG_READER_H_
#define WALKOPT_BASE_CONFIG_READER_H_

#include <yaml-cpp/yaml.h>

#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace walkopt {

// Bad input: the message is one line naming the file and the key path, e.g.
// "configs/x.yaml: optimizer.population: expected an integer, got 'ten'".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Typed, path-aware reading of one YAML mapping. Every key read is remembered so that
// CheckNoUnknownKeys() can reject misspelt keys with a suggestion. Used by every layer that
// reads configuration (env, problems, optimizers via the study, study).
class ConfigReader {
 public:
  ConfigReader(YAML::Node node, std::string file, std::string path = "");
  static ConfigReader FromFile(const std::string& file);  // throws ConfigError

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }
  std::string KeyPath(const std::string& key) const;  // "a.b.key"

  bool Has(const std::string& key) const;
  double GetDouble(const std::string& key, double fallback) const;
  double RequireDouble(const std::string& key) const;
  int64_t GetInt(const std::string& key, int64_t fallback) const;
  bool GetBool(const std::string& key, bool fallback) const;
  std::string GetString(const std::string& key, const std::string& fallback) const;
  std::string RequireString(const std::string& key) const;
  std::vector<double> GetDoubleList(const std::string& key,
                                    const std::vector<double>& fallback) const;
  std::vector<std::string> GetStringList(const std::string& key,
                                         const std::vector<std::string>& fallback) const;
  // Child mapping (empty mapping when absent); errors if present but not a mapping.
  ConfigReader Child(const std::string& key) const;
  // Keys of this mapping in file order.
  std::vector<std::string> Keys() const;
  // Marks a key as known without reading it.
  void Allow(const std::string& key) const;

  // Throws ConfigError for the first key of this mapping never read nor allowed.
  void CheckNoUnknownKeys() const;

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const;

 private:
  YAML::Node Get(const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::shared_ptr<std::set<std::string>> used_;
};

// Closest candidate by edit distance, or "" if nothing is close.
std::string SuggestKey(const std::string& key, const std::vector<std::string>& candidates);

}  // namespace walkopt

#endif  // WALKOPT_BASE_CONFIG_READER_H_
