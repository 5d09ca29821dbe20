#include "study/run/results_folder.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "base/config_reader.h"

namespace walkopt {

namespace fs = std::filesystem;

Individual LoadReplayIndividual(const std::string& path) {
  if (fs::is_directory(path)) {
    const fs::path best = fs::path(path) / "best.yaml";
    if (!fs::exists(best)) throw ConfigError(path + ": no best.yaml in this results folder");
    return LoadIndividual(best.string());
  }
  if (!fs::exists(path)) throw ConfigError(path + ": no such file or folder");
  return LoadIndividual(path);
}

uint64_t DefaultReplaySeed(const std::string& path) {
  const fs::path summary = fs::path(path) / "summary.json";
  if (!fs::is_directory(path) || !fs::exists(summary)) return 0;
  try {
    std::ifstream in(summary);
    const nlohmann::json j = nlohmann::json::parse(in);
    return j.at("best").at("seed").get<uint64_t>();
  } catch (const std::exception&) {
    return 0;  // an unreadable summary only loses the exact repeat
  }
}

}  // namespace walkopt
