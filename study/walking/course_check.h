#ifndef WALKOPT_STUDY_WALKING_COURSE_CHECK_H_
#define WALKOPT_STUDY_WALKING_COURSE_CHECK_H_

#include <nlohmann/json.hpp>
#include <string>

#include "problems/individual.h"
#include "study/walking/check_report.h"

namespace walkopt {

// `study check` of a course study: whether its best individual walks on a course (with the
// check's --set applied), then its runs: 3 under the study's replay seed and the fresh runs,
// each with the study's own time limit.
bool IsCourse(const Individual& best, const PaperCheckOptions& options);
CheckReport RunCourseCheck(const Individual& best, const std::string& results_dir,
                           const PaperCheckOptions& options);
std::string CourseCheckMarkdown(const CheckReport& report);
nlohmann::json CourseCheckJson(const CheckReport& report);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_WALKING_COURSE_CHECK_H_
