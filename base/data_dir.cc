#include "base/data_dir.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

namespace walkopt {
namespace {

namespace fs = std::filesystem;

// Function-local so a registration during static initialisation finds it constructed.
std::string& RegisteredDir() {
  static std::string dir;
  return dir;
}

bool HoldsData(const std::string& dir) {
  std::error_code error;
  return !dir.empty() && fs::is_regular_file(fs::path(dir) / "env/models/nao_h25.urdf", error);
}

std::string ExecutableDataDir() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (error) return "";
  return (exe.parent_path().parent_path() / "share/walkopt").string();
}

std::string FindDataDir() {
  if (const char* env = std::getenv("WALKOPT_DATA_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  const std::vector<std::string> candidates = {RegisteredDir(), ExecutableDataDir(),
                                               WALKOPT_SOURCE_DIR, WALKOPT_INSTALL_DATA_DIR};
  for (const std::string& dir : candidates) {
    if (HoldsData(dir)) return dir;
  }
  return WALKOPT_SOURCE_DIR;
}

}  // namespace

std::string DataDir() {
  static const std::string dir = FindDataDir();
  return dir;
}

std::string DataPath(const std::string& relative) { return DataDir() + "/" + relative; }

bool RegisterPackageDataDir(const char* dir) {
  RegisteredDir() = dir;
  return true;
}

}  // namespace walkopt
