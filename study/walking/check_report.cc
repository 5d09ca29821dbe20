#include "study/walking/check_report.h"

#include <cstdio>

#include "optimizers/rng.h"

namespace walkopt {

uint64_t FreshSeed(uint64_t study_seed) { return DeriveSeed(study_seed, 0x66726573680aULL); }

void RunFreshTest(const Individual& best, const ReplayOptions& main, int runs,
                  CheckReport& report) {
  if (runs <= 0) return;
  ReplayOptions fresh = main;
  fresh.runs = runs;
  fresh.seed = FreshSeed(main.seed);
  report.fresh = Replay(best, fresh);
  report.fresh_seed = fresh.seed;
  report.has_fresh = true;
  const std::vector<std::string> engines = ReplayProblem(best, fresh)->engines();
  for (const std::string& engine : engines) {
    if (engine == report.fresh.engine) {
      report.fresh_engines.push_back(report.fresh);
      continue;
    }
    ReplayOptions on_engine = fresh;
    on_engine.settings.push_back("env.engine=" + engine);
    report.fresh_engines.push_back(Replay(best, on_engine));
  }
}

std::string FreshEnginesMarkdown(const CheckReport& r) {
  if (r.fresh_engines.empty()) return "";
  std::string md = "\n## Fresh seeds on every engine of the problem (seed " +
                   std::to_string(r.fresh_seed) + ")\n\n";
  md += "| engine | stopped | vx (m/s) | mean score |\n|---|---|---|---|\n";
  for (const ReplayResult& e : r.fresh_engines) {
    int stopped = 0;
    double vx = 0;
    for (const RunRecord& run : e.runs) stopped += run.fell ? 1 : 0, vx += run.vx;
    char cells[96];
    std::snprintf(cells, sizeof(cells), "%.3f | %.1f", e.runs.empty() ? 0 : vx / e.runs.size(),
                  e.fitness);
    md += "| " + e.engine + " | " + std::to_string(stopped) + "/" + std::to_string(e.runs.size()) +
          " | " + cells + " |\n";
  }
  return md;
}

nlohmann::json FreshEnginesJson(const CheckReport& r) {
  nlohmann::json out = nlohmann::json::array();
  for (const ReplayResult& e : r.fresh_engines) {
    nlohmann::json j = ReplayJson(e);
    j["engine"] = e.engine;  // named even for Simbody, which a one-engine replay leaves out
    out.push_back(std::move(j));
  }
  return out;
}

std::string ViewAndSettingsMarkdown(const CheckReport& r) {
  std::string md;
  if (!r.view_page.empty()) {
    md += "Watch it walk: [" + r.view_page + "](" + r.view_page +
          ") (a 3-D replay of one run, `study view`).\n\n";
  }
  if (!r.settings.empty()) {
    md += "Settings changed from the study's (`--set`):";
    for (const auto& setting : r.settings) md += " `" + setting + "`";
    md += ".\n\n";
  }
  return md;
}

}  // namespace walkopt
