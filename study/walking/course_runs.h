#ifndef WALKOPT_STUDY_WALKING_COURSE_RUNS_H_
#define WALKOPT_STUDY_WALKING_COURSE_RUNS_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "env/env_config.h"
#include "problems/problem.h"

namespace walkopt {

// Runs on a terrain course (env terrain type course): where each one ended on the course.

// "hill: flat 2.0 m, up 5 deg 3.0 m, ... (12.0 m)"; without a name just the segments.
std::string DescribeCourse(const TerrainSettings& terrain);
// "finished", or where the run stopped: "segment 3 of 5 (flat) at 6.21 m, fall". With a course
// per episode, on the course of run index `index` under its seed, named.
std::string WhereEnded(const RunRecord& run, const TerrainSettings& terrain, int index);

struct CourseSummary {
  int runs = 0;
  int completed = 0;
  int stopped = 0;        // fall, drift or walking back
  double speed_mean = 0;  // m/s along the course, over the completed runs (0 if none)
  double along_mean = 0;  // m along the course, over every run
  double time_mean = 0;   // s, over the completed runs
};
CourseSummary SummarizeCourse(const std::vector<RunRecord>& runs);

// Run, T (s), along (m), dy (m), V (m/s) along, end, gaits (a library's switches), score;
// then the summary line. runs[i] is run i of its replay (a course per run: its course).
std::string FormatCourseTable(const std::vector<RunRecord>& runs, const TerrainSettings& terrain);
nlohmann::json CourseRunsJson(const std::vector<RunRecord>& runs, const TerrainSettings& terrain);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_WALKING_COURSE_RUNS_H_
