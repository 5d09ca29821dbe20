// study view: the 3-D replay page of an individual, a results folder or a recording.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "base/config_reader.h"
#include "study/cli/commands.h"
#include "study/run/results_writer.h"
#include "study/viewer/front_view.h"
#include "study/viewer/view.h"

namespace walkopt {
namespace {

namespace fs = std::filesystem;

struct ViewFlags {
  std::string input;
  std::vector<std::string> compare;
  std::vector<int64_t> front;  // evaluation indices of a multi-objective study's front
  std::string out, data, title;
  ViewOptions options;
};

bool IsRecording(const std::string& input) {
  return fs::path(input).extension() == ".json" && !fs::is_directory(input);
}

// A results folder's page goes into it; the others into results/views/, beside the studies'
// own outputs.
std::string DefaultOut(const ViewFlags& f) {
  if (!f.front.empty()) return (fs::path(f.input) / "front_view.html").string();
  if (f.compare.empty() && fs::is_directory(f.input)) {
    return (fs::path(f.input) / "view.html").string();
  }
  auto name = [](const std::string& input) {
    return fs::path(input).filename().replace_extension().string();
  };
  const std::string file =
      f.compare.empty() ? name(f.input) : name(f.compare[0]) + "_vs_" + name(f.compare[1]);
  return (fs::path("results") / "views" / (file + ".html")).string();
}

std::vector<ViewEpisode> Episodes(const ViewFlags& f) {
  if (!f.compare.empty()) {
    if (!f.input.empty()) {
      throw ConfigError("view: give RESULTS_OR_INDIVIDUAL or --compare A B, not both");
    }
    ViewOptions options = f.options;
    options.best_only = true;  // a results folder stands for its best individual here
    if (!options.runs) options.runs = 1;
    std::vector<ViewJob> jobs;
    for (const std::string& input : f.compare) {
      for (ViewJob& job : ViewJobs(input, options)) jobs.push_back(std::move(job));
    }
    return RecordEpisodes(jobs, options);
  }
  if (f.input.empty()) throw ConfigError("view: give RESULTS_OR_INDIVIDUAL or --compare A B");
  if (!f.front.empty()) {
    if (!fs::is_directory(f.input)) throw ConfigError("--front: needs a results folder");
    return RecordEpisodes(FrontViewJobs(f.input, f.front, f.options), f.options);
  }
  if (IsRecording(f.input)) {
    if (f.options.runs || f.options.seed || !f.options.settings.empty()) {
      throw ConfigError(f.input + ": a recording is shown as recorded (no --runs, --seed, --set)");
    }
    return LoadViewJson(f.input);
  }
  return RecordEpisodes(ViewJobs(f.input, f.options), f.options);
}

}  // namespace

void RegisterViewCommand(CLI::App& app, int& exit_code) {
  auto f = std::make_shared<ViewFlags>();
  CLI::App* view = app.add_subcommand(
      "view", "Write a self-contained HTML page replaying episodes in 3-D (three.js, offline)");
  view->add_option("input", f->input,
                   "Individual YAML file, results folder (each generation's best) or a "
                   "recording written by --data");
  view->add_option("--compare", f->compare,
                   "Two individuals (or results folders' best) to show "
                   "side by side")
      ->expected(2);
  view->add_option("--front", f->front,
                   "Evaluation indices of members of a multi-objective study's last front "
                   "(pareto.csv), shown side by side (comma-separated)")
      ->delimiter(',');
  view->add_option("--runs", f->options.runs,
                   "Episodes per individual (default: an individual's runs; 1 per generation "
                   "and with --compare)");
  view->add_option("--seed", f->options.seed,
                   "Seed; run r uses RunSeed(seed, r) (default: as `study replay`; each "
                   "generation's evaluation seed)");
  view->add_option("--set", f->options.settings,
                   "KEY=VALUE inside the individual's problem, as `study replay --set` "
                   "(repeatable)")
      ->allow_extra_args(false);
  view->add_flag("--best", f->options.best_only,
                 "A results folder's best.yaml instead of each generation's best");
  view->add_option("--threads", f->options.threads, "Episodes in parallel (0 = all cores)");
  view->add_option("--out", f->out,
                   "Page to write (default: FOLDER/view.html, else results/views/NAME.html or "
                   "A_vs_B.html; with --front FOLDER/front_view.html)");
  view->add_option("--data", f->data, "Also write the recording as JSON (input of a later view)");
  view->add_option("--title", f->title, "Page title (default: the input)");
  view->callback([f, &exit_code] {
    const auto start = std::chrono::steady_clock::now();
    const std::vector<ViewEpisode> episodes = Episodes(*f);
    const nlohmann::json data = ViewJson(episodes);
    std::string title = f->title;
    if (title.empty()) {
      title = "walkopt view: " +
              (f->compare.empty() ? f->input : f->compare[0] + " vs " + f->compare[1]);
    }
    const std::string page = ViewPage(data, title);
    const std::string out = f->out.empty() ? DefaultOut(*f) : f->out;
    if (f->out.empty()) fs::create_directories(fs::path(out).parent_path());
    WriteFileAtomic(out, page);
    if (!f->data.empty()) WriteFileAtomic(f->data, data.dump() + "\n");
    size_t frames = 0;
    for (const ViewEpisode& e : episodes) frames += e.frames.size();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    char line[160];
    std::snprintf(line, sizeof(line), "%zu episode(s), %zu frames, %.2f MB, %.1f s",
                  episodes.size(), frames, static_cast<double>(page.size()) / 1e6, seconds);
    std::cout << out << ": " << line << "\n";
    exit_code = 0;
  });
}

}  // namespace walkopt
