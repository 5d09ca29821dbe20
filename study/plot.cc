#include "study/plot.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <cmath>
#include <map>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "env/config_reader.h"
#include "study/results_writer.h"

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

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  return fields;
}

}  // namespace

int CsvTable::Column(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  return -1;
}

int CsvTable::FirstColumn(const std::vector<std::string>& names) const {
  for (const std::string& name : names) {
    if (const int c = Column(name); c >= 0) return c;
  }
  return -1;
}

double CsvTable::Number(size_t row, int column) const {
  const std::string& s = rows[row][static_cast<size_t>(column)];
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size()) {
    throw ConfigError(file + ": line " + std::to_string(row + 2) + ": column '" +
                      header[static_cast<size_t>(column)] + "': expected a number, got '" + s +
                      "'");
  }
  return v;
}

CsvTable ReadCsv(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw ConfigError(file + ": cannot open file");
  CsvTable table;
  table.file = file;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::vector<std::string> fields = SplitCsvLine(line);
    if (table.header.empty()) {
      table.header = std::move(fields);
      continue;
    }
    if (fields.size() != table.header.size()) {
      throw ConfigError(file + ": line " + std::to_string(line_number) + ": expected " +
                        std::to_string(table.header.size()) + " fields, got " +
                        std::to_string(fields.size()));
    }
    table.rows.push_back(std::move(fields));
  }
  if (table.header.empty()) throw ConfigError(file + ": empty file, expected a CSV header");
  return table;
}

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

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
  const auto [code, out] = Capture("cd " + ShellQuote(dir) + " && gnuplot " +
                                   ShellQuote(script.filename().string()));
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

std::string PlotEcdf(const std::vector<EcdfSeries>& series, int64_t max_evaluations,
                     const std::string& title, const std::string& dir, const std::string& stem) {
  const std::string terminal = GnuplotTerminal(900, 560);
  std::ostringstream data;
  for (const EcdfSeries& s : series) {
    // Each line starts at 0 and is carried flat to the budget after its last success.
    data << "# " << s.label << "\n1 0\n";
    double last = 0;
    for (const EcdfPoint& p : s.points) {
      data << p.evaluations << " " << FormatDouble(p.fraction) << "\n";
      last = p.fraction;
    }
    data << std::max<int64_t>(max_evaluations, 2) << " " << FormatDouble(last) << "\n\n\n";
  }
  WriteFileAtomic(dir + "/" + stem + ".dat", data.str());

  std::ostringstream gp;
  gp << terminal << "\nset output " << GnuplotString(stem + ".png") << "\n"
     << "set title " << GnuplotString(title) << "\n"
     << "set logscale x\nset xrange [1:" << std::max<int64_t>(max_evaluations, 2) << "]\n"
     << "set yrange [-0.02:1.02]\nset grid\nset key outside right top\n"
     << "set xlabel 'evaluations'\nset ylabel 'fraction of runs that reached the target'\n"
     << "plot";
  for (size_t i = 0; i < series.size(); ++i) {
    gp << (i ? ", \\\n     " : " ") << GnuplotString(stem + ".dat") << " index " << i
       << " using 1:2 with steps lw 2 " << SeriesStyle(i)
       << " title " << GnuplotString(series[i].label);
  }
  if (series.empty()) gp << " 0 notitle";
  gp << "\n";
  const std::string script = dir + "/" + stem + ".gp";
  WriteFileAtomic(script, gp.str());
  RunGnuplot(script);
  return dir + "/" + stem + ".png";
}

// --- study plot ------------------------------------------------------------------------------
namespace {

using Points = std::vector<std::pair<double, double>>;

struct Line {
  std::string label;
  double key = 0;  // generation, for the colour scale
  Points xy;
};

struct Trace {
  std::string file;
  std::string label;
  std::vector<std::vector<double>> rows;  // time, then the selected joints
};

struct FigureData {
  std::vector<std::pair<double, BoxStats>> boxes;  // Figure 11, by generation
  std::string boxes_source;
  std::string score_label = "fitness";
  std::vector<Line> generations;  // Figure 12
  std::vector<Line> long_runs;    // Figure 13
  std::vector<std::string> joints;
  std::vector<Trace> traces;  // Figure 14
};

int RequireColumn(const CsvTable& t, const std::vector<std::string>& names) {
  const int c = t.FirstColumn(names);
  if (c < 0) throw ConfigError(t.file + ": no '" + names.front() + "' column");
  return c;
}

Points ReadXy(const fs::path& file) {
  const CsvTable t = ReadCsv(file.string());
  const int cx = RequireColumn(t, {"x"}), cy = RequireColumn(t, {"y"});
  Points xy;
  for (size_t r = 0; r < t.rows.size(); ++r) xy.emplace_back(t.Number(r, cx), t.Number(r, cy));
  return xy;
}

void LoadBoxes(const fs::path& dir, FigureData& data) {
  if (fs::exists(dir / "evaluations.csv")) {
    const CsvTable t = ReadCsv((dir / "evaluations.csv").string());
    const int cg = RequireColumn(t, {"generation"}), cf = RequireColumn(t, {"fitness", "score"});
    std::map<double, std::vector<double>> by_generation;
    for (size_t r = 0; r < t.rows.size(); ++r) {
      by_generation[t.Number(r, cg)].push_back(t.Number(r, cf));
    }
    for (auto& [g, values] : by_generation) data.boxes.emplace_back(g, ComputeBoxStats(values));
    data.boxes_source = "evaluations.csv";
  } else if (fs::exists(dir / "generations.csv")) {
    // Only the quartiles are stored there: whiskers span min..max, no outliers.
    const CsvTable t = ReadCsv((dir / "generations.csv").string());
    const int cg = RequireColumn(t, {"generation"}), c1 = RequireColumn(t, {"q1"}),
              cm = RequireColumn(t, {"median"}), c3 = RequireColumn(t, {"q3"}),
              clo = RequireColumn(t, {"min"}), chi = RequireColumn(t, {"max"});
    for (size_t r = 0; r < t.rows.size(); ++r) {
      BoxStats b;
      b.quartiles = {t.Number(r, c1), t.Number(r, cm), t.Number(r, c3)};
      b.whisker_low = t.Number(r, clo);
      b.whisker_high = t.Number(r, chi);
      data.boxes.emplace_back(t.Number(r, cg), b);
    }
    data.boxes_source = "generations.csv";
  }
  if (fs::exists(dir / "summary.json")) {
    std::ifstream in(dir / "summary.json");
    const nlohmann::json summary = nlohmann::json::parse(in, nullptr, false);
    if (summary.is_object() && summary.value("problem", "") == "walking") {
      data.score_label = "score (paper eq. 5)";
    }
  }
}

void LoadTrajectories(const fs::path& dir, const fs::path& out_dir, FigureData& data) {
  if (fs::is_directory(dir / "trajectories")) {
    for (const auto& entry : fs::directory_iterator(dir / "trajectories")) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("gen_", 0) != 0 || entry.path().extension() != ".csv") continue;
      const std::string number = entry.path().stem().string().substr(4);
      char* end = nullptr;
      const double g = std::strtod(number.c_str(), &end);
      if (number.empty() || *end != '\0') continue;
      data.generations.push_back({"generation " + number, g, ReadXy(entry.path())});
    }
    std::sort(data.generations.begin(), data.generations.end(),
              [](const Line& a, const Line& b) { return a.key < b.key; });
  }
  // Long runs may sit anywhere in the folder (check/replay choose where); not in our output.
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file() || name.rfind("long_run_", 0) != 0 ||
        entry.path().extension() != ".csv" ||
        entry.path().parent_path() == out_dir) {
      continue;
    }
    data.long_runs.push_back({entry.path().stem().string(), 0, ReadXy(entry.path())});
  }
  // Natural order: long_run_2 before long_run_10.
  auto natural = [](const std::string& s) {
    const size_t digits = s.find_last_not_of("0123456789") + 1;
    return std::make_pair(s.substr(0, digits),
                          digits < s.size() ? std::stoull(s.substr(digits)) : 0ull);
  };
  std::sort(data.long_runs.begin(), data.long_runs.end(), [&](const Line& a, const Line& b) {
    return natural(a.label) < natural(b.label);
  });
}

Trace LoadTrace(const std::string& flag, const std::string& file, const std::string& label,
                std::vector<std::string>& joints, const PlotOptions& options) {
  if (!fs::is_regular_file(file)) throw ConfigError(flag + ": " + file + ": no such file");
  const CsvTable t = ReadCsv(file);
  const int ct = t.FirstColumn({"time", "t"});
  if (ct < 0) throw ConfigError(flag + ": " + file + ": no 'time' column");
  if (joints.empty()) {  // the paper's four joints when present, else every joint (up to 8)
    for (const char* j : {"LHipPitch", "LKneePitch", "LShoulderPitch", "LHipRoll"}) {
      if (t.Column(j) >= 0) joints.push_back(j);
    }
    for (size_t c = 0; joints.empty() && c < t.header.size(); ++c) {
      if (static_cast<int>(c) != ct && t.header.size() <= 9) joints.push_back(t.header[c]);
    }
  }
  if (joints.empty()) throw ConfigError(flag + ": " + file + ": no joint columns to plot");
  std::vector<int> columns = {ct};
  for (const std::string& j : joints) {
    if (t.Column(j) < 0) throw ConfigError(flag + ": " + file + ": no column '" + j + "'");
    columns.push_back(t.Column(j));
  }
  Trace trace{file, label, {}};
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const double time = t.Number(r, ct);
    if (time < options.t_from || time > options.t_to) continue;
    std::vector<double> row;
    for (int c : columns) row.push_back(t.Number(r, c));
    trace.rows.push_back(std::move(row));
  }
  if (trace.rows.empty()) {
    throw ConfigError(flag + ": " + file + ": no samples between " + FormatDouble(options.t_from) +
                      " and " + FormatDouble(options.t_to) + " s");
  }
  return trace;
}

// Blocks separated by two blank lines, for gnuplot's `index`.
std::string LinesData(const std::vector<Line>& lines) {
  std::ostringstream out;
  for (const Line& line : lines) {
    out << "# " << line.label << "\n";
    for (const auto& [x, y] : line.xy) out << FormatDouble(x) << " " << FormatDouble(y) << "\n";
    out << "\n\n";
  }
  return out.str();
}

std::string Header(const std::string& png, const std::string& title, int w, int h) {
  return GnuplotTerminal(w, h) + "\nset output " + GnuplotString(png) + "\nset title " +
         GnuplotString(title) + "\nset grid\n";
}

std::string Render(const fs::path& out, const std::string& stem, const std::string& script) {
  WriteFileAtomic(out / (stem + ".gp"), script);
  RunGnuplot((out / (stem + ".gp")).string());
  return (out / (stem + ".png")).string();
}

std::string PlotBoxes(const fs::path& out, const FigureData& d) {
  std::ostringstream box, outliers;
  for (const auto& [g, b] : d.boxes) {
    box << FormatDouble(g) << " " << FormatDouble(b.quartiles.q1) << " "
        << FormatDouble(b.whisker_low) << " " << FormatDouble(b.whisker_high) << " "
        << FormatDouble(b.quartiles.q3) << " " << FormatDouble(b.quartiles.median) << "\n";
    for (double v : b.outliers) outliers << FormatDouble(g) << " " << FormatDouble(v) << "\n";
  }
  WriteFileAtomic(out / "fig11_scores.dat", box.str());
  WriteFileAtomic(out / "fig11_outliers.dat", outliers.str());
  std::ostringstream gp;
  gp << Header("fig11_scores.png", "Score distribution per generation (" + d.boxes_source + ")",
               900, 560)
     << "set xlabel 'generation'\nset ylabel " << GnuplotString(d.score_label) << "\n"
     << "set boxwidth 0.6 absolute\nset style fill solid 0.35 border -1\nset key top left\n"
     << "set xrange [" << d.boxes.front().first - 1 << ":" << d.boxes.back().first + 1 << "]\n"
     << (d.boxes.size() <= 30 ? "set xtics 1\n" : "")
     << "plot 'fig11_scores.dat' using 1:2:3:4:5 with candlesticks whiskerbars 0.5 "
        "lc rgb '#3060b0' title 'quartiles, whiskers', \\\n"
        "     '' using 1:6:6:6:6 with candlesticks lc rgb 'black' lw 2 title 'median'";
  if (!outliers.str().empty()) {
    gp << ", \\\n     'fig11_outliers.dat' using 1:2 with points pt 6 ps 0.6 "
          "lc rgb '#3060b0' title 'outliers'";
  }
  gp << "\n";
  return Render(out, "fig11_scores", gp.str());
}

std::string PlotLines(const fs::path& out, const std::string& stem, const std::string& title,
                      const std::vector<Line>& lines, bool by_generation) {
  WriteFileAtomic(out / (stem + ".dat"), LinesData(lines));
  std::ostringstream gp;
  gp << Header(stem + ".png", title, 900, 600)
     << "set xlabel 'x (m)'\nset ylabel 'y (m)'\nset key outside right top\n";
  if (by_generation) {  // light to dark blue as generations pass
    const double lo = lines.front().key, hi = lines.back().key;
    gp << "set palette defined (0 '#9ecae1', 1 '#08306b')\nset cblabel 'generation'\n"
       << "set cbrange [" << (lo < hi ? lo : lo - 1) << ":" << (lo < hi ? hi : hi + 1) << "]\n";
    if (hi - lo <= 20) gp << "set cbtics 1\n";  // whole generations only
  }
  std::ostringstream ends;  // where each run stopped (a fall, or the distance limit)
  for (const Line& line : lines) {
    if (!line.xy.empty()) {
      ends << FormatDouble(line.xy.back().first) << " " << FormatDouble(line.xy.back().second);
    }
    ends << "\n\n\n";
  }
  if (!by_generation) WriteFileAtomic(out / (stem + "_ends.dat"), ends.str());
  gp << "plot";
  for (size_t i = 0; i < lines.size(); ++i) {
    gp << (i ? ", \\\n     " : " ") << GnuplotString(stem + ".dat") << " index " << i
       << " using 1:2 with lines lw 2 ";
    if (by_generation) {
      gp << "lc palette cb " << FormatDouble(lines[i].key) << " notitle";
    } else {
      gp << SeriesStyle(i) << " title "
         << GnuplotString(lines[i].label) << ", \\\n     "
         << GnuplotString(stem + "_ends.dat") << " index " << i << " using 1:2 with points pt 7 "
         << "ps 1 " << SeriesStyle(i) << " notitle";
    }
  }
  gp << "\n";
  return Render(out, stem, gp.str());
}

std::string PlotJoints(const fs::path& out, const FigureData& d) {
  std::ostringstream data;
  for (const Trace& t : d.traces) {
    data << "# " << t.label << ": " << t.file << "\n";
    for (const auto& row : t.rows) {
      for (size_t c = 0; c < row.size(); ++c) data << (c ? " " : "") << FormatDouble(row[c]);
      data << "\n";
    }
    data << "\n\n";
  }
  WriteFileAtomic(out / "fig14_joints.dat", data.str());
  const size_t n = d.joints.size();
  const size_t cols = n > 1 ? 2 : 1, rows = (n + cols - 1) / cols;
  std::ostringstream gp;
  gp << GnuplotTerminal(1000, static_cast<int>(280 * rows + 60))
     << "\nset output 'fig14_joints.png'\nset grid\n"
     << "set multiplot layout " << rows << "," << cols
     << " title 'Joint commands of the best individual'\n"
     << "set xlabel 't (s)'\nset ylabel 'angle (rad)'\nset key top right opaque\n";
  for (size_t j = 0; j < n; ++j) {
    gp << "set title " << GnuplotString(d.joints[j]) << "\nplot";
    for (size_t i = 0; i < d.traces.size(); ++i) {
      gp << (i ? "," : "") << " 'fig14_joints.dat' index " << i << " using 1:" << j + 2
         << " with lines lw 2 lc " << i + 1 << " title " << GnuplotString(d.traces[i].label);
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
  return Render(out, "fig14_joints", gp.str());
}

}  // namespace

std::vector<std::string> PlotStudyResults(const PlotOptions& options) {
  const fs::path dir(options.results_dir);
  if (!fs::is_directory(dir)) throw ConfigError(options.results_dir + ": no such directory");
  const fs::path out = options.out_dir.empty() ? dir / "plots" : fs::path(options.out_dir);
  if (!(options.t_to > options.t_from)) {
    throw ConfigError("--t-to: must be greater than --t-from (" + FormatDouble(options.t_from) +
                      ")");
  }
  // Read everything first, so bad input leaves nothing half-written.
  FigureData data;
  LoadBoxes(dir, data);
  LoadTrajectories(dir, fs::absolute(out).lexically_normal(), data);
  data.joints = options.joints;
  std::string trace = options.trace;
  if (trace.empty() && fs::is_regular_file(dir / "trace.csv")) trace = (dir / "trace.csv").string();
  if (!trace.empty()) {
    data.traces.push_back(LoadTrace("--trace", trace, options.trace_label, data.joints, options));
  }
  if (!options.compare_trace.empty()) {
    if (trace.empty()) throw ConfigError("--compare-trace: needs --trace as well");
    data.traces.push_back(LoadTrace("--compare-trace", options.compare_trace,
                                    options.compare_label, data.joints, options));
  }
  if (data.boxes.empty() && data.generations.empty() && data.long_runs.empty() &&
      data.traces.empty()) {
    throw ConfigError(options.results_dir +
                      ": nothing to plot (no evaluations.csv, generations.csv, "
                      "trajectories/gen_*.csv, long_run_*.csv or --trace)");
  }
  GnuplotTerminal(100, 100);  // fails here, before any output, when gnuplot is missing
  fs::create_directories(out);
  std::vector<std::string> written;
  if (!data.boxes.empty()) written.push_back(PlotBoxes(out, data));
  if (!data.generations.empty()) {
    written.push_back(PlotLines(out, "fig12_trajectories",
                                "Torso trajectory of each generation's best", data.generations,
                                true));
  }
  if (!data.long_runs.empty()) {
    written.push_back(PlotLines(out, "fig13_long_runs", "Long runs of the best individual",
                                data.long_runs, false));
  }
  if (!data.traces.empty()) written.push_back(PlotJoints(out, data));
  return written;
}

}  // namespace walkopt
