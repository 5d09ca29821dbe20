#ifndef WALKOPT_OPTIMIZERS_REGISTRY_H_
#define WALKOPT_OPTIMIZERS_REGISTRY_H_

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "optimizers/optimizer.h"

namespace walkopt {

// Thrown for an unknown optimizer name or bad parameter. `key` is the parameter name
// ("" for the optimizer name itself), so the study can report "file: optimizer.params.key: ...".
class OptimizerConfigError : public std::invalid_argument {
 public:
  OptimizerConfigError(std::string key, const std::string& message)
      : std::invalid_argument(message), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

// Every registered name: "ga", "cmaes", "random", "nlopt:LN_BOBYQA", ..., "ceres:lsq",
// "ceres:lbfgs".
std::vector<std::string> OptimizerNames();

// One line per name, for `study optimize --list`.
std::string DescribeOptimizer(const std::string& name);

// `params` is a JSON object of algorithm parameters (from the study YAML); unknown keys and
// out-of-range values throw OptimizerConfigError.
std::unique_ptr<Optimizer> MakeOptimizer(const std::string& name,
                                         const nlohmann::json& params = nlohmann::json::object());

}  // namespace walkopt

#endif  // WALKOPT_OPTIMIZERS_REGISTRY_H_
