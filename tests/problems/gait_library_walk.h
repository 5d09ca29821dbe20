#ifndef WALKOPT_TESTS_PROBLEMS_GAIT_LIBRARY_WALK_H_
#define WALKOPT_TESTS_PROBLEMS_GAIT_LIBRARY_WALK_H_

// A gait library fed a sensed slope tick by tick, without a robot: what the crest tests drive.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "problems/gait_library.h"
#include "problems/individual.h"

namespace walkopt {

inline constexpr double kLibraryTick = 0.025;  // s, the studies' control tick

// The course record's library genes.
inline std::map<std::string, double> CourseRecordGenes() {
  return LoadIndividual(std::string(WALKOPT_SOURCE_DIR) +
                        "/configs/gaits/cmaes_library_hill_noise.yaml")
      .genes;
}

struct LibraryWalk {
  std::vector<GaitLibrary::Switch> switches;
  std::vector<std::vector<double>> targets;
};

// 600 ticks with a foot always bearing weight, reading slope(t) (rad, > 0 uphill) plus
// `flat_reading` (what a gait reads on flat ground).
inline LibraryWalk FeedSlope(const std::map<std::string, double>& genes,
                             const std::function<double(double)>& slope, double flat_reading = 0) {
  GaitLibrary library(genes, kLibraryTick);
  LibraryWalk walk;
  for (int k = 0; k < 600; ++k) {
    GaitSenses s;
    s.stance = true;
    s.stance_foot_pitch = -(slope(k * kLibraryTick) + flat_reading);
    walk.targets.push_back(library.NextTargets(s));
  }
  walk.switches = library.switches();
  return walk;
}

// The first switch away from the up gait, or null.
inline const GaitLibrary::Switch* FirstSwitchFromUp(const LibraryWalk& w) {
  for (const GaitLibrary::Switch& s : w.switches) {
    if (s.from == GaitLibrary::kUp) return &s;
  }
  return nullptr;
}

}  // namespace walkopt

#endif  // WALKOPT_TESTS_PROBLEMS_GAIT_LIBRARY_WALK_H_
