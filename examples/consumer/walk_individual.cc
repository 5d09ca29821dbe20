// Walks an individual file as `study replay FILE --seed SEED` does (its own problem settings,
// run r seeded WalkingProblem::RunSeed(SEED, r)) and prints each run and the mean score.
//   walk_individual [INDIVIDUAL.yaml] [SEED]    default: the paper's Table 4 gait, seed 0
#include <walkopt/base/config_reader.h>
#include <walkopt/base/data_dir.h>
#include <walkopt/env/walking_env.h>
#include <walkopt/problems/individual.h>
#include <walkopt/problems/walking_problem.h>

#include <cstdio>
#include <exception>
#include <string>

int main(int argc, char** argv) {
  const std::string file =
      argc > 1 ? argv[1] : walkopt::DataPath("configs/gaits/paper_table4_flat.yaml");
  try {
    const uint64_t seed = argc > 2 ? std::stoull(argv[2]) : 0;
    const walkopt::Individual individual = walkopt::LoadIndividual(file);
    YAML::Node settings = individual.problem ? YAML::Clone(individual.problem) : YAML::Node();
    settings["type"] = "walking";
    auto problem =
        walkopt::WalkingProblem::FromConfig(walkopt::ConfigReader(settings, file, "problem"));
    const walkopt::WalkingEnv& env = problem->Env();  // the Simbody NAO, built once
    std::printf("robot: %s (%zu servos)\n", env.config().ResolvedUrdf().c_str(),
                env.ActuatedJoints().size());
    double sum = 0;
    for (int r = 0; r < problem->runs(); ++r) {
      const walkopt::RunRecord run =
          problem->RunEpisode(individual.genes, walkopt::WalkingProblem::RunSeed(seed, r), r);
      std::printf("run %d: %.2f s, dx %.3f m, %s, score %.3f\n", r + 1, run.duration_s, run.dx,
                  run.end_reason.c_str(), run.score);
      sum += run.score;
    }
    std::printf("score: %.17g\n", sum / problem->runs());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", file.c_str(), e.what());
    return 2;
  }
  return 0;
}
