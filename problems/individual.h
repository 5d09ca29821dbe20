#ifndef WALKOPT_PROBLEMS_INDIVIDUAL_H_
#define WALKOPT_PROBLEMS_INDIVIDUAL_H_

#include <yaml-cpp/yaml.h>

#include <map>
#include <optional>
#include <string>

#include "base/config_reader.h"

namespace walkopt {

// An individual file (configs/individuals/*.yaml, a study's best.yaml):
//   name: paper_table4_flat
//   source: "Villela & Colombini, Table 4"
//   fitness: 260            # optional, as evaluated when written
//   genes: {T: 295, A: -0.872, B: -0.117, Oc: -0.211, C: 3.29, Oj: 0.622, tj: 0.171,
//           Dp: 0.357, Dn: 0.307, E: -0.0128}   # every gene, free and fixed
//   problem: {...}          # the walking problem settings it was evolved with (terrain,
//                           # episode, env, genome); replay uses them, flags override them
struct Individual {
  std::string name;
  std::string source;
  std::optional<double> fitness;
  std::map<std::string, double> genes;
  YAML::Node problem;  // may be null: then replay uses the default walking settings
};

// A gait library instead of `genes` (problems/gait_library.h):
//   library: {flat: FILE, up: FILE, down: FILE, switch: {Su: 0.044, Sd: 0.044, Sf: 0.026, Sb:
//   0.25}}
// each FILE one gait's individual file (up or down may be left out, switch too).
Individual LoadIndividual(const std::string& file);  // throws ConfigError
// The genes of a `library:` mapping (above), as GaitLibrary names them. Throws ConfigError.
std::map<std::string, double> ReadGaitLibrary(const ConfigReader& library);
void SaveIndividual(const Individual& individual, const std::string& file);  // atomic write

}  // namespace walkopt

#endif  // WALKOPT_PROBLEMS_INDIVIDUAL_H_
