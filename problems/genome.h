#ifndef WALKOPT_PROBLEMS_GENOME_H_
#define WALKOPT_PROBLEMS_GENOME_H_

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "base/config_reader.h"

namespace walkopt {

// One gene of the sinusoid gait. Free genes (no `fixed`) are the optimisation variables.
struct GeneSpec {
  std::string name;
  double lower = 0;
  double upper = 0;
  std::optional<double> fixed;
  std::string description;
};

// The genome layout: the paper's 10 free genes with the authors' bounds (implementation-facts
// table) plus the fixed genes, all overridable from YAML:
//   genome:
//     - {name: T, lower: 200, upper: 600}
//     - {name: E, fixed: 0}
class GenomeSpec {
 public:
  static GenomeSpec PaperDefault();
  // Reads a `genome:` list; each entry overrides or frees/fixes a default gene by name.
  // Unknown gene names, lower > upper, missing bounds are ConfigErrors with the key path.
  static GenomeSpec FromConfig(const ConfigReader& parent, const std::string& key);
  // The same on top of `base` instead of the paper's defaults.
  static GenomeSpec FromConfig(const ConfigReader& parent, const std::string& key, GenomeSpec base);
  // A gait library's genome (problems/gait_library.h): every gene of `genes` fixed at its
  // value, the flat gait's in the paper's order, then the up. and down. gaits' and the switching
  // genes (defaults for any missing). `genome:` entries then free the ones to optimise.
  static GenomeSpec Library(const std::map<std::string, double>& genes);

  const std::vector<GeneSpec>& genes() const { return genes_; }
  std::vector<std::string> FreeNames() const;
  std::vector<double> FreeLower() const;
  std::vector<double> FreeUpper() const;
  int FreeCount() const;

  // Full gene map from the free-gene vector (fixed genes filled in).
  std::map<std::string, double> Expand(const std::vector<double>& free) const;
  // Free-gene vector from a gene map (missing free genes are an error: std::invalid_argument).
  std::vector<double> Compress(const std::map<std::string, double>& genes) const;

 private:
  std::vector<GeneSpec> genes_;
};

// The genes a walking individual lists: the gait's (PaperDefault's names) and, when `genes` is
// a gait library's, its up. and down. gaits' and the switching genes.
std::vector<std::string> WalkingGeneNames(const std::map<std::string, double>& genes);

}  // namespace walkopt

#endif  // WALKOPT_PROBLEMS_GENOME_H_
