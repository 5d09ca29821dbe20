#ifndef WALKOPT_TESTS_PROBLEMS_CONFIG_ERROR_OF_H_
#define WALKOPT_TESTS_PROBLEMS_CONFIG_ERROR_OF_H_

#include <string>

#include "base/config_reader.h"

namespace walkopt {

// The one-line ConfigError message `build()` throws, or "" if it does not throw.
template <class Build>
std::string ConfigErrorOf(Build&& build) {
  try {
    build();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace walkopt

#endif  // WALKOPT_TESTS_PROBLEMS_CONFIG_ERROR_OF_H_
