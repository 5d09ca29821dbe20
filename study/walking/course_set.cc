#include "study/walking/course_set.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "base/config_reader.h"
#include "env/terrain_course.h"
#include "study/run/config.h"
#include "study/run/text_format.h"
#include "study/tasks/task_scheduler.h"
#include "study/walking/course_runs.h"

namespace walkopt {
namespace {

constexpr double kTargetSpeed = 0.50;  // m/s along the course: the set's bar for a completed run

std::string KindOf(const TerrainSegment& s) {
  return s.angle_deg > 0 ? "up" : (s.angle_deg < 0 ? "down" : "flat");
}

// The segment a run ended on (the last when past the finish, the first when behind the start).
size_t SegmentAt(const TerrainSettings& t, double along) {
  size_t segment = 0;
  double start = 0;
  while (segment + 1 < t.segments.size() && along >= start + t.segments[segment].length) {
    start += t.segments[segment].length;
    ++segment;
  }
  return segment;
}

// "down after up": the kind of the face a run ended on and of the one before it ("flat start"
// on the first), so a fall just past a crest reads as such.
std::string EndFace(const TerrainSettings& t, double along) {
  const size_t s = SegmentAt(t, along);
  if (s == 0) return "flat start";
  return KindOf(t.segments[s]) + " after " + KindOf(t.segments[s - 1]);
}

// A histogram bar: one # a run, scaled down to 40 at most.
std::string Bar(int n, int most) {
  return std::string(static_cast<size_t>(most > 40 ? (n * 40 + most - 1) / most : n), '#');
}

double Speed(const RunRecord& r) { return r.duration_s > 0 ? r.along / r.duration_s : 0; }

int SteepestBand(const TerrainSettings& t) {
  double steepest = 0;
  for (const TerrainSegment& s : t.segments) steepest = std::max(steepest, std::abs(s.angle_deg));
  return 2 * static_cast<int>(std::floor(steepest / 2));
}

// "fall" or "drift" / "back" / "time" (the course table's end cell, for an unfinished run).
std::string StopName(const RunRecord& r) {
  if (r.end_reason == "ramp_drift") return "drift";
  if (r.end_reason == "ramp_backwards") return "back";
  if (r.end_reason == "blow_up") return "blown";
  return r.fell ? "fall" : "time";
}

// The unfinished runs grouped by how and on which face they ended: "2 fall on down after up
// at 5.65-5.94 m; 1 time on flat start at 1.20 m".
std::string EndsCell(const TerrainSettings& t, const std::vector<RunRecord>& runs) {
  std::map<std::string, std::vector<double>> groups;
  for (const RunRecord& r : runs) {
    if (!r.completed) groups[StopName(r) + " on " + EndFace(t, r.along)].push_back(r.along);
  }
  std::string out;
  for (const auto& [what, along] : groups) {
    const auto [lo, hi] = std::minmax_element(along.begin(), along.end());
    out += (out.empty() ? "" : "; ") + std::to_string(along.size()) + " " + what + " at " +
           FormatFixed(*lo, 2) + (along.size() > 1 ? "-" + FormatFixed(*hi, 2) : "") + " m";
  }
  return out.empty() ? "-" : out;
}

std::string CourseRow(const TerrainSettings& t, const std::vector<RunRecord>& runs) {
  const CourseSummary s = SummarizeCourse(runs);
  return "| " + t.course + " | " + std::to_string(t.segments.size()) + " | " +
         std::to_string(s.completed) + "/" + std::to_string(s.runs) + " | " +
         (s.completed > 0 ? FormatFixed(s.speed_mean, 3) : "-") + " | " +
         FormatFixed(s.along_mean, 2) + " | " + EndsCell(t, runs) + " |\n";
}

}  // namespace

CourseSetTotals SummarizeCourseSet(const CourseSetResult& r, double min_speed) {
  CourseSetTotals s;
  for (size_t i = 0; i < r.courses.size(); ++i) {
    int done = 0, fast = 0;
    for (const RunRecord& run : r.runs[i]) {
      ++s.runs;
      s.stopped += run.fell ? 1 : 0;
      if (run.completed) {
        ++done;
        s.speed += Speed(run);
        fast += Speed(run) >= min_speed ? 1 : 0;
        continue;
      }
      ++s.end_metre[static_cast<int>(std::floor(std::max(0.0, run.along)))];
      ++s.end_face[EndFace(r.courses[i], run.along)];
    }
    std::pair<int, int>& band = s.by_steepest[SteepestBand(r.courses[i])];
    band.first += static_cast<int>(r.runs[i].size());
    band.second += done;
    s.completed += done;
    s.fast += fast;
    const int n = static_cast<int>(r.runs[i].size());
    s.courses_all += done == n ? 1 : 0;
    s.courses_fast += fast == n ? 1 : 0;
  }
  if (s.completed > 0) s.speed /= s.completed;
  return s;
}

CourseSetResult ReplayCourseSet(const Individual& individual, const std::string& set,
                                const ReplayOptions& options) {
  CourseSetResult result;
  result.set = set;
  result.courses = CourseSet(set);
  if (result.courses.empty()) {
    std::string names;
    for (const std::string& n : CourseSetNames()) names += (names.empty() ? "" : ", ") + n;
    throw ConfigError("--courses: unknown course set '" + set + "'; sets: " + names);
  }
  ReplayOptions per_course = options;
  per_course.runs = options.runs.value_or(1);
  const std::unique_ptr<WalkingProblem> prototype = ReplayProblem(individual, per_course);
  const EnvConfig& env = prototype->env_config();
  result.individual = individual.name;
  result.robot = DescribeProfile(env.profile);
  result.engine = env.engine;
  result.time_limit = env.episode.time_limit;
  result.runs_per_course = prototype->runs();
  const int per = result.runs_per_course;
  const size_t courses = result.courses.size();
  result.runs.assign(courses, std::vector<RunRecord>(static_cast<size_t>(per)));

  TaskBatch batch;
  batch.total = static_cast<int64_t>(courses) * per;
  batch.local_workers =
      static_cast<int>(std::min<int64_t>(batch.total, ResolveThreads(options.threads)));
  batch.run_local = [&](int64_t task, int) {
    const size_t course = static_cast<size_t>(task / per);
    // A problem per run: its env (built on first use) carries the course's ground.
    std::unique_ptr<WalkingProblem> problem = prototype->CloneWalking();
    problem->mutable_env_config().terrain = result.courses[course];
    result.runs[course][static_cast<size_t>(task % per)] = problem->RunEpisode(
        individual.genes, WalkingProblem::RunSeed(options.seed, static_cast<int>(task)));
  };
  RunTasks(batch);
  return result;
}

std::string FormatCourseSetReport(const CourseSetResult& r) {
  std::string md = "course set " + r.set + ": " + std::to_string(r.courses.size()) + " courses, " +
                   std::to_string(r.runs_per_course) + " run(s) each; " + r.individual +
                   ", engine " + r.engine + ", " + r.robot + ", time limit " +
                   FormatFixed(r.time_limit, 1) + " s\n\n";
  md +=
      "| course | segments | completed | V (m/s) along | mean along (m) | where the others ended "
      "|\n";
  md += "|---|---|---|---|---|---|\n";
  for (size_t i = 0; i < r.courses.size(); ++i) md += CourseRow(r.courses[i], r.runs[i]);
  const CourseSetTotals s = SummarizeCourseSet(r, kTargetSpeed);
  md += "\ncompleted " + std::to_string(s.completed) + "/" + std::to_string(s.runs) +
        " runs (at >= 0.50 m/s along the course: " + std::to_string(s.fast) + "), stopped " +
        std::to_string(s.stopped) + "; courses completed in every run " +
        std::to_string(s.courses_all) + "/" + std::to_string(r.courses.size()) +
        " (at >= 0.50 m/s: " + std::to_string(s.courses_fast) + "); completed runs " +
        FormatFixed(s.speed, 3) + " m/s along the course\n";
  md +=
      "\nby the course's steepest slope:\n\n| steepest (deg) | runs | completed |\n|---|---|---|\n";
  for (const auto& [band, n] : s.by_steepest) {
    md += "| " + std::to_string(band) + "-" + std::to_string(band + 2) + " | " +
          std::to_string(n.first) + " | " + std::to_string(n.second) + " |\n";
  }
  if (s.runs == s.completed) return md;
  int most = 0;
  for (const auto& [metre, n] : s.end_metre) most = std::max(most, n);
  md += "\nunfinished runs by where they ended, metres along the course:\n\n";
  md += "| m | runs |\n|---|---|\n";
  for (const auto& [metre, n] : s.end_metre) {
    md += "| " + std::to_string(metre) + "-" + std::to_string(metre + 1) + " | " +
          std::to_string(n) + " " + Bar(n, most) + " |\n";
  }
  md += "\nand by the face they ended on (and the one before it):\n\n| face | runs |\n|---|---|\n";
  for (const auto& [face, n] : s.end_face) md += "| " + face + " | " + std::to_string(n) + " |\n";
  return md;
}

nlohmann::json CourseSetJson(const CourseSetResult& r) {
  nlohmann::json courses = nlohmann::json::array();
  for (size_t i = 0; i < r.courses.size(); ++i) {
    nlohmann::json c = CourseRunsJson(r.runs[i], r.courses[i]);
    c["name"] = r.courses[i].course;
    for (size_t k = 0; k < r.runs[i].size(); ++k) {
      c["runs"][k]["end_face"] =
          r.runs[i][k].completed ? "" : EndFace(r.courses[i], r.runs[i][k].along);
    }
    courses.push_back(c);
  }
  const CourseSetTotals s = SummarizeCourseSet(r, kTargetSpeed);
  nlohmann::json metre = nlohmann::json::object(), face = nlohmann::json::object();
  for (const auto& [m, n] : s.end_metre) metre[std::to_string(m)] = n;
  for (const auto& [f, n] : s.end_face) face[f] = n;
  nlohmann::json steepest = nlohmann::json::array();
  for (const auto& [band, n] : s.by_steepest) {
    steepest.push_back(
        {{"from_deg", band}, {"to_deg", band + 2}, {"runs", n.first}, {"completed", n.second}});
  }
  return {{"set", r.set},
          {"individual", r.individual},
          {"robot", r.robot},
          {"engine", r.engine},
          {"time_limit", r.time_limit},
          {"runs_per_course", r.runs_per_course},
          {"runs", s.runs},
          {"completed", s.completed},
          {"completed_fast", s.fast},
          {"stopped", s.stopped},
          {"courses_completed", s.courses_all},
          {"courses_completed_fast", s.courses_fast},
          {"speed_mean", s.speed},
          {"ends_by_metre", metre},
          {"ends_by_face", face},
          {"by_steepest", steepest},
          {"courses", courses}};
}

}  // namespace walkopt
