#include "problems/individual.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "base/config_reader.h"
#include "problems/genome.h"
#include "problems/sinusoid_gait.h"

namespace walkopt {
namespace {

namespace fs = std::filesystem;

class IndividualTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("individual_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& text) {
    const std::string file = (dir_ / "ind.yaml").string();
    std::ofstream(file) << text;
    return file;
  }

  // The ConfigError message of loading `text`, with the file name replaced by FILE.
  std::string ErrorOf(const std::string& text) {
    const std::string file = Write(text);
    try {
      LoadIndividual(file);
    } catch (const ConfigError& e) {
      std::string msg = e.what();
      if (msg.rfind(file, 0) == 0) msg = "FILE" + msg.substr(file.size());
      return msg;
    }
    return "";
  }

  fs::path dir_;
};

std::map<std::string, double> AllGenes() {
  auto genes = GenomeSpec::PaperDefault().Expand(
      {295, -0.872, -0.117, -0.211, 3.29, 0.622, 0.171, 0.357, 0.307, -0.0128});
  genes["Or"] = 1.0 / 3.0;  // needs all 17 digits to round-trip
  return genes;
}

const char kGenesYaml[] =
    "genes: {T: 295, A: -0.872, B: -0.117, Oc: -0.211, C: 3.29, Oj: 0.622, tj: 0.171, "
    "Dp: 0.357, Dn: 0.307, E: -0.0128, th: 0, Os: 1.57, ts: 0, Or: 0, Cb: 0, Eb: 0}\n";

TEST_F(IndividualTest, RoundTripsExactly) {
  Individual ind;
  ind.name = "best";
  ind.source = "study x: generation 7";
  ind.fitness = 123.456;
  ind.genes = AllGenes();
  ind.problem = YAML::Load("{type: walking, terrain: {type: ramp, ramp_angle_deg: 5}}");
  const std::string file = (dir_ / "best.yaml").string();
  SaveIndividual(ind, file);
  EXPECT_FALSE(fs::exists(file + ".tmp"));

  const Individual back = LoadIndividual(file);
  EXPECT_EQ(back.name, "best");
  EXPECT_EQ(back.source, "study x: generation 7");
  ASSERT_TRUE(back.fitness.has_value());
  EXPECT_EQ(*back.fitness, 123.456);
  EXPECT_EQ(back.genes, ind.genes);
  EXPECT_EQ(back.problem["type"].as<std::string>(), "walking");
  EXPECT_EQ(back.problem["terrain"]["ramp_angle_deg"].as<double>(), 5.0);

  // Short numbers stay short; the genome's order is kept.
  std::stringstream text;
  text << std::ifstream(file).rdbuf();
  EXPECT_NE(text.str().find("A: -0.872\n"), std::string::npos) << text.str();
  EXPECT_LT(text.str().find("T: 295"), text.str().find("A: -0.872"));

  // Saving again over the file replaces it.
  ind.fitness.reset();
  ind.problem = YAML::Node();
  SaveIndividual(ind, file);
  const Individual again = LoadIndividual(file);
  EXPECT_FALSE(again.fitness.has_value());
  EXPECT_TRUE(again.problem.IsNull() || !again.problem.IsDefined());
}

TEST_F(IndividualTest, SaveRefusesWhatLoadWouldRefuse) {
  Individual ind;
  ind.genes = AllGenes();
  ind.genes["T"] = std::nan("");
  const std::string file = (dir_ / "bad.yaml").string();
  EXPECT_THROW(SaveIndividual(ind, file), std::invalid_argument);
  ind.genes = AllGenes();
  ind.genes.erase("Eb");
  EXPECT_THROW(SaveIndividual(ind, file), std::invalid_argument);
  ind.genes = AllGenes();
  ind.genes["Q"] = 1;
  EXPECT_THROW(SaveIndividual(ind, file), std::invalid_argument);
  EXPECT_FALSE(fs::exists(file));
  EXPECT_THROW(SaveIndividual(Individual{"n", "", std::nullopt, AllGenes(), YAML::Node()},
                              (dir_ / "no_such_dir" / "x.yaml").string()),
               std::runtime_error);
}

TEST_F(IndividualTest, TestFunctionIndividualsKeepTheirVariableNames) {
  // A study's best.yaml for a test function: genes x0, x1, ..., no gait genes.
  Individual ind;
  ind.name = "sphere_best";
  ind.genes = {{"x0", 0.5}, {"x1", -2}, {"x10", 1e-9}};
  const std::string file = (dir_ / "sphere.yaml").string();
  SaveIndividual(ind, file);
  Individual back = LoadIndividual(file);
  EXPECT_EQ(back.genes, ind.genes);
  ind.problem = YAML::Load("{type: sphere, dimension: 11}");
  SaveIndividual(ind, file);
  back = LoadIndividual(file);
  EXPECT_EQ(back.genes, ind.genes);
  EXPECT_EQ(back.problem["dimension"].as<int>(), 11);
  // Declared walking, the same genes are refused.
  ind.problem = YAML::Load("{type: walking}");
  EXPECT_THROW(SaveIndividual(ind, file), std::invalid_argument);
}

TEST_F(IndividualTest, NameDefaultsToFileStem) {
  const Individual ind = LoadIndividual(Write(kGenesYaml));
  EXPECT_EQ(ind.name, "ind");
  EXPECT_EQ(ind.source, "");
  EXPECT_EQ(ind.genes.at("E"), -0.0128);
  // Written before the heading gene existed: read as the open-loop gait it always was.
  EXPECT_EQ(ind.genes.at("Ky"), 0.0);
  EXPECT_EQ(ind.genes.at("Kl"), 0.0);
  // And before the pitch loop: no pitch loop.
  EXPECT_EQ(ind.genes.at("Kp"), 0.0);
  EXPECT_EQ(ind.genes.at("Pr"), 0.0);
}

TEST_F(IndividualTest, LoadErrorsNameFileAndKey) {
  EXPECT_EQ(ErrorOf("name: x\n"), "FILE: genes: required mapping of gene name to value is missing");
  EXPECT_EQ(ErrorOf("genes: [1, 2]\n"), "FILE: genes: expected a mapping, got a list");
  EXPECT_EQ(ErrorOf(std::string(kGenesYaml) + "fitnes: 3\n"),
            "FILE: fitnes: unknown key (did you mean 'fitness'?)");
  EXPECT_EQ(ErrorOf(std::string(kGenesYaml) + "fitness: high\n"),
            "FILE: fitness: expected a number, got 'high'");
  EXPECT_EQ(ErrorOf(std::string(kGenesYaml) + "problem: walking\n"),
            "FILE: problem: expected a mapping of problem settings");
  EXPECT_EQ(ErrorOf("genes: {T: fast}\n"), "FILE: genes.T: expected a number, got 'fast'");
  EXPECT_EQ(ErrorOf("genes: {T: 1, Tx: 1}\n"), "FILE: genes.Tx: unknown gene (did you mean 'T'?)");
  EXPECT_EQ(ErrorOf("problem: {type: walking}\ngenes: {speed: 1}\n"),
            "FILE: genes.speed: unknown gene");
  EXPECT_EQ(ErrorOf("genes: {}\n"), "FILE: genes: no genes");
  EXPECT_EQ(ErrorOf("genes: {T: 295}\n"), "FILE: genes.A: gene is missing (files list every gene)");
  EXPECT_EQ(ErrorOf("genes: {T: 295\n"), "FILE: line 2: end of map flow not found");
  const std::string missing = (dir_ / "missing.yaml").string();
  try {
    LoadIndividual(missing);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": cannot open file: No such file or directory");
  }
}

std::string Config(const std::string& name) {
  return std::string(WALKOPT_SOURCE_DIR) + "/configs/individuals/" + name;
}

TEST(PaperIndividualsTest, Table4FlatLoads) {
  const Individual ind = LoadIndividual(Config("paper_table4_flat.yaml"));
  EXPECT_EQ(ind.name, "paper_table4_flat");
  EXPECT_NE(ind.source.find("Table 4"), std::string::npos);
  EXPECT_EQ(GenomeSpec::PaperDefault().Compress(ind.genes),
            (std::vector<double>{295, -0.872, -0.117, -0.211, 3.29, 0.622, 0.171, 0.357, 0.307,
                                 -0.0128}));
  EXPECT_EQ(ind.genes.at("Os"), 1.57);
  EXPECT_EQ(ind.genes.at("ts"), 0.0);
  EXPECT_EQ(ind.problem["type"].as<std::string>(), "walking");
  EXPECT_EQ(ind.problem["terrain"]["type"].as<std::string>(), "flat");
  SinusoidGait gait(ind.genes, 0.025);  // a complete gene set for the gait
  EXPECT_NEAR(gait.NextTargets()[1], -0.211, 1e-12);
}

TEST(PaperIndividualsTest, Table6RampLoads) {
  const Individual ind = LoadIndividual(Config("paper_table6_ramp.yaml"));
  EXPECT_EQ(ind.name, "paper_table6_ramp");
  EXPECT_EQ(
      GenomeSpec::PaperDefault().Compress(ind.genes),
      (std::vector<double>{235, -0.675, -0.222, -0.176, 1.29, 0.572, 0.127, 0.463, 0.709, -0.136}));
  EXPECT_EQ(ind.problem["terrain"]["type"].as<std::string>(), "ramp");
  EXPECT_EQ(ind.problem["terrain"]["ramp_angle_deg"].as<double>(), 5.0);
  EXPECT_NO_THROW(SinusoidGait(ind.genes, 0.025));
}

}  // namespace
}  // namespace walkopt
