#ifndef WALKOPT_TESTS_ENV_ENV_YAML_H_
#define WALKOPT_TESTS_ENV_ENV_YAML_H_

// The env tests' way into ParseEnvConfig: an `env:` mapping written as YAML text, read as if from
// the file e.yaml.

#include <yaml-cpp/yaml.h>

#include <string>

#include "base/config_reader.h"
#include "env/env_config.h"

namespace walkopt::env_test {

inline EnvConfig Parse(const std::string& yaml) {
  return ParseEnvConfig(ConfigReader(YAML::Load(yaml), "e.yaml", "env"));
}

// The one-line error a bad config gets, or "" when it parses.
inline std::string ErrorOf(const std::string& yaml) {
  try {
    Parse(yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace walkopt::env_test

#endif  // WALKOPT_TESTS_ENV_ENV_YAML_H_
