#ifndef WALKOPT_STUDY_WALKING_REPLAY_H_
#define WALKOPT_STUDY_WALKING_REPLAY_H_

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "problems/individual.h"
#include "problems/problem.h"
#include "problems/walking_problem.h"
#include "study/run/results_folder.h"
#include "study/walking/joint_log.h"

namespace walkopt {

// Flags of `study replay`; unset values keep the individual's own problem settings.
struct ReplayOptions {
  std::optional<int> runs;
  std::optional<std::string> terrain;  // flat | ramp
  std::optional<double> time_limit;    // s; <= 0 = no limit
  std::optional<double> max_distance;  // m; 0 = none
  uint64_t seed = 0;                   // run r uses WalkingProblem::RunSeed(seed, r)
  int threads = 1;                     // runs in parallel (0 = all cores)
  std::string trace_file;              // CSV of the gait's targets per tick (first run)
  std::string record_file;             // CSV of every body's pose per tick (first run)
  std::string joints_file;  // CSV of every joint's target, angle, speed, torque (first run)
  // `--set KEY=VALUE`: KEY a dotted path inside the individual's `problem` (env.servo_line,
  // episode.start_pose, noise.push_stddev, ...), VALUE a YAML scalar; applied in order.
  std::vector<std::string> settings;
};

struct ReplayResult {
  std::string individual;  // name
  std::string robot;       // the robot profile (DescribeProfile)
  std::string engine;      // env.engine
  std::string terrain;
  TerrainSettings terrain_settings;  // a course's segments
  double time_limit = 0;
  double max_distance = 0;
  std::vector<RunRecord> runs;
  double fitness = 0;                     // mean score
  std::vector<JointServoSummary> joints;  // first run, when joints_file is set
};

// The walking problem the individual records, with the option overrides applied.
std::unique_ptr<WalkingProblem> ReplayProblem(const Individual& individual,
                                              const ReplayOptions& options);
// Runs the episodes (in parallel when options.threads != 1; results do not depend on it).
ReplayResult Replay(const Individual& individual, const ReplayOptions& options);

// The paper's Table 3 layout: Run, T (s), dx (m), dy (m), Vx (m/s), fell, score, and AVG.
std::string FormatRunTable(const std::vector<RunRecord>& runs);
nlohmann::json ReplayJson(const ReplayResult& result);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_WALKING_REPLAY_H_
