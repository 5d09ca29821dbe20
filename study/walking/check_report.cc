#include "study/walking/check_report.h"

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
