// rescore.md, rescore.json and the summary line of `study rescore`. A one-engine study's read as
// they always did; a cross-engine study's add every engine's stops, speed and score.
#include <cstdio>

#include "study/walking/rescore.h"

namespace walkopt {
namespace {

int CountStopped(const std::vector<RunRecord>& runs) {
  int n = 0;
  for (const auto& r : runs) n += r.fell ? 1 : 0;
  return n;
}

double MeanVx(const std::vector<RunRecord>& runs) {
  double s = 0;
  for (const auto& r : runs) s += r.vx;
  return runs.empty() ? 0 : s / static_cast<double>(runs.size());
}

std::string Num(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

std::string Stopped(const ReplayResult& r) {
  return std::to_string(CountStopped(r.runs)) + "/" + std::to_string(r.runs.size());
}

// A score is in the hundreds; an objective (a cost of transport, a weighted sum) near one.
int Digits(const RescoreReport& r) { return r.measure == "mean score" ? 1 : 3; }

bool AnyBackwards(const std::vector<ReplayResult>& replays) {
  for (const ReplayResult& r : replays) {
    if (MeanVx(r.runs) < 0) return true;
  }
  return false;
}

std::string OneEngineMarkdown(const RescoreReport& r) {
  const RescoreCandidate& chosen = r.candidates[r.chosen];
  const ReplayResult& validation = r.validation.front();
  const size_t n = chosen.selection.front().runs.size();
  const int digits = Digits(r);
  std::string md = "# Rescore: " + r.results_dir + "\n\n";
  md += "The study's " + std::to_string(r.candidates.size()) +
        " best distinct evaluations, each walked " + std::to_string(n) +
        " times under seeds the study never used (selection seed " +
        std::to_string(r.selection_seed) + "); the best " + r.measure +
        " there is chosen, then validated on other seeds.\n\n";
  md += "| rank | evaluation | study fitness | rescored " + r.measure + " | stopped | vx (m/s) |\n";
  md += "|---|---|---|---|---|---|\n";
  for (size_t i = 0; i < r.candidates.size(); ++i) {
    const RescoreCandidate& c = r.candidates[i];
    const ReplayResult& s = c.selection.front();
    md += "| " + std::to_string(i + 1) + (i == r.chosen ? " **chosen**" : "") + " | " +
          std::to_string(c.index) + " | " + Num(c.study_fitness, digits) + " | " +
          Num(s.fitness, digits) + " | " + Stopped(s) + " | " + Num(MeanVx(s.runs), 3) + " |\n";
  }
  md += "\n## Validation of evaluation " + std::to_string(chosen.index) + " (seed " +
        std::to_string(r.validation_seed) + ")\n\n```\n" + FormatRunTable(validation.runs) +
        "```\n\n" +
        (MeanVx(validation.runs) < 0 ? "**The chosen gait walks backwards.**\n\n" : "") +
        "Written: best_rescored.yaml (replay it with `study replay`).\n";
  return md;
}

std::string CrossEngineMarkdown(const RescoreReport& r) {
  const RescoreCandidate& chosen = r.candidates[r.chosen];
  const size_t n = chosen.selection.front().runs.size();
  const std::string label = EnginesCombineLabel(r.combine) + " " + CombinedMeasure(r);
  const int digits = Digits(r);
  std::string md = "# Rescore: " + r.results_dir + "\n\n";
  md += "The study's " + std::to_string(r.candidates.size()) +
        " best distinct evaluations, each walked " + std::to_string(n) + " times on each of " +
        JoinEngines(r.engines) + " under seeds the study never used (selection seed " +
        std::to_string(r.selection_seed) + ", the same on every engine); the best " + label +
        " there is chosen, then validated on other seeds on every engine.\n\n";
  md += "| rank | evaluation | study fitness | rescored " + label + " |";
  std::string rule = "|---|---|---|---|";
  for (const std::string& e : r.engines) {
    md += " " + e + " " + CombinedMeasure(r) + " | " + e + " stopped | " + e + " vx (m/s) |";
    rule += "---|---|---|";
  }
  md += "\n" + rule + "\n";
  for (size_t i = 0; i < r.candidates.size(); ++i) {
    const RescoreCandidate& c = r.candidates[i];
    md += "| " + std::to_string(i + 1) + (i == r.chosen ? " **chosen**" : "") + " | " +
          std::to_string(c.index) + " | " + Num(c.study_fitness, digits) + " | " +
          Num(c.score, digits) + " |";
    for (const ReplayResult& s : c.selection) {
      md +=
          " " + Num(s.fitness, digits) + " | " + Stopped(s) + " | " + Num(MeanVx(s.runs), 3) + " |";
    }
    md += "\n";
  }
  md += "\n## Validation of evaluation " + std::to_string(chosen.index) + " (seed " +
        std::to_string(r.validation_seed) + "): " + label + " " + Num(r.validation_score, digits) +
        "\n\n";
  for (const ReplayResult& v : r.validation) {
    md +=
        "### " + v.engine + "\n\n```\n" + FormatRunTable(v.runs) + "```\n\n" +
        (MeanVx(v.runs) < 0 ? "**The chosen gait walks backwards on " + v.engine + ".**\n\n" : "");
  }
  md +=
      "Written: best_rescored.yaml (replay it with `study replay`, which walks its env.engine;"
      " `study engines` walks it on each engine).\n";
  return md;
}

nlohmann::json CandidateJson(const RescoreCandidate& c, bool cross_engine) {
  const ReplayResult& s = c.selection.front();
  if (!cross_engine) {
    return {{"index", c.index},
            {"study_fitness", c.study_fitness},
            {"rescored_fitness", s.fitness},
            {"stopped", CountStopped(s.runs)},
            {"vx_mean", MeanVx(s.runs)}};
  }
  nlohmann::json engines = nlohmann::json::array();
  for (const ReplayResult& e : c.selection) {
    engines.push_back({{"engine", e.engine},
                       {"rescored_fitness", e.fitness},
                       {"stopped", CountStopped(e.runs)},
                       {"vx_mean", MeanVx(e.runs)}});
  }
  return {{"index", c.index},
          {"study_fitness", c.study_fitness},
          {"rescored_fitness", c.score},
          {"engines", engines}};
}

// One engine's validation in the summary line: score, stops and speed.
std::string EngineSummary(const ReplayResult& v) {
  return v.engine + " " + Num(v.fitness, 1) + ", " + Stopped(v) + " stopped, " +
         Num(MeanVx(v.runs), 3) + " m/s" + (MeanVx(v.runs) < 0 ? " (WALKS BACKWARDS)" : "");
}

}  // namespace

std::string EnginesCombineLabel(EnginesCombine combine) {
  return combine == EnginesCombine::kMean ? "engines' mean" : "worst-engine mean";
}

std::string CombinedMeasure(const RescoreReport& report) {
  return report.measure == "mean score" ? "score" : report.measure;
}

std::string JoinEngines(const std::vector<std::string>& engines) {
  std::string out;
  for (const std::string& e : engines) out += (out.empty() ? "" : ", ") + e;
  return out;
}

std::string RescoreMarkdown(const RescoreReport& r) {
  return r.engines.empty() ? OneEngineMarkdown(r) : CrossEngineMarkdown(r);
}

std::string RescoreSummaryLine(const RescoreReport& r) {
  const RescoreCandidate& first = r.candidates.front();
  const RescoreCandidate& chosen = r.candidates[r.chosen];
  const int digits = Digits(r);
  const std::string head = "rescore: study best (evaluation " + std::to_string(first.index) + ", " +
                           Num(first.study_fitness, digits) + ") scores " +
                           Num(first.score, digits);
  const std::string runs = std::to_string(first.selection.front().runs.size()) + " unseen runs";
  if (r.engines.empty()) {
    const ReplayResult& v = r.validation.front();
    return head + " on " + runs + "; chosen evaluation " + std::to_string(chosen.index) +
           " validates at " + Num(v.fitness, digits) + ", " + Stopped(v) + " stopped, " +
           Num(MeanVx(v.runs), 3) + " m/s" + (MeanVx(v.runs) < 0 ? " (WALKS BACKWARDS)" : "") +
           " -> best_rescored.yaml";
  }
  std::string per_engine;
  for (const ReplayResult& v : r.validation)
    per_engine += (per_engine.empty() ? "" : "; ") + EngineSummary(v);
  return head + " (" + EnginesCombineLabel(r.combine) + ") on " + runs + " per engine; chosen " +
         "evaluation " + std::to_string(chosen.index) + " validates at " +
         Num(r.validation_score, digits) + " (" + per_engine + ")" +
         (AnyBackwards(r.validation) ? " (WALKS BACKWARDS)" : "") + " -> best_rescored.yaml";
}

nlohmann::json RescoreJson(const RescoreReport& r) {
  const bool cross_engine = !r.engines.empty();
  nlohmann::json j;
  j["results_dir"] = r.results_dir;
  j["selection_seed"] = r.selection_seed;
  j["validation_seed"] = r.validation_seed;
  if (cross_engine) {
    j["engines"] = r.engines;
    j["engines_combine"] = r.combine == EnginesCombine::kMean ? "mean" : "worst";
  }
  j["chosen"] = r.candidates[r.chosen].index;
  j["candidates"] = nlohmann::json::array();
  for (const auto& c : r.candidates) j["candidates"].push_back(CandidateJson(c, cross_engine));
  if (!cross_engine) {
    j["validation"] = ReplayJson(r.validation.front());
    return j;
  }
  j["validation"] = {{"fitness", r.validation_score}, {"engines", nlohmann::json::array()}};
  for (const ReplayResult& v : r.validation) {
    nlohmann::json e = ReplayJson(v);
    e["engine"] = v.engine;  // named even for Simbody, which a one-engine replay leaves out
    j["validation"]["engines"].push_back(std::move(e));
  }
  return j;
}

}  // namespace walkopt
