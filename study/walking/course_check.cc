#include "study/walking/course_check.h"

#include "study/run/text_format.h"
#include "study/walking/course_runs.h"
#include "study/walking/replay.h"

namespace walkopt {

bool IsCourse(const Individual& best, const PaperCheckOptions& options) {
  ReplayOptions replay;
  replay.settings = options.settings;
  return ReplayProblem(best, replay)->env_config().terrain.type == "course";
}

CheckReport RunCourseCheck(const Individual& best, const std::string& results_dir,
                           const PaperCheckOptions& options) {
  CheckReport report;
  report.course = true;
  report.results_dir = results_dir;
  report.individual = best.name;
  report.settings = options.settings;
  ReplayOptions main;
  main.runs = 3;
  main.threads = options.threads;
  main.seed = DefaultReplaySeed(results_dir);
  main.settings = options.settings;
  report.main = Replay(best, main);
  report.terrain = report.main.terrain;
  RunFreshTest(best, main, options.fresh_runs, report);
  return report;
}

std::string CourseCheckMarkdown(const CheckReport& r) {
  std::string md = "# Course check: " + r.individual + "\n\n";
  md += "Results folder: `" + r.results_dir + "`; robot: " + r.main.robot + "; time limit " +
        FormatFixed(r.main.time_limit, 1) +
        " s. A run completes when the torso passes the finish.\n\n";
  md += ViewAndSettingsMarkdown(r);
  md += "## 3 runs (the study's replay seed)\n\n```\n" +
        FormatCourseTable(r.main.runs, r.main.terrain_settings) + "```\n";
  if (r.has_fresh) {
    md += "\n## Fresh seeds: " + std::to_string(r.fresh.runs.size()) +
          " runs under noise the study never used (seed " + std::to_string(r.fresh_seed) +
          ")\n\n```\n" + FormatCourseTable(r.fresh.runs, r.fresh.terrain_settings) + "```\n" +
          FreshEnginesMarkdown(r);
  }
  return md;
}

nlohmann::json CourseCheckJson(const CheckReport& r) {
  nlohmann::json j;
  j["results_dir"] = r.results_dir;
  j["individual"] = r.individual;
  j["robot"] = r.main.robot;
  j["terrain"] = r.terrain;
  j["settings"] = r.settings;
  j["main"] = ReplayJson(r.main);
  if (r.has_fresh) j["fresh"] = ReplayJson(r.fresh);
  if (!r.fresh_engines.empty()) j["fresh_engines"] = FreshEnginesJson(r);
  if (!r.view_page.empty()) j["view"] = r.view_page;
  return j;
}

}  // namespace walkopt
