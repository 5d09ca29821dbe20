#include "study/viewer/front_view.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "base/config_reader.h"
#include "study/walking/front_rescore.h"
#include "study/walking/replay.h"

namespace walkopt {
namespace {

std::string Fixed3(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

}  // namespace

std::vector<ViewJob> FrontViewJobs(const std::string& results_dir,
                                   const std::vector<int64_t>& indices,
                                   const ViewOptions& options) {
  const std::filesystem::path dir(results_dir);
  const Individual best = LoadReplayIndividual(results_dir);
  const std::unique_ptr<WalkingProblem> problem = ReplayProblem(best, {});
  const std::vector<std::string> objectives = problem->ObjectiveNames();
  const std::vector<FrontRow> front = LastFront((dir / "pareto.csv").string(), objectives);
  std::vector<ViewJob> jobs;
  for (const int64_t index : indices) {
    auto it = std::find_if(front.begin(), front.end(),
                           [&](const FrontRow& r) { return r.index == index; });
    if (it == front.end()) {
      std::string members;
      for (const FrontRow& r : front)
        members += (members.empty() ? "" : ", ") + std::to_string(r.index);
      throw ConfigError("--front: evaluation " + std::to_string(index) + " is not in " +
                        (dir / "pareto.csv").string() + "'s last front (" + members + ")");
    }
    ViewJob job;
    job.individual = best;
    for (const auto& [name, value] : it->genes) job.individual.genes[name] = value;
    job.individual.name = best.name + "_eval" + std::to_string(index);
    job.label = "evaluation " + std::to_string(index);
    for (size_t i = 0; i < objectives.size(); ++i) {
      job.label += (i ? ", " : " (") + objectives[i] + " " + Fixed3(it->objectives[i]);
    }
    job.label += ")";
    job.seed = options.seed ? *options.seed : FrontRescoreSeed(StudySeedOf(results_dir));
    job.runs = options.runs ? *options.runs : 1;
    jobs.push_back(std::move(job));
  }
  return jobs;
}

}  // namespace walkopt
