#ifndef WALKOPT_STUDY_VIEWER_BEST_VIEW_H_
#define WALKOPT_STUDY_VIEWER_BEST_VIEW_H_

#include <string>

namespace walkopt {

// The file `study check` and `study plot` write beside their results: the 3-D replay page
// (`study view`) of the individual they report on.
inline constexpr const char* kBestViewFile = "view_best.html";

// Walks `individual` (a results folder stands for its best.yaml; a file for itself) once,
// under the seed a study's best was evaluated with, and writes its page as
// <results_dir>/view_best.html. Returns the page's path. Throws ConfigError for an input that
// is not a walking individual.
std::string WriteBestView(const std::string& results_dir, const std::string& individual,
                          int threads);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_VIEWER_BEST_VIEW_H_
