#include "problems/individual.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "base/config_reader.h"
#include "base/data_dir.h"
#include "problems/gait_library.h"
#include "problems/genome.h"

namespace walkopt {
namespace {

// Shortest text that reads back as the same double, so files round-trip exactly and stay
// readable (yaml-cpp's emitter would print 17 digits: 0.10000000000000001).
std::string ShortestRepr(double v) {
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, result.ptr);
}

std::vector<std::string> GeneNames() {
  const GenomeSpec spec = GenomeSpec::PaperDefault();
  std::vector<std::string> names;
  for (const auto& g : spec.genes()) names.push_back(g.name);
  return names;
}

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// A walking individual (problem type walking, or any gait gene name) must list exactly the
// gait genes; other individuals (a test function's best: x0, x1, ...) are taken as given.
bool IsWalking(const std::map<std::string, double>& genes, const YAML::Node& problem) {
  if (problem.IsMap() && problem["type"] && problem["type"].IsScalar()) {
    return problem["type"].Scalar() == "walking";
  }
  const std::vector<std::string> known = GeneNames();
  for (const auto& [name, value] : genes) {
    if (Contains(known, name)) return true;
  }
  return false;
}

}  // namespace

void RefuseMovedGaitPath(const std::string& file) {
  const std::string old_folder = "configs/individuals/";
  const size_t at = file.find(old_folder);
  if (at == std::string::npos || std::filesystem::exists(file)) return;
  std::string moved = file;
  moved.replace(at, old_folder.size(), "configs/gaits/");
  const std::string why = ": no such file; the gaits moved from configs/individuals/ to ";
  throw ConfigError(file + why + "configs/gaits/: " + moved);
}

Individual LoadIndividual(const std::string& file) {
  RefuseMovedGaitPath(file);
  const ConfigReader root = ConfigReader::FromFile(file);
  for (const char* key : {"fitness", "genes", "problem"}) root.Allow(key);
  Individual ind;
  ind.name = root.GetString("name", std::filesystem::path(file).stem().string());
  ind.source = root.GetString("source", "");
  if (root.Has("fitness")) ind.fitness = root.GetDouble("fitness", 0);
  if (root.Has("problem")) {
    const YAML::Node problem = root.node()["problem"];
    if (!problem.IsMap()) root.Fail("problem", "expected a mapping of problem settings");
    ind.problem = YAML::Clone(problem);
  }

  if (root.Has("library")) {
    if (root.Has("genes")) root.Fail("library", "an individual takes either genes or a library");
    ind.genes = ReadGaitLibrary(root.Child("library"));
    root.CheckNoUnknownKeys();
    return ind;
  }
  if (!root.Has("genes")) root.Fail("genes", "required mapping of gene name to value is missing");
  const ConfigReader genes = root.Child("genes");
  for (const auto& key : genes.Keys()) ind.genes[key] = genes.RequireDouble(key);
  if (ind.genes.empty()) root.Fail("genes", "no genes");

  if (IsWalking(ind.genes, ind.problem)) {
    const std::vector<std::string> known = WalkingGeneNames(ind.genes);
    for (const auto& key : genes.Keys()) {
      if (Contains(known, key)) continue;
      const std::string suggestion = SuggestKey(key, known);
      genes.Fail(
          key, "unknown gene" +
                   (suggestion.empty() ? std::string() : " (did you mean '" + suggestion + "'?)"));
    }
    // Genes added after the format was fixed, with the value that means "absent": files
    // written before them are the gaits they always were (Ky = 0 is the open-loop gait).
    // St, Sl, Ss, Sw, Sk, Sg, Sj: a library's crest genes, at the values that switch as before
    // them (Sw = 0: no crest trigger).
    static const std::map<std::string, double> kLaterGenes = {
        {"Ky", 0.0}, {"Kl", 0.0}, {"Oa", 0.0}, {"F", 0.0},  {"Fb", 0.0}, {"ta", 0.0},
        {"Kp", 0.0}, {"Pr", 0.0}, {"Kd", 0.0}, {"Kr", 0.0}, {"St", 0.0}, {"Sl", 0.0},
        {"Ss", 1.0}, {"Sw", 0.0}, {"Sk", 0.0}, {"Sg", 0.0}, {"Sj", 0.25}};
    for (const auto& [name, value] : kLaterGenes) {
      for (const char* prefix : {"", "up.", "down."}) {
        if (Contains(known, prefix + name)) ind.genes.emplace(prefix + name, value);
      }
    }
    // Every gene, free and fixed, so a replay never depends on today's defaults.
    for (const auto& name : known) {
      if (!ind.genes.count(name)) genes.Fail(name, "gene is missing (files list every gene)");
    }
  }
  root.CheckNoUnknownKeys();
  return ind;
}

// A `library:` mapping: {flat: FILE, up: FILE, down: FILE, switch: {Su, Sd, Sf, Sb}}, each
// FILE an individual (up and down optional); its genes as GaitLibrary names them.
std::map<std::string, double> ReadGaitLibrary(const ConfigReader& library) {
  std::map<std::string, double> genes;
  if (!library.Has("flat"))
    library.Fail("flat", "a gait library needs its flat gait (an individual file)");
  if (!library.Has("up") && !library.Has("down")) {
    library.Fail("up", "a gait library needs an up or a down gait besides the flat one");
  }
  for (const char* terrain : {"flat", "up", "down"}) {
    if (!library.Has(terrain)) continue;
    // Relative to the working directory, else to the data folder (configs/gaits/...).
    std::string file = library.GetString(terrain, "");
    if (!std::filesystem::exists(file) && std::filesystem::path(file).is_relative() &&
        std::filesystem::exists(DataPath(file))) {
      file = DataPath(file);
    }
    Individual gait;
    try {
      gait = LoadIndividual(file);
    } catch (const ConfigError& e) {
      library.Fail(terrain, e.what());
    }
    if (GaitLibrary::IsLibrary(gait.genes))
      library.Fail(terrain, file + " is a gait library, not one gait");
    const std::string prefix = std::string(terrain) == "flat" ? "" : std::string(terrain) + ".";
    for (const auto& [name, value] : gait.genes) genes[prefix + name] = value;
  }
  const ConfigReader rule = library.Child("switch");
  for (const auto& [name, fallback] : GaitLibrary::SwitchDefaults()) {
    genes[name] = rule.GetDouble(name, fallback);
    // Z: a reading, either sign; the rest are thresholds, a time and a count.
    if (name[0] != 'Z' && !(genes[name] >= 0)) rule.Fail(name, "must be >= 0");
  }
  rule.CheckNoUnknownKeys();
  library.CheckNoUnknownKeys();
  return genes;
}

namespace {

// Written beside the target and renamed over it, so a reader never sees half a file.
void WriteAtomically(const std::string& file, const std::string& yaml) {
  const std::string tmp = file + ".tmp";
  {
    std::ofstream f(tmp, std::ios::trunc);
    f << yaml << "\n";
    f.close();
    if (!f) {
      std::remove(tmp.c_str());
      throw std::runtime_error(file + ": cannot write " + tmp);
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw std::runtime_error(file + ": cannot rename " + tmp + ": " + ec.message());
  }
}

}  // namespace

void SaveIndividual(const Individual& individual, const std::string& file) {
  if (individual.genes.empty()) throw std::invalid_argument(file + ": no genes");
  for (const auto& [name, value] : individual.genes) {
    if (!std::isfinite(value)) {
      throw std::invalid_argument(file + ": gene '" + name + "' is not finite");
    }
  }
  const bool walking = IsWalking(individual.genes, individual.problem);
  const std::vector<std::string> known =
      walking ? WalkingGeneNames(individual.genes) : std::vector<std::string>();
  // Refused here because LoadIndividual would refuse the file.
  for (const auto& [name, value] : individual.genes) {
    if (walking && !Contains(known, name)) {
      throw std::invalid_argument(file + ": unknown gene '" + name + "'");
    }
  }
  for (const auto& name : known) {
    if (!individual.genes.count(name)) {
      throw std::invalid_argument(file + ": gene '" + name + "' is missing");
    }
  }
  if (individual.fitness && !std::isfinite(*individual.fitness)) {
    throw std::invalid_argument(file + ": fitness is not finite");
  }

  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << individual.name;
  out << YAML::Key << "source" << YAML::Value << individual.source;
  if (individual.fitness) {
    out << YAML::Key << "fitness" << YAML::Value << ShortestRepr(*individual.fitness);
  }
  // Gait genes in the genome's (the paper's) order; other genes in the map's order.
  out << YAML::Key << "genes" << YAML::Value << YAML::BeginMap;
  for (const auto& name : known) {
    out << YAML::Key << name << YAML::Value << ShortestRepr(individual.genes.at(name));
  }
  if (!walking) {
    for (const auto& [name, value] : individual.genes) {
      out << YAML::Key << name << YAML::Value << ShortestRepr(value);
    }
  }
  out << YAML::EndMap;
  if (individual.problem.IsDefined() && !individual.problem.IsNull()) {
    out << YAML::Key << "problem" << YAML::Value << individual.problem;
  }
  out << YAML::EndMap;
  if (!out.good()) throw std::runtime_error(file + ": cannot emit YAML: " + out.GetLastError());

  WriteAtomically(file, out.c_str());
}

}  // namespace walkopt
