#ifndef WALKOPT_STUDY_WALKING_COURSE_SET_CHECK_H_
#define WALKOPT_STUDY_WALKING_COURSE_SET_CHECK_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "study/walking/course_set.h"

namespace walkopt {

// `study check RESULTS --courses SET`: the study's best (or an individual file's) walks every
// course of a named set (study/walking/course_set.h) under seeds the study never used, on each
// engine of its problem, and each engine's numbers are judged against declared targets:
//   - the set: runs completed at >= min_speed m/s along the course >= min_completed of the runs;
//   - each course walked more than once (`named`: 20 runs each by default): runs completed (at
//     any speed) >= min_completed of its runs.
// The defaults are the project's goal for courses: 90 of the 100 random courses at >= 0.50 m/s,
// `rolling` (and every named course) 18 of 20.
struct CourseSetCheckOptions {
  std::string set;
  std::optional<int> runs;       // per course; default DefaultCourseRuns(set)
  std::optional<uint64_t> seed;  // default FreshSeed(the results folder's replay seed)
  double min_completed = 0.9;    // fraction of the runs, in [0, 1]
  double min_speed = 0.5;        // m/s along the course, >= 0
  int threads = 0;               // parallel episodes (0 = all cores); results do not depend on it
  bool rescored = false;         // a results folder's best_rescored.yaml instead of best.yaml
  // `--set KEY=VALUE` edits of the problem. One of env.engine picks that engine alone; without,
  // every engine of problem.engines (else env.engine) walks the set.
  std::vector<std::string> settings;

  bool IsValid(std::string* why) const;
};

// Runs per course unless --runs says: 20 on `named` (the goal's 18 of 20), else 1.
int DefaultCourseRuns(const std::string& set);

// One line of the verdict: a measured quantity on one engine, with its target when it has one.
struct CourseTargetRow {
  std::string engine;
  std::string robot;
  std::string quantity;  // completed, completed_fast, speed_mean, ends_by_face, ends_by_metre,
                         // course (per course, with `course`), not_run
  std::string course;
  std::string label;
  double measured = 0;
  std::string measured_text;
  std::string target_text;  // "" for a row without a target
  std::string verdict;      // pass | fail | "" (no target) | not run
};

struct CourseSetCheckReport {
  std::string input;  // results folder or individual file
  bool results_folder = false;
  std::string individual;
  std::string set;
  uint64_t seed = 0;
  int runs_per_course = 1;
  CourseSetCheckOptions options;
  std::vector<CourseSetResult> engines;  // one per engine that walked the set, in order
  std::vector<CourseTargetRow> rows;
  int targets = 0, missed = 0;
};

// Throws ConfigError for bad options, an unknown set, an input without an individual, or a
// single engine that cannot walk a course.
CourseSetCheckReport RunCourseSetCheck(const std::string& input,
                                       const CourseSetCheckOptions& options);
// The rows for one engine's walk of the set (judged against `options`' targets).
std::vector<CourseTargetRow> CourseSetRows(const CourseSetResult& result,
                                           const CourseSetCheckOptions& options);
std::string CourseSetCheckMarkdown(const CourseSetCheckReport& report);
nlohmann::json CourseSetCheckJson(const CourseSetCheckReport& report);
// courses_SET.md and courses_SET.json beside check.md, both written before either replaces
// the previous one (WriteFilesAtomic); nothing for an input that is not a results folder.
void WriteCourseSetCheckFiles(const CourseSetCheckReport& report);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_WALKING_COURSE_SET_CHECK_H_
