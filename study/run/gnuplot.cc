#include "study/run/gnuplot.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace walkopt {
namespace {

namespace fs = std::filesystem;

std::string ShellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Runs a shell command; returns its exit code and its combined output.
std::pair<int, std::string> Capture(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run: " + command);
  std::string out;
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof(buf), pipe)) > 0;) out.append(buf, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

bool GnuplotOnPath() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / "gnuplot";
    if (access(candidate.c_str(), X_OK) == 0) return true;
  }
  return false;
}

std::string LastLine(const std::string& text) {
  std::stringstream lines(text);
  std::string last;
  for (std::string line; std::getline(lines, line);) {
    if (line.find_first_not_of(" \t\r^") != std::string::npos) last = line;
  }
  return last;
}
}  // namespace

std::string GnuplotTerminal(int width, int height) {
  // Probed once: cairo gives anti-aliased output, libgd's `png` is the fallback.
  static const bool cairo = [] {
    if (!GnuplotOnPath()) {
      throw std::runtime_error(
          "gnuplot not found on PATH: install it with apt-get install gnuplot-nox "
          "(scripts/install-deps does)");
    }
    const auto [code, out] = Capture("gnuplot -e " + ShellQuote("set terminal pngcairo"));
    return code == 0 && out.find("unknown") == std::string::npos;
  }();
  const std::string size = " size " + std::to_string(width) + "," + std::to_string(height);
  // noenhanced: labels such as nlopt:LN_BOBYQA must not turn '_' into a subscript.
  return cairo ? "set terminal pngcairo" + size + " noenhanced font 'sans,10'"
               : "set terminal png" + size + " noenhanced";
}

void RunGnuplot(const std::string& script_path) {
  const fs::path script(script_path);
  const std::string dir = script.parent_path().empty() ? "." : script.parent_path().string();
  // Scripts name their files relative to their own folder, so they can be re-run there.
  const auto [code, out] =
      Capture("cd " + ShellQuote(dir) + " && gnuplot " + ShellQuote(script.filename().string()));
  if (code != 0) {
    throw std::runtime_error("gnuplot failed on " + script_path + ": " + LastLine(out));
  }
}

std::string SeriesStyle(size_t i) {
  // Ten distinct colours (matplotlib's tab10), then the same colours dashed.
  static const char* kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                   "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  return std::string("lc rgb '") + kColours[i % 10] + "' dt " + std::to_string(i / 10 + 1);
}

std::string GnuplotString(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace walkopt
