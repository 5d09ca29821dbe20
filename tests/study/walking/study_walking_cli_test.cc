// The walking-specific commands through the real binary, on short episodes: a tiny walking
// study, replay (table, JSON, trace, record) and check.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "problems/genome.h"
#include "problems/individual.h"
#include "problems/sinusoid_gait.h"
#include "tests/study/study_test_util.h"

namespace walkopt::study_test {
namespace {

const char kTable4[] = "configs/gaits/paper_table4_flat.yaml";

nlohmann::json Json(const std::string& text) { return nlohmann::json::parse(text); }

TEST(StudyReplayCliTest, JsonTableTraceAndRecord) {
  TempDir tmp;
  const std::string trace = tmp / "trace.csv", record = tmp / "record.csv";
  const CliResult r =
      RunStudyCli("replay " + Quote(SourcePath(kTable4)) + " --runs 2 --json --trace " +
                  Quote(trace) + " --record " + Quote(record));
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = Json(r.out);
  ASSERT_EQ(j["runs"].size(), 2u);
  EXPECT_EQ(j["terrain"], "flat");
  EXPECT_EQ(j["time_limit"], 15.0);
  double sum = 0;
  for (const auto& run : j["runs"]) {
    for (const char* key : {"duration_s", "dx", "dy", "vx", "fell", "score"}) {
      EXPECT_TRUE(run.contains(key)) << key;
    }
    EXPECT_GT(run["duration_s"].get<double>(), 0);
    EXPECT_LE(run["duration_s"].get<double>(), 15.0 + 1e-9);
    sum += run["score"].get<double>();
  }
  EXPECT_DOUBLE_EQ(j["fitness"].get<double>(), sum / 2);

  // Trace: time, then the gait's joints by URDF name, one row per tick of the first run.
  const auto lines = Lines(ReadFile(trace));
  ASSERT_GE(lines.size(), 2u);
  std::string header = "time";
  for (const auto& name : SinusoidGait::JointNames()) header += "," + name;
  EXPECT_EQ(lines[0], header);
  const double ticks = j["runs"][0]["duration_s"].get<double>() / 0.025;
  EXPECT_GE(static_cast<double>(lines.size() - 1), std::floor(ticks + 1e-6));
  EXPECT_LE(static_cast<double>(lines.size() - 1), std::floor(ticks + 1e-6) + 1);
  // First tick: every joint at its neutral angle (the ramp-in factor is 0): the Table 4 genes.
  const auto first = SplitCsvLine(lines[1]);
  ASSERT_EQ(first.size(), SinusoidGait::JointNames().size() + 1);
  EXPECT_EQ(std::stod(first[0]), 0.0);
  EXPECT_DOUBLE_EQ(std::stod(first[2]), -0.211);              // LHipPitch = Oc
  EXPECT_DOUBLE_EQ(std::stod(first[3]), 0.622);               // LKneePitch = Oj
  EXPECT_NEAR(std::stod(first[4]), -(0.622 - 0.211), 1e-12);  // ankle keeps the foot level
  EXPECT_DOUBLE_EQ(std::stod(first[11]), 1.57);               // LShoulderPitch, arms down

  // Record: t and 7 pose values per body, one row per recorded tick.
  const auto rec = Lines(ReadFile(record));
  ASSERT_GE(rec.size(), 2u);
  const size_t columns = SplitCsvLine(rec[0]).size();
  EXPECT_EQ((columns - 1) % 7, 0u);
  EXPECT_GT(columns, 7u * 5);
  EXPECT_EQ(SplitCsvLine(rec[0])[1], "torso_x");
  for (size_t i = 1; i < rec.size(); ++i) ASSERT_EQ(SplitCsvLine(rec[i]).size(), columns) << i;
  EXPECT_GE(rec.size(), lines.size() - 1);  // the initial pose plus every tick
}

// --joints: every actuated joint's target, angle, speed and torque per tick, and how often its
// motor is at its limit. The paper's Table 4 gait asks its knees for ~70 rad/s: they run near
// the motors' no-load speed and lag far behind their targets.
TEST(StudyReplayCliTest, JointsLogShowsTheServosAtTheirLimits) {
  TempDir tmp;
  const std::string joints = tmp / "joints.csv";
  const CliResult r = RunStudyCli("replay " + Quote(SourcePath(kTable4)) +
                                  " --runs 1 --json --joints " + Quote(joints));
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = Json(r.out);
  ASSERT_EQ(j["joints"].size(), 12u);
  const auto lines = Lines(ReadFile(joints));
  const auto header = SplitCsvLine(lines[0]);
  ASSERT_EQ(header.size(), 1u + 4 * 12);
  EXPECT_EQ(header[0], "time");
  const double ticks = j["runs"][0]["duration_s"].get<double>() / 0.025;
  EXPECT_NEAR(static_cast<double>(lines.size() - 1), ticks, 1.0);
  std::map<std::string, nlohmann::json> by_joint;
  for (const auto& joint : j["joints"]) {
    by_joint[joint["joint"].get<std::string>()] = joint;
    for (const char* share : {"saturated_share", "near_no_load_share"}) {
      EXPECT_GE(joint[share].get<double>(), 0.0);
      EXPECT_LE(joint[share].get<double>(), 1.0);
    }
    EXPECT_GE(joint["rms_error"].get<double>(), 0.0);
  }
  ASSERT_TRUE(by_joint.count("RKneePitch"));
  EXPECT_DOUBLE_EQ(by_joint["RKneePitch"]["no_load_speed"].get<double>(), 6.963);
  EXPECT_GT(by_joint["RKneePitch"]["near_no_load_share"].get<double>(), 0.2);
  EXPECT_GT(by_joint["RKneePitch"]["rms_error"].get<double>(), 0.2);
  // The hip rolls barely move in this gait and track closely.
  EXPECT_LT(by_joint["RHipRoll"]["rms_error"].get<double>(), 0.05);
  // Columns: per joint its target, angle, speed and torque; every row complete.
  const auto first = SplitCsvLine(lines[1]);
  ASSERT_EQ(first.size(), header.size());
  EXPECT_EQ(header[1], "LHipRoll_target");
  EXPECT_EQ(header[4], "LHipRoll_torque");
  for (size_t i = 1; i < lines.size(); ++i) ASSERT_EQ(SplitCsvLine(lines[i]).size(), header.size());

  // The table form prints the servo summary after the run table.
  const CliResult table =
      RunStudyCli("replay " + Quote(SourcePath(kTable4)) + " --runs 1 --joints " + Quote(joints));
  ASSERT_EQ(table.code, 0) << table.err;
  EXPECT_NE(table.out.find("| RKneePitch | 8.51 | 6.96 |"), std::string::npos) << table.out;
}

TEST(StudyReplayCliTest, TableAndFlagOverrides) {
  const CliResult r = RunStudyCli("replay " + Quote(SourcePath(kTable4)) +
                                  " --runs 1 --terrain ramp --no-time-limit --max-distance 3");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto lines = Lines(r.out);
  ASSERT_GE(lines.size(), 5u) << r.out;
  EXPECT_EQ(lines[0], "paper_table4_flat on ramp, no time limit, up to 3 m");
  EXPECT_EQ(lines[2], "Run      T (s)    dx (m)    dy (m)   Vx (m/s)   fell     score");
  EXPECT_EQ(lines[3].rfind("1 ", 0), 0u);
  EXPECT_EQ(lines[4].rfind("AVG", 0), 0u);

  const CliResult bad = RunStudyCli("replay " + Quote(SourcePath(kTable4)) + " --terrain moon");
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.err, "study: --terrain: expected flat or ramp, got 'moon'\n");
  const CliResult missing = RunStudyCli("replay /nonexistent/ind.yaml");
  EXPECT_EQ(missing.code, 2);
  EXPECT_EQ(Lines(missing.err).size(), 1u);
  // A gait's path from before configs/gaits/ names where it is now.
  const CliResult moved = RunStudyCli("replay " + Quote(SourcePath("configs/individuals/x.yaml")));
  EXPECT_EQ(moved.code, 2);
  EXPECT_EQ(Lines(moved.err).size(), 1u);
  EXPECT_NE(moved.err.find(SourcePath("configs/gaits/x.yaml")), std::string::npos) << moved.err;
}

// `--set KEY=VALUE` edits the individual's problem: here a 2 s episode, then the same with the
// gait-pose start, which changes the run; bad keys and values are one-line errors.
TEST(StudyReplayCliTest, SetOverridesTheProblem) {
  const std::string base = "replay " + Quote(SourcePath(kTable4)) + " --runs 1 --json";
  const CliResult plain = RunStudyCli(base + " --set episode.time_limit=2");
  const CliResult gait =
      RunStudyCli(base + " --set episode.time_limit=2 --set episode.start_pose=gait");
  ASSERT_EQ(plain.code, 0) << plain.err;
  ASSERT_EQ(gait.code, 0) << gait.err;
  const auto p = nlohmann::json::parse(plain.out), g = nlohmann::json::parse(gait.out);
  EXPECT_DOUBLE_EQ(p["time_limit"].get<double>(), 2.0);
  EXPECT_NE(p["runs"][0]["dx"].get<double>(), g["runs"][0]["dx"].get<double>());
  const struct {
    std::string set, expect;
  } bad[] = {
      {"env.servo_line=DC", "problem.env.servo_line: must be cutoff or dc, got 'DC'"},
      {"env.nosuch.key=1", "problem.env.nosuch: unknown key"},
      {"terrain.type.x=1", "--set terrain.type.x: 'x' is inside a value that is not a mapping"},
      {"novalue", "--set: expected KEY=VALUE"},
  };
  for (const auto& b : bad) {
    const CliResult r = RunStudyCli(base + " --set " + b.set);
    EXPECT_EQ(r.code, 2) << b.set;
    EXPECT_EQ(Lines(r.err).size(), 1u) << r.err;
    EXPECT_NE(r.err.find(b.expect), std::string::npos) << r.err;
  }
}

// The tiny study's files: evaluations.csv's columns, summary.json, the trajectories, best.yaml.
void ExpectTinyStudyFiles(const fs::path& dir) {
  const auto evals = Lines(ReadFile(dir / "evaluations.csv"));
  ASSERT_EQ(evals.size(), 7u);
  const auto header = SplitCsvLine(evals[0]);
  ASSERT_EQ(header.size(), 3u + 10 + 2 * 5 + 1);
  EXPECT_EQ(header[3], "T");
  EXPECT_EQ(header[13], "run1_duration");
  EXPECT_EQ(header[17], "run1_fell");
  EXPECT_EQ(header[22], "run2_fell");
  EXPECT_EQ(header.back(), "fitness");
  for (size_t i = 1; i < evals.size(); ++i) EXPECT_EQ(SplitCsvLine(evals[i]).size(), header.size());

  const nlohmann::json summary = Json(ReadFile(dir / "summary.json"));
  EXPECT_EQ(summary["evaluations"], 6);
  ASSERT_EQ(summary["best"]["runs"].size(), 2u);
  const size_t all_genes = GenomeSpec::PaperDefault().genes().size();
  EXPECT_EQ(summary["best"]["genome"].size(), all_genes);  // free and fixed genes
  EXPECT_TRUE(fs::exists(dir / "trajectories/gen_1.csv"));
  EXPECT_TRUE(fs::exists(dir / "trajectories/gen_2.csv"));
  const auto traj = Lines(ReadFile(dir / "trajectories/gen_1.csv"));
  EXPECT_EQ(traj[0], "t,x,y,z");
  EXPECT_GE(traj.size(), 2u);

  const Individual best = LoadIndividual((dir / "best.yaml").string());
  EXPECT_EQ(best.genes.size(), all_genes);
  ASSERT_TRUE(best.problem.IsMap());
  EXPECT_EQ(best.problem["runs"].as<int>(), 2);
}

// The paper check of the tiny study (short long test, two fresh runs) and its files.
void ExpectPaperCheck(const std::string& out, nlohmann::json& c) {
  const fs::path dir(out);
  const CliResult check =
      RunStudyCli("check " + Quote(out) + " --long-runs 1 --fresh-runs 2 --long-time-cap 4 --json");
  ASSERT_EQ(check.code, 0) << check.err;
  c = Json(check.out);
  EXPECT_EQ(c["terrain"], "flat");
  EXPECT_EQ(c["main"]["runs"].size(), 3u);
  EXPECT_EQ(c["main"]["time_limit"], 15.0);
  EXPECT_EQ(c["long"]["runs"].size(), 1u);
  EXPECT_EQ(c["long"]["time_limit"], 4.0);  // the cap: a wandering gait's run still ends
  EXPECT_LE(c["long"]["runs"][0]["duration_s"].get<double>(), 4.0 + 1e-9);
  EXPECT_EQ(c["transfer"]["terrain"], "ramp");
  EXPECT_EQ(c["fresh"]["runs"].size(), 2u);
  EXPECT_EQ(c["fresh"]["time_limit"], 15.0);
  EXPECT_EQ(c["rows"].size(), 4u + 3 + 2 + 1);
  EXPECT_TRUE(fs::exists(dir / "check.md"));
  EXPECT_EQ(Json(ReadFile(dir / "check.json")), c);
  // The checked individual's 3-D replay, linked from check.md.
  EXPECT_EQ(c["view"], "view_best.html");
  EXPECT_NE(ReadFile(dir / "check.md").find("](view_best.html)"), std::string::npos);
  const std::string page = ReadFile(dir / "view_best.html");
  EXPECT_NE(page.find("<html"), std::string::npos);
  EXPECT_LT(page.size(), 5u << 20);
}

// long_runs.csv, what `study plot` draws Figure 13 from: the same runs as in check.json.
void ExpectLongRunsCsv(const fs::path& dir, const nlohmann::json& c) {
  const auto long_rows = Lines(ReadFile(dir / "long_runs.csv"));
  ASSERT_EQ(long_rows.size(), 2u);
  EXPECT_EQ(long_rows[0], "run,distance_m,duration_s,dx,dy,vx,fell,end_reason,score,seed");
  const auto cells = SplitCsvLine(long_rows[1]);
  ASSERT_EQ(cells.size(), 10u) << long_rows[1];
  const nlohmann::json& run = c["long"]["runs"][0];
  EXPECT_EQ(cells[0], "1");
  EXPECT_EQ(std::stod(cells[2]), run["duration_s"].get<double>());
  EXPECT_EQ(std::stod(cells[3]), run["dx"].get<double>());
  EXPECT_EQ(std::stod(cells[4]), run["dy"].get<double>());
  EXPECT_NEAR(std::stod(cells[1]), std::hypot(std::stod(cells[3]), std::stod(cells[4])), 1e-9);
  EXPECT_EQ(cells[6], run["fell"].get<bool>() ? "1" : "0");
  EXPECT_FALSE(cells[7].empty());  // why the run ended
}

// `check --set` judges the best under other settings and says so in its report.
void ExpectCheckUnderSettings(const std::string& out, const nlohmann::json& c) {
  const fs::path dir(out);
  EXPECT_TRUE(c["settings"].empty());
  const CliResult gait = RunStudyCli("check " + Quote(out) +
                                     " --long-runs 0 --fresh-runs 0 --json"
                                     " --set episode.start_pose=gait");
  ASSERT_EQ(gait.code, 0) << gait.err;
  const nlohmann::json g = Json(gait.out);
  EXPECT_EQ(g["settings"], nlohmann::json::array({"episode.start_pose=gait"}));
  EXPECT_NE(g["main"]["runs"][0]["dx"], c["main"]["runs"][0]["dx"]);
  EXPECT_NE(ReadFile(dir / "check.md").find("`episode.start_pose=gait`"), std::string::npos);
  const CliResult bad = RunStudyCli("check " + Quote(out) + " --set episode.start_pose=x");
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(Lines(bad.err).size(), 1u) << bad.err;
}

// `--rescored` checks the rescore pick; without one it is a one-line error.
void ExpectRescoredCheck(const std::string& out) {
  const fs::path dir(out);
  const std::string quick = " --long-runs 0 --fresh-runs 0 --json --rescored";
  const CliResult none = RunStudyCli("check " + Quote(out) + quick);
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.err.find("no best_rescored.yaml"), std::string::npos) << none.err;
  std::string pick = ReadFile(dir / "best.yaml");
  const size_t name = pick.find("name: ");
  ASSERT_NE(name, std::string::npos);
  pick.insert(name + 6, "the_pick_of_");
  WriteFile(dir / "best_rescored.yaml", pick);
  const CliResult rescored = RunStudyCli("check " + Quote(out) + quick);
  ASSERT_EQ(rescored.code, 0) << rescored.err;
  EXPECT_EQ(Json(rescored.out)["individual"].get<std::string>().rfind("the_pick_of_", 0), 0u);
}

// A two-individual walking study of 1 s episodes: its files, a replay that repeats the
// recorded best exactly, and the paper check.
TEST(StudyWalkingRunCliTest, TinyStudyReplayAndCheck) {
  TempDir tmp;
  const std::string config = tmp / "walk.yaml";
  WriteFile(config,
            "study: tiny_walk\nseed: 5\nthreads: 2\n"
            "problem:\n  type: walking\n  runs: 2\n  episode: {time_limit: 1.0}\n"
            "  noise: {target_stddev: 0.01}\n"
            "optimizer: {name: random, params: {batch_size: 3}}\n"
            "budget: {max_evaluations: 6}\n");
  const std::string out = tmp / "out";
  const CliResult r = RunStudyCli("run " + Quote(config) + " --out " + Quote(out));
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_NO_FATAL_FAILURE(ExpectTinyStudyFiles(out));
  const nlohmann::json summary = Json(ReadFile(fs::path(out) / "summary.json"));
  // Replaying the folder uses the best's own seed and settings: the same runs, noise included.
  const CliResult replay = RunStudyCli("replay " + Quote(out) + " --json");
  ASSERT_EQ(replay.code, 0) << replay.err;
  const nlohmann::json j = Json(replay.out);
  EXPECT_EQ(j["fitness"].get<double>(), summary["best"]["fitness"].get<double>());
  EXPECT_EQ(j["runs"], summary["best"]["runs"]);

  nlohmann::json c;
  ASSERT_NO_FATAL_FAILURE(ExpectPaperCheck(out, c));
  ASSERT_NO_FATAL_FAILURE(ExpectLongRunsCsv(out, c));
  ASSERT_NO_FATAL_FAILURE(ExpectCheckUnderSettings(out, c));
  ExpectRescoredCheck(out);
}

}  // namespace
}  // namespace walkopt::study_test
