// `study plot` on small synthetic results folders: the PNGs exist and are real images.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "study/run/csv_table.h"
#include "tests/study/study_test_util.h"

namespace walkopt::study_test {
namespace {

class PlotCliTest : public ::testing::Test {
 protected:
  void SetUp() override { fs::create_directories(dir_ / "results/trajectories"); }

  void Write(const std::string& name, const std::string& text) { WriteFile(dir_ / name, text); }

  // A walking-like study: 4 generations of 12 scores that improve, each generation's best
  // trajectory, two long runs, and two joint traces with the gait's shape.
  void WriteResults() {
    std::ostringstream evals, gens;
    evals << "index,generation,seed,T,A,fitness\n";
    gens << "generation,evaluations,best,mean,median,q1,q3,min,max,best_so_far,elapsed_s\n";
    int index = 0;
    for (int g = 1; g <= 4; ++g) {
      for (int i = 0; i < 12; ++i, ++index) {
        const double score = 20 * g + 3 * i + (i == 11 ? 60 : 0);  // one outlier a generation
        evals << index << "," << g << "," << 1000 + index << ",300,-0.5," << score << "\n";
      }
      gens << g << "," << 12 * g << "," << 20 * g + 93 << ",40,36,28,45,20,93,93,1.5\n";
    }
    Write("results/evaluations.csv", evals.str());
    Write("results/generations.csv", gens.str());
    Write("results/summary.json", R"({"problem": "walking", "optimizer": "ga"})");
    for (int g = 1; g <= 4; ++g) {
      std::ostringstream traj;
      traj << "t,x,y,z\n";
      for (int k = 0; k <= 60; ++k) {
        const double t = 0.25 * k;
        traj << t << "," << 0.1 * g * t << "," << -0.01 * g * t + 0.02 * std::sin(3 * t)
             << ",0.31\n";
      }
      Write("results/trajectories/gen_" + std::to_string(g) + ".csv", traj.str());
    }
    for (int r = 1; r <= 2; ++r) {
      std::ostringstream run;
      run << "t,x,y,z\n";
      for (int k = 0; k <= 100; ++k) {
        run << k << "," << 0.5 * k << "," << (r == 1 ? 1 : -1) * 0.0005 * k * k << ",0.31\n";
      }
      Write("results/long_run_" + std::to_string(r) + ".csv", run.str());
    }
    for (const auto& [name, amp] : {std::pair{"results/trace.csv", 1.0}, {"ramp.csv", 0.5}}) {
      std::ostringstream trace;
      trace << "time,LHipRoll,LHipPitch,LKneePitch,LAnklePitch,LShoulderPitch\n";
      for (int k = 0; k <= 200; ++k) {
        const double t = 0.025 * k, s = std::sin(2 * M_PI * t / 0.3);
        trace << t << "," << -0.01 * amp * s << "," << -0.2 - 0.8 * amp * s << ","
              << 0.6 + 3 * amp * std::max(0.0, s) << ",0," << 1.57 + 0.3 * s << "\n";
      }
      Write(name, trace.str());
    }
  }

  TempDir tmp_;
  const fs::path dir_ = tmp_.path();
};

TEST_F(PlotCliTest, DrawsFiguresElevenToFourteen) {
  WriteResults();
  const fs::path results = dir_ / "results";
  const CliResult o =
      RunStudyCli("plot " + results.string() + " --compare-trace " + (dir_ / "ramp.csv").string() +
                  " --trace-label plane --compare-label ramp");
  ASSERT_EQ(o.code, 0) << o.err;
  for (const char* png :
       {"fig11_scores.png", "fig12_trajectories.png", "fig13_long_runs.png", "fig14_joints.png"}) {
    EXPECT_TRUE(IsPng(results / "plots" / png)) << png;
    EXPECT_NE(o.out.find(png), std::string::npos) << o.out;
    // The gnuplot script stays beside the figure, so it can be edited and re-run.
    EXPECT_TRUE(fs::exists(results / "plots" / (fs::path(png).stem().string() + ".gp")));
  }
  // The outliers (one per generation) were found by the Tukey rule.
  std::ifstream outliers(results / "plots/fig11_outliers.dat");
  int lines = 0;
  for (std::string line; std::getline(outliers, line);) lines += !line.empty();
  EXPECT_EQ(lines, 4);
}

TEST_F(PlotCliTest, UsesGenerationsCsvWithoutEvaluationsAndHonoursOut) {
  WriteResults();
  fs::remove(dir_ / "results/evaluations.csv");
  fs::remove_all(dir_ / "results/trajectories");
  const fs::path out = dir_ / "figs";
  const CliResult o = RunStudyCli("plot " + (dir_ / "results").string() + " --out " + out.string() +
                                  " --joints LKneePitch,LHipPitch --t-from 1 --t-to 2");
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_TRUE(IsPng(out / "fig11_scores.png"));
  EXPECT_FALSE(fs::exists(out / "fig12_trajectories.png"));
  EXPECT_TRUE(IsPng(out / "fig14_joints.png"));
  std::ifstream gp(out / "fig11_scores.gp");
  const std::string script(std::istreambuf_iterator<char>(gp), {});
  EXPECT_NE(script.find("generations.csv"), std::string::npos);
}

// Figure 13 from `study check`'s long_runs.csv alone: one bar per run with the 50 m and
// 200 m marks; said plainly when the file is not there.
TEST_F(PlotCliTest, DrawsFigureThirteenFromLongRunsCsv) {
  Write("results/long_runs.csv",
        "run,distance_m,duration_s,dx,dy,vx,fell,end_reason,score,seed\n"
        "1,154.2,436,150.1,35.4,0.344,1,fall,0,11\n"
        "2,31.5,95,31,5.6,0.326,1,fall,0,12\n"
        "3,200.03,590,198.2,27,0.336,0,max_distance,0,13\n");
  const fs::path results = dir_ / "results";
  CliResult o = RunStudyCli("plot " + results.string());
  ASSERT_EQ(o.code, 0) << o.err;
  const fs::path png = results / "plots/fig13_long_distances.png";
  EXPECT_TRUE(IsPng(png));
  EXPECT_EQ(o.out, png.string() + "\n");
  EXPECT_EQ(o.err.find("skipped"), std::string::npos) << o.err;
  const auto data = Lines(ReadFile(results / "plots/fig13_long_distances.dat"));
  ASSERT_EQ(data.size(), 4u);  // a comment, then one row per run
  EXPECT_EQ(data[3], "3 200.03 0");
  const std::string script = ReadFile(results / "plots/fig13_long_distances.gp");
  EXPECT_NE(script.find("with boxes"), std::string::npos) << script;
  EXPECT_NE(script.find("50 with lines"), std::string::npos) << script;
  EXPECT_NE(script.find("200 with lines"), std::string::npos) << script;
  EXPECT_NE(script.find("2/3 past 50 m"), std::string::npos) << script;
  EXPECT_NE(script.find("1/3 reached 200 m"), std::string::npos) << script;

  fs::remove(results / "long_runs.csv");
  WriteResults();
  o = RunStudyCli("plot " + results.string());
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.err.find("study plot: skipped Figure 13 (distance reached by each long run): no " +
                       (results / "long_runs.csv").string()),
            std::string::npos)
      << o.err;
  EXPECT_EQ(o.out.find("fig13_long_distances.png"), std::string::npos) << o.out;

  Write("results/long_runs.csv", "run,distance\n1,20\n");
  o = RunStudyCli("plot " + results.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("long_runs.csv: no 'distance_m' column"), std::string::npos) << o.err;
}

TEST_F(PlotCliTest, BadInputIsExitTwoAndWritesNothing) {
  const std::string results = (dir_ / "results").string();
  CliResult o = RunStudyCli("plot " + results);
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("nothing to plot"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(dir_ / "results/plots"));

  o = RunStudyCli("plot " + (dir_ / "missing").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("no such directory"), std::string::npos) << o.err;

  WriteResults();
  o = RunStudyCli("plot " + results + " --joints LNoSuchJoint");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("no column 'LNoSuchJoint'"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(dir_ / "results/plots"));

  o = RunStudyCli("plot " + results + " --t-to abc");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("--t-to: expected a finite number"), std::string::npos) << o.err;

  Write("results/evaluations.csv", "index,generation,fitness\n0,1,12\n1,1,oops\n");
  o = RunStudyCli("plot " + results);
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("evaluations.csv: line 3: column 'fitness': expected a number, got 'oops'"),
            std::string::npos)
      << o.err;
  EXPECT_EQ(NewlineCount(o.err), 1) << o.err;
  EXPECT_FALSE(fs::exists(dir_ / "results/plots"));
}

TEST_F(PlotCliTest, MissingGnuplotIsAClearErrorBeforeAnyOutput) {
  WriteResults();
  const CliResult o =
      RunStudyCli("plot " + (dir_ / "results").string() + " --out " + (dir_ / "figs").string(),
                  "PATH=/nonexistent");
  EXPECT_EQ(o.code, 1);
  EXPECT_NE(o.err.find("gnuplot not found on PATH: install it with apt-get install gnuplot-nox"),
            std::string::npos)
      << o.err;
  EXPECT_FALSE(fs::exists(dir_ / "figs"));
}

TEST(PlotHelpersTest, CsvFieldsRoundTripThroughTheReader) {
  const TempDir tmp;
  const fs::path file = tmp.path() / "fields.csv";
  WriteFile(file, "a,b\n" + CsvField("x,y") + "," + CsvField("say \"hi\"") + "\n");
  const CsvTable t = ReadCsv(file.string());
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0][0], "x,y");
  EXPECT_EQ(t.rows[0][1], "say \"hi\"");
  EXPECT_EQ(t.Column("b"), 1);
  EXPECT_EQ(t.Column("c"), -1);
}

// Beside the figures, the best individual's 3-D replay: listed on stdout with the PNGs.
TEST_F(PlotCliTest, WritesTheBestIndividualsView) {
  WriteResults();
  fs::copy_file(std::string(WALKOPT_SOURCE_DIR) + "/configs/gaits/paper_table4_flat.yaml",
                dir_ / "results/best.yaml");
  const fs::path results = dir_ / "results";
  const CliResult o = RunStudyCli("plot " + results.string());
  ASSERT_EQ(o.code, 0) << o.err;
  const fs::path page = results / "view_best.html";
  EXPECT_NE(o.out.find(page.string() + "\n"), std::string::npos) << o.out;
  EXPECT_NE(ReadFile(page).find("<html"), std::string::npos);
  const CliResult none =
      RunStudyCli("plot " + results.string() + " --no-view --out " + (dir_ / "plots2").string());
  ASSERT_EQ(none.code, 0) << none.err;
  EXPECT_EQ(none.out.find("view_best.html"), std::string::npos) << none.out;
}

}  // namespace
}  // namespace walkopt::study_test

namespace walkopt::study_test {
namespace {

// A multi-objective study's folder: the front of its first and last generation and the
// hypervolume per generation, from the files `study run` wrote.
TEST(PlotFrontCliTest, DrawsTheParetoFrontAndItsHypervolume) {
  TempDir tmp;
  WriteFile(tmp.path() / "zdt1.yaml",
            "study: zdt1\nseed: 3\nproblem: {type: zdt1, dimension: 4}\n"
            "optimizer: {name: 'pagmo:nsga2', params: {population: 12}}\n"
            "budget: {max_evaluations: 120}\n");
  const std::string out = tmp / "out";
  const CliResult run = RunStudyCli("run " + Quote(tmp / "zdt1.yaml") + " --out " + Quote(out));
  ASSERT_EQ(run.code, 0) << run.err;
  const CliResult plot = RunStudyCli("plot " + Quote(out));
  ASSERT_EQ(plot.code, 0) << plot.err;
  EXPECT_NE(plot.out.find("pareto_front.png"), std::string::npos) << plot.out;
  EXPECT_TRUE(IsPng(fs::path(out) / "plots/pareto_front.png"));
  EXPECT_TRUE(IsPng(fs::path(out) / "plots/hypervolume.png"));
  // The scatter's data: generation 1's front and generation 10's, two objectives a row.
  const std::string last = ReadFile(fs::path(out) / "plots/pareto_last.dat");
  EXPECT_FALSE(last.empty());
  EXPECT_NE(ReadFile(fs::path(out) / "plots/pareto_front.gp").find("generation 10"),
            std::string::npos);
  EXPECT_EQ(Lines(ReadFile(fs::path(out) / "plots/hypervolume.dat")).size(), 10u);
}

}  // namespace
}  // namespace walkopt::study_test
