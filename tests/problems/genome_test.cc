#include "problems/genome.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "tests/problems/config_error_of.h"

namespace walkopt {
namespace {

GenomeSpec FromYaml(const std::string& yaml) {
  return GenomeSpec::FromConfig(ConfigReader(YAML::Load(yaml), "cfg.yaml"), "genome");
}

// The one-line ConfigError message FromConfig gives for `yaml`, or "" if it does not throw.
std::string ErrorOf(const std::string& yaml) {
  return ConfigErrorOf([&] { FromYaml(yaml); });
}

const GeneSpec& Gene(const GenomeSpec& spec, const std::string& name) {
  for (const auto& g : spec.genes()) {
    if (g.name == name) return g;
  }
  throw std::out_of_range(name);
}

TEST(GenomeSpecTest, PaperDefaultHasTheAuthorsFreeGenesInOrder) {
  const GenomeSpec spec = GenomeSpec::PaperDefault();
  EXPECT_EQ(spec.FreeNames(),
            (std::vector<std::string>{"T", "A", "B", "Oc", "C", "Oj", "tj", "Dp", "Dn", "E"}));
  EXPECT_EQ(spec.FreeCount(), 10);
  EXPECT_EQ(spec.FreeLower(),
            (std::vector<double>{200, -1.0, -0.4, -0.5, 0.2, 0.0, 0.0, 0.0, 0.0, 0.0}));
  EXPECT_EQ(spec.FreeUpper(),
            (std::vector<double>{600, -0.2, 0.0, 0.0, 3.1, 2.0, 0.5, 1.0, 1.0, 0.5}));
  ASSERT_EQ(spec.genes().size(), 26u);
  EXPECT_EQ(*Gene(spec, "th").fixed, 0.0);
  EXPECT_EQ(*Gene(spec, "Os").fixed, 1.57);
  EXPECT_EQ(*Gene(spec, "ts").fixed, 0.0);
  EXPECT_EQ(*Gene(spec, "Or").fixed, 0.0);
  EXPECT_EQ(*Gene(spec, "Cb").fixed, 0.0);
  EXPECT_EQ(*Gene(spec, "Eb").fixed, 0.0);
  EXPECT_EQ(*Gene(spec, "Ky").fixed, 0.0);  // beyond the paper: heading loop, off
  EXPECT_EQ(*Gene(spec, "Kp").fixed, 0.0);  // beyond the paper: pitch loop, off
  EXPECT_EQ(*Gene(spec, "Kd").fixed, 0.0);  // ... and its rate term, off
  EXPECT_EQ(*Gene(spec, "Kr").fixed, 0.0);  // ... and the roll rate's
  EXPECT_EQ(*Gene(spec, "Kl").fixed, 0.0);
  for (const auto& g : spec.genes()) EXPECT_FALSE(g.description.empty()) << g.name;
  EXPECT_NE(Gene(spec, "ts").description.find("0.5"), std::string::npos);
}

TEST(GenomeSpecTest, AbsentKeyGivesPaperDefault) {
  const GenomeSpec spec = FromYaml("other: 1");
  EXPECT_EQ(spec.FreeNames(), GenomeSpec::PaperDefault().FreeNames());
  EXPECT_EQ(spec.FreeLower(), GenomeSpec::PaperDefault().FreeLower());
}

TEST(GenomeSpecTest, EntriesOverrideFixAndFreeGenes) {
  const GenomeSpec spec = FromYaml(R"(
genome:
  - {name: T, lower: 250, upper: 400}
  - {name: C, upper: 3.5}
  - {name: E, fixed: 0}
  - {name: ts, lower: 0, upper: 0.5, description: "shoulder phase, free"}
  - {name: Os, fixed: 1.4}
)");
  EXPECT_EQ(spec.FreeNames(),
            (std::vector<std::string>{"T", "A", "B", "Oc", "C", "Oj", "tj", "Dp", "Dn", "ts"}));
  EXPECT_EQ(Gene(spec, "T").lower, 250);
  EXPECT_EQ(Gene(spec, "T").upper, 400);
  EXPECT_EQ(Gene(spec, "C").lower, 0.2);  // kept
  EXPECT_EQ(Gene(spec, "C").upper, 3.5);
  EXPECT_EQ(*Gene(spec, "E").fixed, 0.0);
  EXPECT_FALSE(Gene(spec, "ts").fixed.has_value());
  EXPECT_EQ(Gene(spec, "ts").upper, 0.5);
  EXPECT_EQ(Gene(spec, "ts").description, "shoulder phase, free");
  EXPECT_EQ(*Gene(spec, "Os").fixed, 1.4);
}

TEST(GenomeSpecTest, ExpandFillsFixedGenesAndCompressInverts) {
  const GenomeSpec spec = GenomeSpec::PaperDefault();
  const std::vector<double> free = {300, -0.5, -0.1, -0.2, 1.5, 0.6, 0.1, 0.3, 0.2, 0.05};
  const auto genes = spec.Expand(free);
  ASSERT_EQ(genes.size(), 26u);
  EXPECT_EQ(genes.at("T"), 300);
  EXPECT_EQ(genes.at("E"), 0.05);
  EXPECT_EQ(genes.at("Os"), 1.57);
  EXPECT_EQ(genes.at("Eb"), 0.0);
  EXPECT_EQ(spec.Compress(genes), free);
  EXPECT_THROW(spec.Expand({1, 2, 3}), std::invalid_argument);
  auto partial = genes;
  partial.erase("Dn");
  EXPECT_THROW(spec.Compress(partial), std::invalid_argument);
}

TEST(GenomeSpecTest, ConfigErrorsNameFileAndKeyPath) {
  EXPECT_EQ(ErrorOf("genome: [{name: T}, {name: Tt}]"),
            "cfg.yaml: genome[1].name: unknown gene 'Tt' (did you mean 'T'?)");
  EXPECT_EQ(ErrorOf("genome: [{name: T}, {name: A, lower: 0.5, upper: 0.1}]"),
            "cfg.yaml: genome[1].lower: lower bound 0.5 is above upper bound 0.1");
  EXPECT_EQ(ErrorOf("genome: [{name: A, lower: 0}]"),
            "cfg.yaml: genome[0].lower: lower bound 0 is above upper bound -0.2");
  EXPECT_EQ(ErrorOf("genome: [{name: T, fixed: 300, lower: 200}]"),
            "cfg.yaml: genome[0].lower: a gene takes either 'fixed' or bounds, not both");
  EXPECT_EQ(ErrorOf("genome: [{name: ts, lower: 0}]"),
            "cfg.yaml: genome[0].upper: freeing fixed gene 'ts' needs both lower and upper");
  EXPECT_EQ(ErrorOf("genome: [T]"),
            "cfg.yaml: genome[0]: expected a mapping like {name: T, lower: 200, upper: 600}");
  EXPECT_EQ(ErrorOf("genome: {name: T}"), "cfg.yaml: genome: expected a list of gene entries");
  EXPECT_EQ(ErrorOf("genome: [{name: T, lowr: 1}]"),
            "cfg.yaml: genome[0].lowr: unknown key (did you mean 'lower'?)");
  EXPECT_EQ(ErrorOf("genome: [{lower: 1}]"), "cfg.yaml: genome[0].name: required key is missing");
  EXPECT_EQ(ErrorOf("genome: [{name: E, fixed: abc}]"),
            "cfg.yaml: genome[0].fixed: expected a number, got 'abc'");
  EXPECT_EQ(ErrorOf("genome: [{name: T, lower: 300}, {name: T, upper: 500}]"),
            "cfg.yaml: genome[1].name: gene 'T' is already set by genome[0]");
}

TEST(GenomeSpecTest, NestedKeyPathIncludesParent) {
  const ConfigReader root(YAML::Load("problem: {genome: [{name: B, upper: -0.5}]}"), "s.yaml");
  try {
    GenomeSpec::FromConfig(root.Child("problem"), "genome");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "s.yaml: problem.genome[0].upper: lower bound -0.4 is above upper "
                 "bound -0.5");
  }
}

TEST(GenomeSpecTest, GenomeKeyCountsAsRead) {
  const ConfigReader root(YAML::Load("genome: [{name: T, lower: 210}]"), "cfg.yaml");
  GenomeSpec::FromConfig(root, "genome");
  EXPECT_NO_THROW(root.CheckNoUnknownKeys());
}

}  // namespace
}  // namespace walkopt
