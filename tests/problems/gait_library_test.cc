// The gait library: its individual files, its genome, and its switching on a course.
#include "problems/gait_library.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "env/walking_env.h"
#include "problems/individual.h"
#include "problems/walking_problem.h"

namespace walkopt {
namespace {

std::string Source(const std::string& path) { return std::string(WALKOPT_SOURCE_DIR) + "/" + path; }

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string file = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(file) << text;
  return file;
}

std::string LoadError(const std::string& text) {
  try {
    LoadIndividual(WriteFile("library_bad.yaml", text));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(GaitLibraryTest, ALibraryFileHoldsEachGaitsGenesUnderItsPrefix) {
  const Individual flat = LoadIndividual(Source("configs/gaits/cmaes_flat_coupled_many.yaml"));
  const Individual ramp = LoadIndividual(Source("configs/gaits/cmaes_ramp_pitch3.yaml"));
  const Individual lib = LoadIndividual(Source("configs/gaits/library_hill.yaml"));
  EXPECT_TRUE(GaitLibrary::IsLibrary(lib.genes));
  EXPECT_EQ(lib.genes.at("T"), flat.genes.at("T"));
  EXPECT_EQ(lib.genes.at("up.T"), ramp.genes.at("T"));
  EXPECT_EQ(lib.genes.at("down.Kp"), ramp.genes.at("Kp"));
  EXPECT_EQ(lib.genes.at("Sb"), 1.2);
  EXPECT_EQ(lib.genes.size(), WalkingGeneNames(lib.genes).size());
  // Saved and read back as plain genes, it is the same library.
  Individual copy = lib;
  copy.problem = YAML::Load("{type: walking}");
  const std::string file = (std::filesystem::temp_directory_path() / "library_copy.yaml").string();
  SaveIndividual(copy, file);
  EXPECT_EQ(LoadIndividual(file).genes, lib.genes);
}

TEST(GaitLibraryTest, BadLibrariesGetOneLineErrors) {
  const std::string flat = Source("configs/gaits/cmaes_flat_coupled_many.yaml");
  EXPECT_NE(LoadError("library: {up: " + flat + "}")
                .find("library.flat: a gait library needs its flat gait"),
            std::string::npos);
  EXPECT_NE(LoadError("library: {flat: " + flat + "}")
                .find("library.up: a gait library needs an up or a down gait"),
            std::string::npos);
  EXPECT_NE(LoadError("library: {flat: " + flat + ", up: nowhere.yaml}").find("library.up:"),
            std::string::npos);
  EXPECT_NE(LoadError("library: {flat: " + flat + ", up: " + flat + ", switch: {Sx: 1}}")
                .find("library.switch.Sx: unknown key"),
            std::string::npos);
  for (const std::string& text : {"library: {up: " + flat + "}", "library: {flat: " + flat + "}"}) {
    EXPECT_EQ(LoadError(text).find('\n'), std::string::npos);
  }
}

TEST(GaitLibraryTest, AProblemsLibraryGenomeFreesTheSwitchingGenes) {
  const YAML::Node node = YAML::Load(
      "{type: walking, library: {flat: configs/gaits/cmaes_flat_coupled_many.yaml, up: "
      "configs/gaits/cmaes_ramp_pitch3.yaml}, genome: [{name: Su, lower: 0, upper: 0.1}, "
      "{name: up.Kp, lower: -1, upper: 0}]}");
  const auto problem = WalkingProblem::FromConfig(ConfigReader(node, "c.yaml", "problem"));
  EXPECT_EQ(problem->VariableNames(), (std::vector<std::string>{"up.Kp", "Su"}));
  const auto genes = problem->NamedGenes({-0.5, 0.07});
  EXPECT_EQ(genes.at("Su"), 0.07);
  EXPECT_EQ(genes.at("up.Kp"), -0.5);
  EXPECT_EQ(genes.count("down.T"), 0u);
}

// The library senses a slope from its stance foot, never from its x: on the hill course (flat
// 2 m, then 5 degrees up) it takes the up gait within a metre of the slope's foot; on flat
// ground it never switches.
TEST(GaitLibraryTest, SensesTheUphillAndNothingOnFlatGround) {
  const Individual lib = LoadIndividual(Source("configs/gaits/library_hill.yaml"));
  const auto hill =
      WalkingProblem::FromConfig(ConfigReader(lib.problem, "library_hill", "problem"));
  const RunRecord climb = hill->RunEpisode(lib.genes, WalkingProblem::RunSeed(7, 0));
  ASSERT_FALSE(climb.switches.empty());
  EXPECT_EQ(climb.switches[0].gait, "up");
  EXPECT_GT(climb.switches[0].x, 2.0);
  EXPECT_LT(climb.switches[0].x, 3.0);
  EXPECT_GT(climb.switches[0].slope, 0.044);  // past the up threshold Su
  YAML::Node flat_problem = YAML::Clone(lib.problem);
  flat_problem["terrain"] = YAML::Load("{type: course, segments: [{length: 6}]}");
  flat_problem["episode"]["time_limit"] = 8.0;
  const auto flat = WalkingProblem::FromConfig(ConfigReader(flat_problem, "flat", "problem"));
  for (int run = 0; run < 2; ++run) {
    const RunRecord walk = flat->RunEpisode(lib.genes, WalkingProblem::RunSeed(7, run));
    EXPECT_TRUE(walk.switches.empty()) << walk.switches[0].gait << " at " << walk.switches[0].x;
    EXPECT_GT(walk.along, 3.0);  // the flat record walks on, > 0.4 m/s
  }
}

}  // namespace
}  // namespace walkopt
