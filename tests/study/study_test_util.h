// Helpers for the study tests: temporary folders, running the real `study` binary, reading
// and writing files, checking PNGs. One copy for all of tests/study/.
#ifndef WALKOPT_TESTS_STUDY_STUDY_TEST_UTIL_H_
#define WALKOPT_TESTS_STUDY_STUDY_TEST_UTIL_H_

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace walkopt::study_test {

namespace fs = std::filesystem;

// A fresh folder under the system temp dir, removed on destruction.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = fs::temp_directory_path() /
            ("walkopt_study_test_" + std::to_string(::getpid()) + "_" + std::to_string(rd()));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

inline std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

inline void WriteFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

struct CliResult {
  int code = -1;
  std::string out;
  std::string err;
};

inline std::string Quote(const std::string& s) { return "'" + s + "'"; }

// Runs `study <args>` with stdout captured and stderr in a file. `env` (e.g. "PATH=/x") sets
// environment variables for this run only.
inline CliResult RunStudyCli(const std::string& args, const std::string& env = "") {
  TempDir tmp;
  const std::string err_file = tmp / "stderr";
  const std::string command = (env.empty() ? "" : "env " + env + " ") +
                              std::string(WALKOPT_STUDY_BIN) + " " + args + " 2>" + err_file;
  CliResult r;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  for (size_t n; (n = std::fread(buf, 1, sizeof(buf), pipe)) > 0;) r.out.append(buf, n);
  const int status = ::pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = ReadFile(err_file);
  return r;
}

// Newlines in `text`: an error message is exactly one line ending in one.
inline long NewlineCount(const std::string& text) {
  return std::count(text.begin(), text.end(), '\n');
}

// A real image: the PNG signature, some content, and an IHDR chunk whose big-endian width and
// height are at least the given size (a failed gnuplot leaves an empty or tiny file).
inline bool IsPng(const fs::path& file, unsigned min_width = 300, unsigned min_height = 200) {
  const std::string bytes = ReadFile(file);
  if (bytes.size() < 5000 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return false;
  if (bytes.compare(12, 4, "IHDR") != 0) return false;
  auto be32 = [&](size_t at) {
    uint32_t v = 0;
    for (size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  return be32(16) >= min_width && be32(20) >= min_height;
}

inline std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

inline std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  return cells;
}

inline std::string SourcePath(const std::string& relative) {
  return std::string(WALKOPT_SOURCE_DIR) + "/" + relative;
}

// Runs the rest of a scope in `dir` (as bin/study runs in the repository root), then returns.
class ScopedCurrentPath {
 public:
  explicit ScopedCurrentPath(const fs::path& dir) : before_(fs::current_path()) {
    fs::current_path(dir);
  }
  ~ScopedCurrentPath() { fs::current_path(before_); }
  ScopedCurrentPath(const ScopedCurrentPath&) = delete;
  ScopedCurrentPath& operator=(const ScopedCurrentPath&) = delete;

 private:
  fs::path before_;
};

}  // namespace walkopt::study_test

#endif  // WALKOPT_TESTS_STUDY_STUDY_TEST_UTIL_H_
