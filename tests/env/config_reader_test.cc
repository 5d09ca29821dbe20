#include "base/config_reader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace walkopt {
namespace {

// Writes `text` to a fresh file and returns FromFile's error message ("" when it loads).
std::string LoadError(const std::string& text) {
  const std::string file = (std::filesystem::temp_directory_path() /
                            ("config_reader_test_" + std::to_string(::getpid()) + ".yaml"))
                               .string();
  std::ofstream(file) << text;
  std::string error;
  try {
    ConfigReader::FromFile(file);
  } catch (const ConfigError& e) {
    error = e.what();
    EXPECT_EQ(error.rfind(file + ": ", 0), 0u) << error;
  }
  std::filesystem::remove(file);
  return error;
}

TEST(ConfigReaderTest, RejectsADuplicateTopLevelKeyNamingLineAndKey) {
  const std::string e = LoadError("study: s\nseed: 1\nbudget: {}\nseed: 2\n");
  EXPECT_NE(e.find(": line 4: seed: duplicate key (first at line 2)"), std::string::npos) << e;
}

TEST(ConfigReaderTest, RejectsDuplicatesInNestedFlowAndListMappings) {
  EXPECT_NE(LoadError("a:\n  b:\n    c: 1\n    c: 2\n").find("line 4: a.b.c: duplicate"),
            std::string::npos);
  EXPECT_NE(LoadError("a: {x: 1, x: 2}\n").find("a.x: duplicate"), std::string::npos);
  EXPECT_NE(LoadError("g:\n  - {name: T}\n  - {name: A, name: B}\n").find("g[1].name: duplicate"),
            std::string::npos);
}

TEST(ConfigReaderTest, SameKeyInDifferentMappingsIsFine) {
  EXPECT_EQ(LoadError("a: {x: 1}\nb: {x: 1}\nl: [{x: 1}, {x: 2}]\n"), "");
}

TEST(ConfigReaderTest, RejectsDirectoriesAndHugeFiles) {
  const std::string dir = std::filesystem::temp_directory_path().string();
  try {
    ConfigReader::FromFile(dir);
    ADD_FAILURE() << "a directory loaded";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), dir + ": is a directory");
  }
  EXPECT_NE(LoadError("a: 1\n" + std::string(5 << 20, '#')).find("too large"), std::string::npos);
}

}  // namespace
}  // namespace walkopt
