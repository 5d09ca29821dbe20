#ifndef WALKOPT_STUDY_VIEWER_FRONT_VIEW_H_
#define WALKOPT_STUDY_VIEWER_FRONT_VIEW_H_

#include <cstdint>
#include <string>
#include <vector>

#include "study/viewer/view.h"

namespace walkopt {

// `study view RESULTS --front I,J,...`: one job per front member named by its evaluation index
// (each in the last generation of pareto.csv), labelled with its objectives, one run each under
// FrontRescoreSeed unless options.seed or options.runs say otherwise. Throws ConfigError for an
// index that is not in the front.
std::vector<ViewJob> FrontViewJobs(const std::string& results_dir,
                                   const std::vector<int64_t>& indices, const ViewOptions& options);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_VIEWER_FRONT_VIEW_H_
