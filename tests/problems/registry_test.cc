#include "problems/registry.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "problems/noisy_problem.h"
#include "tests/problems/config_error_of.h"

namespace walkopt {
namespace {

std::unique_ptr<Problem> FromYaml(const std::string& yaml) {
  const ConfigReader root(YAML::Load(yaml), "s.yaml");
  return MakeProblem(root.Child("problem"));
}

std::string ErrorOf(const std::string& yaml) {
  return ConfigErrorOf([&] { FromYaml(yaml); });
}

TEST(RegistryTest, TestProblemNames) {
  EXPECT_EQ(TestProblemNames(),
            (std::vector<std::string>{"sphere", "ellipsoid", "rosenbrock", "rastrigin", "ackley",
                                      "griewank", "schwefel", "styblinski_tang"}));
}

TEST(RegistryTest, MakeTestProblemPlainAndNoisy) {
  auto plain = MakeTestProblem("rosenbrock", 4);
  EXPECT_EQ(plain->Name(), "rosenbrock");
  EXPECT_EQ(plain->Dimension(), 4);
  EXPECT_EQ(plain->Evaluate({0, 0, 0, 0}, 1).fitness, 3.0);
  auto noisy = MakeTestProblem("rosenbrock", 4, 0.5);
  EXPECT_EQ(noisy->Name(), "rosenbrock_noisy");
  EXPECT_EQ(noisy->Evaluate({0, 0, 0, 0}, 1).fitness, 3.0 + 0.5 * NoisyProblem::StandardNormal(1));
  try {
    MakeTestProblem("sphre", 2);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("styblinski_tang"), std::string::npos) << e.what();
  }
  EXPECT_THROW(MakeTestProblem("sphere", 0), std::invalid_argument);
  EXPECT_THROW(MakeTestProblem("sphere", 2, -0.1), std::invalid_argument);
}

TEST(RegistryTest, MakeProblemReadsTestFunctionConfig) {
  auto p = FromYaml("problem: {type: rastrigin, dimension: 3}");
  EXPECT_EQ(p->Name(), "rastrigin");
  EXPECT_EQ(p->Dimension(), 3);
  EXPECT_EQ(p->Evaluate({0, 0, 0}, 9).fitness, 0.0);
  auto noisy = FromYaml("problem: {type: sphere, dimension: 2, noise_stddev: 0.25}");
  EXPECT_EQ(noisy->Name(), "sphere_noisy");
  EXPECT_EQ(noisy->Evaluate({1, 1}, 4).fitness, 2.0 + 0.25 * NoisyProblem::StandardNormal(4));
  EXPECT_EQ(FromYaml("problem: {type: ackley}")->Dimension(),
            10);  // default dimension
  EXPECT_EQ(FromYaml("problem: {type: sphere, noise_stddev: 0}")->Name(), "sphere");
}

TEST(RegistryTest, MakeProblemConfigErrors) {
  EXPECT_EQ(ErrorOf("problem: {dimension: 3}"), "s.yaml: problem.type: required key is missing");
  EXPECT_EQ(ErrorOf("problem: {type: rosenbrok}"),
            "s.yaml: problem.type: unknown problem type 'rosenbrok' (did you "
            "mean 'rosenbrock'?); "
            "known: walking, sphere, ellipsoid, rosenbrock, rastrigin, ackley, "
            "griewank, "
            "schwefel, styblinski_tang, zdt1, zdt2, zdt3, dtlz2");
  EXPECT_EQ(ErrorOf("problem: {type: sphere, dimension: 0}"),
            "s.yaml: problem.dimension: must be between 1 and 1000000, got 0");
  EXPECT_EQ(ErrorOf("problem: {type: sphere, dimension: ten}"),
            "s.yaml: problem.dimension: expected an integer, got 'ten'");
  EXPECT_EQ(ErrorOf("problem: {type: sphere, noise_stddev: -1.5}"),
            "s.yaml: problem.noise_stddev: must be >= 0, got -1.5");
  EXPECT_EQ(ErrorOf("problem: {type: sphere, dimenson: 3}"),
            "s.yaml: problem.dimenson: unknown key (did you mean 'dimension'?)");
}

TEST(RegistryTest, MakeProblemBuildsTheWalkingProblem) {
  auto p = FromYaml("problem: {type: walking, genome: [{name: E, fixed: 0}]}");
  EXPECT_EQ(p->Name(), "walking");
  EXPECT_EQ(p->sense(), Sense::kMaximize);
  EXPECT_EQ(p->Dimension(), 9);
  EXPECT_EQ(p->VariableNames(),
            (std::vector<std::string>{"T", "A", "B", "Oc", "C", "Oj", "tj", "Dp", "Dn"}));
  EXPECT_EQ(p->Lower()[0], 200);
  // The genome's own errors reach the caller with their key path.
  EXPECT_EQ(ErrorOf("problem: {type: walking, genome: [{name: Ee, fixed: 0}]}"),
            "s.yaml: problem.genome[0].name: unknown gene 'Ee' (did you mean 'E'?)");
}

}  // namespace
}  // namespace walkopt
