#ifndef WALKOPT_STUDY_WALKING_EPISODE_REQUESTS_H_
#define WALKOPT_STUDY_WALKING_EPISODE_REQUESTS_H_

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "optimizers/types.h"
#include "problems/walking_problem.h"

namespace walkopt {

// `study replay` on the cluster's ranks: the walking problem as the replay adjusted it
// (terrain, time limit, distance cap, runs) travels as a spec section, and each of runs 1..
// as an episode request (study/tasks/task_server.h carries both).

nlohmann::json EpisodeSpec(const WalkingProblem& problem);
// Run `run` of the replay under `seed` (the run picks its course under terrain per_run).
nlohmann::json EpisodeRequest(const std::map<std::string, double>& genes, uint64_t seed,
                              int run = 0);
// Throws std::runtime_error for an answer that carries an error or no run.
RunRecord RunFromAnswer(const nlohmann::json& answer);

// Teaches the task server the spec section and the request kind; every rank calls it before
// it serves.
void RegisterEpisodeRequests();

}  // namespace walkopt

#endif  // WALKOPT_STUDY_WALKING_EPISODE_REQUESTS_H_
