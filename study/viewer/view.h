#ifndef WALKOPT_STUDY_VIEWER_VIEW_H_
#define WALKOPT_STUDY_VIEWER_VIEW_H_

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "env/walking_env.h"
#include "problems/individual.h"
#include "problems/problem.h"

namespace walkopt {

// `study view`: episodes walked with every body's pose recorded per control tick, written as
// one self-contained HTML page (three.js and the recording inlined) that replays them in 3-D.

struct ViewTerrain {
  std::string type = "flat";  // flat | ramp | course
  double ramp_angle_deg = 0;
  double ramp_start_x = 0;
  // A course or a downhill ramp: the profile's vertices (x, z), the first face extended behind
  // the first vertex and the last past the last (Terrain::vertices()).
  std::vector<std::array<double, 2>> profile;
};

// One recorded episode: the run's numbers, the model it walked and its poses per tick.
struct ViewEpisode {
  std::string label;  // shown in the page: "run 2", "generation 7", ...
  std::string individual;
  uint64_t seed = 0;
  double control_tick = 0.025;
  ViewTerrain terrain;
  RunRecord run;
  ModelGeometry model;
  std::vector<BodyPoses> frames;  // frame 0 at reset, then one per tick
};

// What to walk: an individual, `runs` episodes, run r under WalkingProblem::RunSeed(seed, r).
struct ViewJob {
  Individual individual;
  std::string label;
  uint64_t seed = 0;
  int runs = 1;
};

struct ViewOptions {
  std::optional<int> runs;            // episodes per job (default: see ViewJobs)
  std::optional<uint64_t> seed;       // replaces every job's seed
  std::vector<std::string> settings;  // `--set KEY=VALUE`, as `study replay`
  bool best_only = false;             // a results folder's best.yaml, not each generation's best
  int threads = 1;
};

// The jobs of one input, with `options` applied: an individual file walks its problem's runs;
// a results folder shows the best evaluation of each generation (evaluations.csv), one run
// each under the evaluation's own seed, so run 1 repeats the study's; with best_only (or no
// evaluations.csv) its best.yaml. Throws ConfigError naming the file.
std::vector<ViewJob> ViewJobs(const std::string& input, const ViewOptions& options);
// Walks every job's runs (in parallel when options.threads != 1; results do not depend on it).
std::vector<ViewEpisode> RecordEpisodes(const std::vector<ViewJob>& jobs,
                                        const ViewOptions& options);

// The recording as compact JSON (positions in 0.1 mm, quaternions in 1e-4, each a per-channel
// difference from the frame before; contacts as the frames where a sphere's state flips).
nlohmann::json ViewJson(const std::vector<ViewEpisode>& episodes);
// The inverse, to the encoding's precision. Throws ConfigError "where: path: what".
std::vector<ViewEpisode> ParseViewJson(const nlohmann::json& data, const std::string& where);
// Reads a recording written by `study view --data`. Throws ConfigError naming the file.
std::vector<ViewEpisode> LoadViewJson(const std::string& file);

// The page: the viewer's template with three.js, its OrbitControls and `data` inlined.
std::string ViewPage(const nlohmann::json& data, const std::string& title);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_VIEWER_VIEW_H_
