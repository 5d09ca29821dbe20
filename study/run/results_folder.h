#ifndef WALKOPT_STUDY_RUN_RESULTS_FOLDER_H_
#define WALKOPT_STUDY_RUN_RESULTS_FOLDER_H_

#include <cstdint>
#include <string>

#include "problems/individual.h"

namespace walkopt {

// Reading a results folder back (or an individual file given instead of one).

// An individual file, or a results folder (its best.yaml). Throws ConfigError.
Individual LoadReplayIndividual(const std::string& path);
// A results folder's best evaluation seed (summary.json), so a replay with the study's
// settings repeats the recorded runs exactly, noise included; 0 for an individual file.
uint64_t DefaultReplaySeed(const std::string& path);

}  // namespace walkopt

#endif  // WALKOPT_STUDY_RUN_RESULTS_FOLDER_H_
