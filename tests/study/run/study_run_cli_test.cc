// `study run` end to end through the real binary: output files, thread invariance, kill -9 and
// --resume.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <nlohmann/json.hpp>
#include <thread>

#include "problems/individual.h"
#include "tests/study/study_test_util.h"

extern char** environ;

namespace walkopt::study_test {
namespace {

std::string Study(const std::string& optimizer, const std::string& budget,
                  const std::string& problem = "sphere", const std::string& noise = "0.01") {
  return "study: run_test\n"
         "seed: 11\n"
         "threads: 1\n"
         "problem: {type: " +
         problem + ", dimension: 5, noise_stddev: " + noise +
         "}\n"
         "optimizer: " +
         optimizer +
         "\n"
         "budget: " +
         budget + "\n";
}

std::string SphereStudy(const std::string& optimizer, int generations) {
  return Study(optimizer, "{max_generations: " + std::to_string(generations) + "}");
}
const char kGa[] = "{name: ga, params: {population: 20, evaluate_copies: true}}";

CliResult StudyRun(const std::string& config, const std::string& out,
                   const std::string& extra = "") {
  return RunStudyCli("run " + Quote(config) + " --out " + Quote(out) + " " + extra);
}

nlohmann::json Json(const fs::path& file) { return nlohmann::json::parse(ReadFile(file)); }

// generations.csv without its elapsed_s column, which is wall time.
std::string WithoutElapsed(const std::string& csv) {
  std::string out;
  for (const auto& line : Lines(csv)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

void ExpectSameResults(const fs::path& a, const fs::path& b) {
  EXPECT_EQ(ReadFile(a / "evaluations.csv"), ReadFile(b / "evaluations.csv"));
  EXPECT_EQ(WithoutElapsed(ReadFile(a / "generations.csv")),
            WithoutElapsed(ReadFile(b / "generations.csv")));
  const auto sa = Json(a / "summary.json"), sb = Json(b / "summary.json");
  EXPECT_EQ(sa["best"], sb["best"]);
  EXPECT_EQ(sa["evaluations"], sb["evaluations"]);
  EXPECT_EQ(sa["generations"], sb["generations"]);
  EXPECT_EQ(sa["stop_reason"], sb["stop_reason"]);
  EXPECT_EQ(ReadFile(a / "best.yaml"), ReadFile(b / "best.yaml"));
  EXPECT_EQ(fs::exists(a / "residuals.csv"), fs::exists(b / "residuals.csv"));
  if (fs::exists(a / "residuals.csv")) {
    EXPECT_EQ(ReadFile(a / "residuals.csv"), ReadFile(b / "residuals.csv"));
    EXPECT_EQ(Lines(ReadFile(a / "residuals.csv")).size(),
              Lines(ReadFile(a / "evaluations.csv")).size());
  }
  EXPECT_EQ(fs::exists(a / "pareto.csv"), fs::exists(b / "pareto.csv"));
  for (const char* front : {"pareto.csv", "hypervolume.csv"}) {
    if (fs::exists(a / front)) {
      EXPECT_EQ(ReadFile(a / front), ReadFile(b / front)) << front;
    }
  }
  EXPECT_EQ(sa.value("pareto", nlohmann::json()), sb.value("pareto", nlohmann::json()));
}

// summary.json and best.yaml of the 4-generation GA study: its keys, and the best as the
// minimum of evaluations.csv's fitness column (sphere: minimised).
void ExpectSummaryAndBest(const fs::path& out, const std::vector<std::string>& evals) {
  const auto summary = Json(out / "summary.json");
  for (const char* key :
       {"study", "optimizer", "seed", "evaluations", "generations", "wall_seconds", "stop_reason",
        "message", "threads", "evals_per_second", "best"}) {
    EXPECT_TRUE(summary.contains(key)) << key;
  }
  EXPECT_EQ(summary["study"], "run_test");
  EXPECT_EQ(summary["optimizer"], "ga");
  EXPECT_EQ(summary["seed"], 11);
  EXPECT_EQ(summary["evaluations"], 68);
  EXPECT_EQ(summary["generations"], 4);
  EXPECT_EQ(summary["stop_reason"], "max_generations");
  EXPECT_EQ(summary["threads"], 1);
  EXPECT_EQ(summary["best"]["genome"].size(), 5u);
  EXPECT_TRUE(summary["best"]["runs"].empty());
  // The best is the minimum of the fitness column (sphere: minimised).
  double min_fitness = 1e300;
  for (size_t i = 1; i < evals.size(); ++i) {
    min_fitness = std::min(min_fitness, std::stod(SplitCsvLine(evals[i]).back()));
  }
  EXPECT_EQ(summary["best"]["fitness"].get<double>(), min_fitness);

  const Individual best = LoadIndividual((out / "best.yaml").string());
  ASSERT_TRUE(best.fitness.has_value());
  EXPECT_EQ(*best.fitness, min_fitness);
  EXPECT_EQ(best.genes.size(), 5u);
  EXPECT_EQ(best.genes.at("x0"), summary["best"]["genome"]["x0"].get<double>());
}

TEST(StudyRunCliTest, EveryOutputFileParses) {
  TempDir tmp;
  const std::string config = tmp / "study.yaml";
  WriteFile(config, SphereStudy(kGa, 4));
  const CliResult r = StudyRun(config, tmp / "out");
  ASSERT_EQ(r.code, 0) << r.err;
  // Progress: the start line first, a line per generation, the finish line.
  const auto log = Lines(r.err);
  ASSERT_GE(log.size(), 6u) << r.err;
  EXPECT_EQ(
      log[0].rfind("study run_test: ga on sphere_noisy (5 variables), budget 4 generations, 1 "
                   "threads",
                   0),
      0u)
      << log[0];
  EXPECT_EQ(log[1].rfind("gen 1: 20 evals, best ", 0), 0u) << log[1];
  const fs::path out = tmp.path() / "out";

  // config.yaml is the resolved config, itself a valid study file.
  EXPECT_EQ(RunStudyCli("validate " + Quote((out / "config.yaml").string())).code, 0);

  const auto evals = Lines(ReadFile(out / "evaluations.csv"));
  ASSERT_EQ(evals.size(), 1u + 20 + 3 * 16);
  EXPECT_EQ(evals[0], "index,generation,seed,x0,x1,x2,x3,x4,fitness");
  for (size_t i = 1; i < evals.size(); ++i) {
    const auto cells = SplitCsvLine(evals[i]);
    ASSERT_EQ(cells.size(), 9u) << evals[i];
    EXPECT_EQ(cells[0], std::to_string(i - 1));
  }
  EXPECT_EQ(SplitCsvLine(evals[20])[1], "1");  // index 19: the initial population
  EXPECT_EQ(SplitCsvLine(evals[21])[1], "2");

  const auto gens = Lines(ReadFile(out / "generations.csv"));
  ASSERT_EQ(gens.size(), 5u);
  EXPECT_EQ(gens[0], "generation,evaluations,best,mean,median,q1,q3,min,max,best_so_far,elapsed_s");
  for (size_t i = 1; i < gens.size(); ++i) EXPECT_EQ(SplitCsvLine(gens[i]).size(), 11u);
  EXPECT_EQ(SplitCsvLine(gens[4])[1], "68");

  ExpectSummaryAndBest(out, evals);

  const auto checkpoint = Json(out / "checkpoint.json");
  EXPECT_EQ(checkpoint["finished"], true);
  EXPECT_EQ(checkpoint["evaluations"], 68);
  EXPECT_FALSE(fs::exists(out / "trajectories"));  // walking problems only
}

TEST(StudyRunCliTest, ResultsAreIdenticalAtOneAndTwoThreads) {
  TempDir tmp;
  for (const std::string& optimizer :
       {std::string(kGa), std::string("{name: random}"), std::string("{name: 'pagmo:pso_gen'}")}) {
    const std::string config = tmp / "study.yaml";
    WriteFile(config, SphereStudy(optimizer, 5));
    const std::string one = tmp / ("one" + std::to_string(optimizer.size()));
    const std::string two = tmp / ("two" + std::to_string(optimizer.size()));
    ASSERT_EQ(StudyRun(config, one, "--threads 1").code, 0);
    const CliResult r = StudyRun(config, two, "--threads 2");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(Json(fs::path(two) / "summary.json")["threads"], 2);
    ExpectSameResults(one, two);
  }
}

// Starts `study run ... --resume` in the background with stdout and stderr discarded.
pid_t Spawn(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(WALKOPT_STUDY_BIN));
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, WALKOPT_STUDY_BIN, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) {
    ADD_FAILURE() << "posix_spawn " << WALKOPT_STUDY_BIN << ": " << std::strerror(error);
    return -1;
  }
  return pid;
}

size_t Rows(const fs::path& csv) { return fs::exists(csv) ? Lines(ReadFile(csv)).size() : 0; }

// Runs slowly until generations.csv has `rows` generation rows, waits `extra_ms` more (so the
// kill lands anywhere: in an evaluation, an append, a checkpoint write), then kill -9.
// Returns false if the run finished first.
bool RunAndKill(const std::string& config, const std::string& out, size_t rows, int extra_ms) {
  const pid_t pid = Spawn({"run", config, "--out", out, "--resume", "--debug-eval-delay-ms", "8"});
  if (pid <= 0) return false;  // never kill(-1, ...): that signals every process
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  int status = 0;
  while (Rows(fs::path(out) / "generations.csv") < rows + 1) {
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    if (std::chrono::steady_clock::now() > deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(extra_ms));
  EXPECT_EQ(kill(pid, SIGKILL), 0) << std::strerror(errno);
  EXPECT_EQ(waitpid(pid, &status, 0), pid) << std::strerror(errno);
  // Killed by our SIGKILL, not ended on its own nor by another signal.
  return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

void KillAndResume(const std::string& study) {
  TempDir tmp;
  const std::string config = tmp / "study.yaml";
  WriteFile(config, study);
  const std::string reference = tmp / "reference";
  const CliResult ref = StudyRun(config, reference, "--threads 2");
  ASSERT_EQ(ref.code, 0) << ref.err;

  const std::string out = tmp / "killed";
  ASSERT_TRUE(RunAndKill(config, out, 2, 0)) << "the run finished before the first kill";
  EXPECT_FALSE(fs::exists(fs::path(out) / "summary.json"));
  EXPECT_TRUE(fs::exists(fs::path(out) / "checkpoint.json")) << "killed after 2 generations";
  ASSERT_TRUE(RunAndKill(config, out, 5, 13)) << "the run finished before the second kill";
  EXPECT_FALSE(fs::exists(fs::path(out) / "summary.json"));
  // As if a kill had hit inside an atomic write: the resumed run clears the leftover.
  WriteFile(fs::path(out) / "summary.json.tmp4242", "{");
  const CliResult resumed = StudyRun(config, out, "--resume --threads 1");
  EXPECT_FALSE(fs::exists(fs::path(out) / "summary.json.tmp4242"));
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("resuming after generation "), std::string::npos) << resumed.err;
  ExpectSameResults(reference, out);

  // Resuming a finished study does nothing.
  const CliResult again = StudyRun(config, out, "--resume");
  EXPECT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.err.find("already finished"), std::string::npos) << again.err;
  ExpectSameResults(reference, out);
}

TEST(StudyRunCliTest, KilledAndResumedAskTellRunEqualsUninterruptedRun) {
  KillAndResume(SphereStudy(kGa, 14));
}

// NLopt owns its loop: the resumed run re-runs from the start and is served the recorded
// evaluations from evaluations.csv.
TEST(StudyRunCliTest, KilledAndResumedLoopOwningRunEqualsUninterruptedRun) {
  KillAndResume(Study("{name: 'nlopt:LN_BOBYQA'}", "{max_evaluations: 160}", "rosenbrock"));
}

// pagmo owns its loop too; pso_gen evaluates its generations as batches.
TEST(StudyRunCliTest, KilledAndResumedPagmoRunEqualsUninterruptedRun) {
  KillAndResume(Study("{name: 'pagmo:pso_gen', params: {population: 8}}", "{max_evaluations: 160}",
                      "rosenbrock"));
}

// ceres:lsq asks for residuals: the resumed run gets them from residuals.csv.
TEST(StudyRunCliTest, KilledAndResumedLeastSquaresRunEqualsUninterruptedRun) {
  KillAndResume(Study("{name: 'ceres:lsq'}", "{max_evaluations: 400}", "rosenbrock", "0"));
}

std::string Zdt1Study(const std::string& optimizer, int evaluations) {
  return "study: zdt1_test\nseed: 5\nthreads: 1\n"
         "problem: {type: zdt1, dimension: 6, reference_point: [1.1, 1.1]}\n"
         "optimizer: " +
         optimizer + "\nbudget: {max_evaluations: " + std::to_string(evaluations) + "}\n";
}
const char kNsga2[] = "{name: 'pagmo:nsga2', params: {population: 12}}";

// A multi-objective study records every objective, its front per generation and its
// hypervolume; nsga2 evaluates in batches, so a second thread changes nothing.
TEST(StudyRunCliTest, MultiObjectiveStudyRecordsTheFront) {
  TempDir tmp;
  const std::string config = tmp / "study.yaml";
  WriteFile(config, Zdt1Study(kNsga2, 240));
  const std::string one = tmp / "one", two = tmp / "two";
  const CliResult r = StudyRun(config, one, "--threads 1");
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_EQ(StudyRun(config, two, "--threads 2").code, 0);
  ExpectSameResults(one, two);
  const std::vector<std::string> evals = Lines(ReadFile(fs::path(one) / "evaluations.csv"));
  EXPECT_EQ(evals.front(), "index,generation,seed,x0,x1,x2,x3,x4,x5,f1,f2,fitness");
  EXPECT_EQ(evals.size(), 241u);
  const std::vector<std::string> front = Lines(ReadFile(fs::path(one) / "pareto.csv"));
  EXPECT_EQ(front.front(), "generation,index,f1,f2,x0,x1,x2,x3,x4,x5");
  const std::vector<std::string> hv = Lines(ReadFile(fs::path(one) / "hypervolume.csv"));
  EXPECT_EQ(hv.front(), "generation,evaluations,front_size,hypervolume");
  ASSERT_GE(hv.size(), 3u);
  // The archive of every evaluation never loses hypervolume.
  double previous = 0;
  for (size_t i = 1; i < hv.size(); ++i) {
    const double v = std::stod(hv[i].substr(hv[i].rfind(',') + 1));
    EXPECT_GE(v, previous) << hv[i];
    previous = v;
  }
  const auto pareto = Json(fs::path(one) / "summary.json")["pareto"];
  EXPECT_EQ(pareto["reference_point"], nlohmann::json({1.1, 1.1}));
  EXPECT_DOUBLE_EQ(pareto["hypervolume"].get<double>(), previous);
  EXPECT_GT(pareto["front_size"].get<int>(), 1);
  EXPECT_LT(previous, pareto["known_front_hypervolume"].get<double>());
}

// The loop-owning resume re-runs nsga2 and serves both objectives from evaluations.csv.
TEST(StudyRunCliTest, KilledAndResumedMultiObjectiveRunEqualsUninterruptedRun) {
  KillAndResume(Zdt1Study(kNsga2, 240));
}

TEST(StudyRunCliTest, MultiObjectiveOptimizerOnOneObjectiveIsRefused) {
  TempDir tmp;
  const std::string config = tmp / "study.yaml";
  WriteFile(config, SphereStudy(kNsga2, 2));
  const CliResult r = StudyRun(config, tmp / "out");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("optimizer.name: 'pagmo:nsga2' needs a problem with at least 2 "
                       "objectives; this problem has 1"),
            std::string::npos)
      << r.err;
}

TEST(StudyRunCliTest, ResumeWithAnotherSeedIsRefused) {
  TempDir tmp;
  const std::string config = tmp / "study.yaml";
  WriteFile(config, SphereStudy(kGa, 2));
  const std::string out = tmp / "out";
  ASSERT_EQ(StudyRun(config, out).code, 0);
  const CliResult r = StudyRun(config, out, "--resume --seed 12");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("different config"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace walkopt::study_test
