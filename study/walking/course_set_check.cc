#include "study/walking/course_set_check.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "base/config_reader.h"
#include "env/terrain_course.h"
#include "study/run/results_writer.h"
#include "study/run/text_format.h"
#include "study/walking/check_report.h"
#include "study/walking/replay.h"

namespace walkopt {
namespace {

namespace fs = std::filesystem;

std::string Count(int n, int of) { return std::to_string(n) + "/" + std::to_string(of); }

// The smallest count that meets `fraction` of `of` runs (0.9 of 20: 18).
int Needed(double fraction, int of) {
  return static_cast<int>(std::ceil(fraction * static_cast<double>(of) - 1e-9));
}

CourseTargetRow Row(const CourseSetResult& r, const std::string& quantity,
                    const std::string& label) {
  CourseTargetRow row;
  row.engine = r.engine;
  row.robot = r.robot;
  row.quantity = quantity;
  row.label = label;
  return row;
}

// A counted target: `n` of `of` against `fraction` of them.
void Judge(CourseTargetRow& row, int n, int of, double fraction) {
  const int needed = Needed(fraction, of);
  row.measured = of > 0 ? static_cast<double>(n) / of : 0;
  row.target_text = ">= " + Count(needed, of);
  row.verdict = n >= needed ? "pass" : "fail";
}

// "24 down after up, 3 flat start": most first.
std::string FacesText(const std::map<std::string, int>& faces) {
  std::vector<std::pair<std::string, int>> sorted(faces.begin(), faces.end());
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  std::string out;
  for (const auto& [face, n] : sorted) {
    out += (out.empty() ? "" : ", ") + std::to_string(n) + " " + face;
  }
  return out.empty() ? "-" : out;
}

// "5-6 m: 20, 6-7 m: 3", along the course.
std::string MetresText(const std::map<int, int>& metres) {
  std::string out;
  for (const auto& [m, n] : metres) {
    out += (out.empty() ? "" : ", ") + std::to_string(m) + "-" + std::to_string(m + 1) +
           " m: " + std::to_string(n);
  }
  return out.empty() ? "-" : out;
}

std::string SpeedText(double v) { return FormatFixed(v, 2); }

std::vector<CourseTargetRow> PerCourseRows(const CourseSetResult& r,
                                           const CourseSetCheckOptions& o) {
  std::vector<CourseTargetRow> rows;
  for (size_t i = 0; i < r.courses.size(); ++i) {
    CourseSetResult one = r;
    one.courses = {r.courses[i]};
    one.runs = {r.runs[i]};
    const CourseSetTotals t = SummarizeCourseSet(one, o.min_speed);
    CourseTargetRow row = Row(r, "course", "course " + r.courses[i].course + ": runs completed");
    row.course = r.courses[i].course;
    row.measured_text = Count(t.completed, t.runs) + " (" + std::to_string(t.fast) +
                        " at >= " + SpeedText(o.min_speed) + " m/s)";
    Judge(row, t.completed, t.runs, o.min_completed);
    rows.push_back(row);
  }
  return rows;
}

// The engines that walk the set: env.engine alone when --set names it, else problem.engines
// (else env.engine).
std::vector<std::string> EnginesToWalk(const WalkingProblem& problem,
                                       const std::vector<std::string>& settings) {
  const bool set_engine = std::any_of(settings.begin(), settings.end(), [](const std::string& s) {
    return s.rfind("env.engine=", 0) == 0;
  });
  if (set_engine || problem.engines().empty()) return {problem.env_config().engine};
  return problem.engines();
}

// Why `engine` cannot walk the set's courses with the problem's env settings ("" if it can):
// the env's own rule for the combination, so the check follows what the engines support.
std::string CourseRefusal(const WalkingProblem& problem, const std::string& engine,
                          const TerrainSettings& course) {
  EnvConfig probe = problem.env_config();
  probe.engine = engine;
  probe.terrain = course;
  const SettingFailure f = CheckEnvCombination(probe);
  return f.failed() ? "engine " + engine + ": " + f.key + ": " + f.what : "";
}

Individual LoadChecked(const std::string& input, bool rescored) {
  if (!rescored) return LoadReplayIndividual(input);
  if (!fs::is_directory(input)) throw ConfigError(input + ": --rescored needs a results folder");
  const fs::path pick = fs::path(input) / "best_rescored.yaml";
  if (!fs::exists(pick)) {
    throw ConfigError(input + ": --rescored: no best_rescored.yaml (run `study rescore`)");
  }
  return LoadIndividual(pick.string());
}

}  // namespace

bool CourseSetCheckOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& what) {
    if (why) *why = what;
    return false;
  };
  if (CourseSet(set).empty()) {
    std::string names;
    for (const std::string& n : CourseSetNames()) names += (names.empty() ? "" : ", ") + n;
    return fail("--courses: unknown course set '" + set + "'; sets: " + names);
  }
  if (runs && *runs < 1) return fail("--runs: must be >= 1, got " + std::to_string(*runs));
  if (!(min_completed >= 0 && min_completed <= 1)) {
    return fail("--min-completed: must be a fraction in [0, 1], got " +
                FormatDouble(min_completed));
  }
  if (!(min_speed >= 0) || !std::isfinite(min_speed)) {
    return fail("--min-speed: must be >= 0 m/s, got " + FormatDouble(min_speed));
  }
  return true;
}

int DefaultCourseRuns(const std::string& set) { return set == "named" ? 20 : 1; }

std::vector<CourseTargetRow> CourseSetRows(const CourseSetResult& r,
                                           const CourseSetCheckOptions& o) {
  const CourseSetTotals t = SummarizeCourseSet(r, o.min_speed);
  std::vector<CourseTargetRow> rows;
  CourseTargetRow done = Row(r, "completed", "runs completed (the torso past the finish)");
  done.measured = t.runs > 0 ? static_cast<double>(t.completed) / t.runs : 0;
  done.measured_text = Count(t.completed, t.runs);
  rows.push_back(done);
  CourseTargetRow fast =
      Row(r, "completed_fast",
          "runs completed at >= " + SpeedText(o.min_speed) + " m/s along the course");
  fast.measured_text = Count(t.fast, t.runs);
  Judge(fast, t.fast, t.runs, o.min_completed);
  rows.push_back(fast);
  CourseTargetRow speed = Row(r, "speed_mean", "speed along the course, completed runs (m/s)");
  speed.measured = t.speed;
  speed.measured_text = t.completed > 0 ? FormatFixed(t.speed, 3) : "-";
  rows.push_back(speed);
  CourseTargetRow faces = Row(r, "ends_by_face", "unfinished runs by the face they ended on");
  faces.measured = t.runs - t.completed;
  faces.measured_text = FacesText(t.end_face);
  rows.push_back(faces);
  CourseTargetRow metres = Row(r, "ends_by_metre", "unfinished runs by where they ended");
  metres.measured = t.runs - t.completed;
  metres.measured_text = MetresText(t.end_metre);
  rows.push_back(metres);
  if (r.runs_per_course > 1) {
    for (CourseTargetRow& row : PerCourseRows(r, o)) rows.push_back(row);
  }
  return rows;
}

CourseSetCheckReport RunCourseSetCheck(const std::string& input,
                                       const CourseSetCheckOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw ConfigError(why);
  CourseSetCheckReport report;
  report.input = input;
  report.results_folder = fs::is_directory(input);
  const Individual best = LoadChecked(input, options.rescored);
  report.individual = best.name;
  report.set = options.set;
  report.options = options;
  report.seed = options.seed ? *options.seed : FreshSeed(DefaultReplaySeed(input));
  report.runs_per_course = options.runs.value_or(DefaultCourseRuns(options.set));
  ReplayOptions replay;
  replay.runs = report.runs_per_course;
  replay.seed = report.seed;
  replay.threads = options.threads;
  replay.settings = options.settings;
  const std::unique_ptr<WalkingProblem> problem = ReplayProblem(best, replay);
  const std::vector<std::string> engines = EnginesToWalk(*problem, options.settings);
  const TerrainSettings course = CourseSet(options.set).front();
  for (const std::string& engine : engines) {
    const std::string refusal = CourseRefusal(*problem, engine, course);
    if (!refusal.empty() && engines.size() == 1) throw ConfigError("--courses: " + refusal);
    if (!refusal.empty()) {
      CourseTargetRow row;
      row.engine = engine;
      row.robot = DescribeProfile(problem->env_config().profile);
      row.quantity = "not_run";
      row.label = "not run: " + refusal;
      row.measured_text = "-";
      row.verdict = "not run";
      report.rows.push_back(row);
      continue;
    }
    ReplayOptions on_engine = replay;
    if (engine != problem->env_config().engine)
      on_engine.settings.push_back("env.engine=" + engine);
    report.engines.push_back(ReplayCourseSet(best, options.set, on_engine));
    for (CourseTargetRow& row : CourseSetRows(report.engines.back(), options)) {
      report.targets += row.target_text.empty() ? 0 : 1;
      report.missed += row.verdict == "fail" ? 1 : 0;
      report.rows.push_back(row);
    }
  }
  return report;
}

std::string CourseSetCheckMarkdown(const CourseSetCheckReport& r) {
  const CourseSetCheckOptions& o = r.options;
  std::string md = "# Course set check: " + r.individual + " on " + r.set + "\n\n";
  md += (r.results_folder ? "Results folder: `" : "Individual: `") + r.input + "`; " +
        std::to_string(CourseSet(r.set).size()) + " courses, " + std::to_string(r.runs_per_course) +
        " run(s) each, run k of course i under seed " + "RunSeed(" + std::to_string(r.seed) +
        ", i * " + std::to_string(r.runs_per_course) +
        " + k). Targets: runs completed at >= " + SpeedText(o.min_speed) +
        " m/s along the course >= " + FormatDouble(o.min_completed) + " of the runs" +
        (r.runs_per_course > 1 ? "; each course's runs completed >= the same fraction" : "") +
        ".\n\n";
  if (!o.settings.empty()) {
    md += "Settings changed from the problem's (`--set`):";
    for (const std::string& s : o.settings) md += " `" + s + "`";
    md += ".\n\n";
  }
  md += "**Verdict: " +
        std::string(r.missed == 0 && r.targets > 0 ? "pass" : (r.targets == 0 ? "none" : "fail")) +
        "** (" + std::to_string(r.targets - r.missed) + " of " + std::to_string(r.targets) +
        " targets met).\n\n";
  md += "| engine | robot | quantity | measured | target | verdict |\n|---|---|---|---|---|---|\n";
  for (const CourseTargetRow& row : r.rows) {
    md += "| " + row.engine + " | " + row.robot + " | " + row.label + " | " + row.measured_text +
          " | " + (row.target_text.empty() ? "-" : row.target_text) + " | " +
          (row.verdict.empty() ? "-" : "**" + row.verdict + "**") + " |\n";
  }
  for (const CourseSetResult& e : r.engines) {
    md += "\n## Engine " + e.engine + "\n\n" + FormatCourseSetReport(e);
  }
  return md;
}

nlohmann::json CourseSetCheckJson(const CourseSetCheckReport& r) {
  const CourseSetCheckOptions& o = r.options;
  nlohmann::json rows = nlohmann::json::array();
  for (const CourseTargetRow& row : r.rows) {
    nlohmann::json j = {{"engine", row.engine},      {"robot", row.robot},
                        {"quantity", row.quantity},  {"label", row.label},
                        {"measured", row.measured},  {"measured_text", row.measured_text},
                        {"target", row.target_text}, {"verdict", row.verdict}};
    if (!row.course.empty()) j["course"] = row.course;
    rows.push_back(j);
  }
  nlohmann::json engines = nlohmann::json::array();
  for (const CourseSetResult& e : r.engines) engines.push_back(CourseSetJson(e));
  return {{"input", r.input},
          {"individual", r.individual},
          {"set", r.set},
          {"seed", r.seed},
          {"runs_per_course", r.runs_per_course},
          {"settings", o.settings},
          {"targets", {{"min_completed", o.min_completed}, {"min_speed", o.min_speed}}},
          {"passed", r.missed == 0 && r.targets > 0},
          {"targets_met", r.targets - r.missed},
          {"targets_total", r.targets},
          {"rows", rows},
          {"engines", engines}};
}

void WriteCourseSetCheckFiles(const CourseSetCheckReport& report) {
  if (!report.results_folder) return;
  const fs::path folder(report.input);
  // As a pair: a failed write leaves the previous two, not a new one beside an old one.
  WriteFilesAtomic(
      {{folder / ("courses_" + report.set + ".md"), CourseSetCheckMarkdown(report)},
       {folder / ("courses_" + report.set + ".json"), CourseSetCheckJson(report).dump(2) + "\n"}});
}

}  // namespace walkopt
