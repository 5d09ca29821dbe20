#ifndef WALKOPT_STUDY_WALKING_COURSE_SET_H_
#define WALKOPT_STUDY_WALKING_COURSE_SET_H_

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "env/env_config.h"
#include "problems/individual.h"
#include "study/walking/replay.h"

namespace walkopt {

// `study replay GAIT --courses SET`: the individual walks every course of a named set
// (env/terrain_course.h: random100, named), options.runs runs on each (default 1), run r of
// course i under seed RunSeed(options.seed, i * runs + r); the individual's problem otherwise
// (engine, noise, time limit, --set).
struct CourseSetResult {
  std::string set;
  std::string individual;
  std::string robot;
  std::string engine;
  double time_limit = 0;
  int runs_per_course = 1;
  std::vector<TerrainSettings> courses;
  std::vector<std::vector<RunRecord>> runs;  // per course
};

CourseSetResult ReplayCourseSet(const Individual& individual, const std::string& set,
                                const ReplayOptions& options);

// The set's totals over every course's runs: `fast` counts the completed runs at >= min_speed
// m/s along the course (`courses_fast` the courses where every run did).
struct CourseSetTotals {
  int runs = 0, completed = 0, fast = 0, stopped = 0, courses_all = 0, courses_fast = 0;
  double speed = 0;                     // mean over completed runs
  std::map<int, int> end_metre;         // unfinished runs by whole metre along the course
  std::map<std::string, int> end_face;  // and by face ("down after up", "flat start")
  // Courses by their steepest slope (whole degrees, in bands of 2): runs, runs completed.
  std::map<int, std::pair<int, int>> by_steepest;
};
CourseSetTotals SummarizeCourseSet(const CourseSetResult& result, double min_speed);

// One row per course (completed runs, speed along it, where the others ended), then the set's
// completion rate, the completed runs' speed along the course, and a table of where the runs
// that did not finish ended (by metre along the course, and by the kind of segment).
std::string FormatCourseSetReport(const CourseSetResult& result);
nlohmann::json CourseSetJson(const CourseSetResult& result);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_WALKING_COURSE_SET_H_
