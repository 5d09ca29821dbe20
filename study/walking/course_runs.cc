#include "study/walking/course_runs.h"

#include <cstdio>

#include "env/terrain_course.h"
#include "problems/record_json.h"
#include "study/run/text_format.h"

namespace walkopt {
namespace {

std::string SegmentKind(const TerrainSegment& s) {
  if (s.angle_deg == 0) return "flat";
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%s %g deg", s.angle_deg > 0 ? "up" : "down",
                s.angle_deg > 0 ? s.angle_deg : -s.angle_deg);
  return buf;
}

double CourseLength(const TerrainSettings& t) {
  double length = 0;
  for (const TerrainSegment& s : t.segments) length += s.length;
  return length;
}

std::string EndCell(const RunRecord& r) {
  if (r.completed) return "done";
  if (r.end_reason == "ramp_drift") return "drift";
  if (r.end_reason == "ramp_backwards") return "back";
  if (r.end_reason == "blow_up") return "blown";
  if (r.fell) return "fall";
  return "time";
}

// "up@3.1 flat@6.0": each switch's gait and the torso's x there.
std::string SwitchesCell(const RunRecord& r) {
  std::string out;
  for (const GaitSwitch& s : r.switches) {
    out += (out.empty() ? "" : " ") + s.gait + "@" + FormatFixed(s.x, 1);
  }
  return out.empty() ? "-" : out;
}

}  // namespace

std::string DescribeCourse(const TerrainSettings& t) {
  std::string out = t.course.empty() ? "" : t.course + ": ";
  for (size_t i = 0; i < t.segments.size(); ++i) {
    out += std::string(i ? ", " : "") + SegmentKind(t.segments[i]) + " " +
           FormatFixed(t.segments[i].length, 1) + " m";
  }
  return out + " (" + FormatFixed(CourseLength(t), 1) + " m)";
}

std::string WhereEnded(const RunRecord& r, const TerrainSettings& terrain, int index) {
  // With a course per episode, the run's own course, named.
  const TerrainSettings t = EpisodeTerrain(terrain, r.seed, index);
  const std::string course = terrain.random.per_episode ? t.course + ": " : "";
  if (r.completed) return course + "finished";
  size_t segment = 0;
  double start = 0;
  while (segment + 1 < t.segments.size() && r.along >= start + t.segments[segment].length) {
    start += t.segments[segment].length;
    ++segment;
  }
  std::string where = r.along < 0 ? "behind the start"
                                  : "segment " + std::to_string(segment + 1) + " of " +
                                        std::to_string(t.segments.size()) + " (" +
                                        SegmentKind(t.segments[segment]) + ")";
  return course + where + " at " + FormatFixed(r.along, 2) + " m, " +
         (r.fell ? r.end_reason : std::string("time limit"));
}

CourseSummary SummarizeCourse(const std::vector<RunRecord>& runs) {
  CourseSummary s;
  s.runs = static_cast<int>(runs.size());
  double speed = 0, time = 0, along = 0;
  for (const RunRecord& r : runs) {
    along += r.along;
    s.stopped += r.fell ? 1 : 0;
    if (!r.completed) continue;
    ++s.completed;
    time += r.duration_s;
    speed += r.duration_s > 0 ? r.along / r.duration_s : 0;
  }
  if (s.completed > 0) {
    s.speed_mean = speed / s.completed;
    s.time_mean = time / s.completed;
  }
  if (s.runs > 0) s.along_mean = along / s.runs;
  return s;
}

std::string FormatCourseTable(const std::vector<RunRecord>& runs, const TerrainSettings& t) {
  const std::vector<size_t> w = {4, 7, 9, 7, 8, 5, 8};
  auto row = [&](const std::vector<std::string>& cells) {
    std::string line = cells[0] + std::string(w[0] - std::min(w[0], cells[0].size()), ' ');
    for (size_t i = 1; i < w.size(); ++i) line += "  " + PadLeft(cells[i], w[i]);
    return line + "  " + cells[w.size()] + "\n";
  };
  std::string out = "course " + DescribeCourse(t) + "\n\n";
  out += row({"Run", "T (s)", "along (m)", "dy (m)", "V (m/s)", "end", "score", "where / gaits"});
  for (size_t i = 0; i < runs.size(); ++i) {
    const RunRecord& r = runs[i];
    const double v = r.duration_s > 0 ? r.along / r.duration_s : 0;
    out += row({std::to_string(i + 1), FormatFixed(r.duration_s, 2), FormatFixed(r.along, 2),
                FormatFixed(r.dy, 2), FormatFixed(v, 3), EndCell(r), FormatFixed(r.score, 1),
                (r.completed ? std::string() : WhereEnded(r, t, static_cast<int>(i)) + "; ") +
                    SwitchesCell(r)});
  }
  const CourseSummary s = SummarizeCourse(runs);
  out += "\ncompleted " + std::to_string(s.completed) + "/" + std::to_string(s.runs) +
         ", stopped (fall, drift, back) " + std::to_string(s.stopped) + "/" +
         std::to_string(s.runs) + "; completed runs: " + FormatFixed(s.speed_mean, 3) +
         " m/s along the course, " + FormatFixed(s.time_mean, 2) + " s; mean distance along " +
         FormatFixed(s.along_mean, 2) + " m\n";
  return out;
}

nlohmann::json CourseRunsJson(const std::vector<RunRecord>& runs, const TerrainSettings& t) {
  nlohmann::json list = nlohmann::json::array();
  for (size_t i = 0; i < runs.size(); ++i) {
    const RunRecord& r = runs[i];
    nlohmann::json j =
        RunJson(r, {"duration_s", "along", "dy", "completed", "end_reason", "score", "switches"});
    j["seed"] = std::to_string(r.seed);  // 64 bits: a JavaScript number would round it
    j["where"] = WhereEnded(r, t, static_cast<int>(i));
    list.push_back(std::move(j));
  }
  const CourseSummary s = SummarizeCourse(runs);
  return {{"course", DescribeCourse(t)}, {"runs", list},
          {"completed", s.completed},    {"stopped", s.stopped},
          {"speed_mean", s.speed_mean},  {"time_mean", s.time_mean},
          {"along_mean", s.along_mean}};
}

}  // namespace walkopt
