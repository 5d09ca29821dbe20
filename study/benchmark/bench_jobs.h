#ifndef WALKOPT_STUDY_BENCHMARK_BENCH_JOBS_H_
#define WALKOPT_STUDY_BENCHMARK_BENCH_JOBS_H_

#include <cstdint>
#include <nlohmann/json.hpp>

#include "study/benchmark/bench.h"

namespace walkopt {

// One run of a bench, an optimizer on a problem from a seed, wherever it runs: on a thread of
// rank 0 or, under mpirun, on another rank that rebuilt it from BenchJobRequest.
BenchRun RunBenchJob(const BenchProblem& problem, const BenchOptimizer& optimizer, uint64_t seed,
                     int64_t max_evaluations, bool stop_at_target, int eval_threads);

nlohmann::json BenchJobRequest(const BenchProblem& problem, const BenchOptimizer& optimizer,
                               uint64_t seed, int64_t max_evaluations, bool stop_at_target);
BenchRun BenchRunFromAnswer(const nlohmann::json& answer);  // throws for an error answer

// Lets every rank answer BenchJobRequest (task_server.h); call before cluster::Serve.
void RegisterBenchRequests();

}  // namespace walkopt

#endif  // WALKOPT_STUDY_BENCHMARK_BENCH_JOBS_H_
