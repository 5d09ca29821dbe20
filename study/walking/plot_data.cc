#include "study/walking/plot_data.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "base/config_reader.h"
#include "study/run/csv_table.h"
#include "study/run/results_writer.h"

namespace walkopt::plot_internal {
namespace {

namespace fs = std::filesystem;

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
        entry.path().extension() != ".csv" || entry.path().parent_path() == out_dir) {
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
  std::sort(data.long_runs.begin(), data.long_runs.end(),
            [&](const Line& a, const Line& b) { return natural(a.label) < natural(b.label); });
}

// long_runs.csv, written by `study check` beside check.json.
void LoadLongRuns(const fs::path& dir, FigureData& data) {
  const fs::path file = dir / "long_runs.csv";
  if (!fs::is_regular_file(file)) return;
  data.has_long_runs_csv = true;
  const CsvTable t = ReadCsv(file.string());
  const int cr = RequireColumn(t, {"run"}), cd = RequireColumn(t, {"distance_m"});
  const int cf = t.Column("fell");
  for (size_t r = 0; r < t.rows.size(); ++r) {
    LongRun run;
    run.run = static_cast<int>(std::lround(t.Number(r, cr)));
    run.distance_m = t.Number(r, cd);
    if (cf >= 0) run.fell = t.Number(r, cf) != 0 ? 1 : 0;
    data.long_distances.push_back(run);
  }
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

}  // namespace

FigureData LoadFigureData(const PlotOptions& options, const fs::path& out) {
  const fs::path dir(options.results_dir);
  FigureData data;
  LoadBoxes(dir, data);
  LoadTrajectories(dir, out, data);
  LoadLongRuns(dir, data);
  data.joints = options.joints;
  std::string trace = options.trace;
  if (trace.empty() && fs::is_regular_file(dir / "trace.csv")) trace = (dir / "trace.csv").string();
  if (!trace.empty()) {
    data.traces.push_back(LoadTrace("--trace", trace, options.trace_label, data.joints, options));
  }
  if (!options.compare_trace.empty()) {
    if (trace.empty()) throw ConfigError("--compare-trace: needs --trace as well");
    data.traces.push_back(LoadTrace("--compare-trace", options.compare_trace, options.compare_label,
                                    data.joints, options));
  }
  return data;
}

}  // namespace walkopt::plot_internal
