#include "study/viewer/best_view.h"

#include <filesystem>

#include "study/run/results_writer.h"
#include "study/viewer/view.h"

namespace walkopt {

std::string WriteBestView(const std::string& results_dir, const std::string& individual,
                          int threads) {
  ViewOptions options;
  options.best_only = true;
  options.runs = 1;  // one 15 s walk keeps the page to a few MB
  options.threads = threads;
  const std::vector<ViewEpisode> episodes = RecordEpisodes(ViewJobs(individual, options), options);
  const std::filesystem::path page = std::filesystem::path(results_dir) / kBestViewFile;
  const std::string title = std::filesystem::path(individual).filename().string();
  WriteFileAtomic(page, ViewPage(ViewJson(episodes), title));
  return page.string();
}

}  // namespace walkopt
