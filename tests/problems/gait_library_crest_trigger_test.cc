// The gait library's crest trigger (Sw, Sk, Sg, Sj): off by default, and when on it leaves the up
// gait within a cycle of the per-tick reading's fall, for the gait Sg names, over Sj.
#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>

#include "problems/gait_library.h"
#include "problems/individual.h"

namespace walkopt {
namespace {

constexpr double kTick = 0.025;

std::map<std::string, double> LibraryGenes() {
  return LoadIndividual(std::string(WALKOPT_SOURCE_DIR) +
                        "/configs/gaits/cmaes_library_hill_noise.yaml")
      .genes;
}

// Sensed slope (rad, > 0 uphill): flat for 4 s, 0.09 uphill for 4 s, then a fall to -0.09
// over 0.5 s (the foot rolling over a crest straight into a descent), held there.
double Crest(double t) {
  if (t < 4) return 0;
  if (t < 8) return 0.09;
  return std::max(-0.09, 0.09 - 0.36 * (t - 8));
}

// Flat for 4 s, then a 0.09 descent: no up gait on the way.
double Descent(double t) { return t < 4 ? 0 : -0.09; }

struct Walk {
  std::vector<GaitLibrary::Switch> switches;
  std::vector<std::vector<double>> targets;
};

Walk Feed(const std::map<std::string, double>& genes,
          const std::function<double(double)>& slope = Crest) {
  GaitLibrary library(genes, kTick);
  const double zu = genes.at("Zu");
  Walk walk;
  for (int k = 0; k < 600; ++k) {
    GaitSenses s;
    s.stance = true;
    // What the up gait reads is the slope plus its flat-ground reading.
    s.stance_foot_pitch = -(slope(k * kTick) + zu);
    walk.targets.push_back(library.NextTargets(s));
  }
  walk.switches = library.switches();
  return walk;
}

const GaitLibrary::Switch* LeftUp(const Walk& w) {
  for (const GaitLibrary::Switch& s : w.switches) {
    if (s.from == GaitLibrary::kUp) return &s;
  }
  return nullptr;
}

std::map<std::string, double> WithTrigger(double target) {
  std::map<std::string, double> genes = LibraryGenes();
  genes["Sw"] = 10;
  genes["Sk"] = 0;
  genes["Sg"] = target;
  genes["Sj"] = 0.1;
  return genes;
}

TEST(GaitLibraryCrestTriggerTest, OffByDefault) {
  std::map<std::string, double> genes = LibraryGenes();
  const Walk implicit = Feed(genes);
  genes["Sw"] = 0;
  genes["Sk"] = 0.03;
  genes["Sg"] = 1;
  genes["Sj"] = 0.05;
  const Walk off = Feed(genes);
  EXPECT_EQ(implicit.targets, off.targets);
  ASSERT_EQ(implicit.switches.size(), off.switches.size());
  ASSERT_NE(LeftUp(implicit), nullptr);
  EXPECT_GT(LeftUp(implicit)->time, 8.5);
}

TEST(GaitLibraryCrestTriggerTest, LeavesTheUpGaitAsTheWindowedReadingFalls) {
  const Walk before = Feed(LibraryGenes());
  for (double target : {0.0, 1.0}) {
    const Walk w = Feed(WithTrigger(target));
    const GaitLibrary::Switch* left = LeftUp(w);
    ASSERT_NE(left, nullptr);
    // The slope crosses 0 at 8.25 s; a 10-tick mean of it crosses 0.1125 s later.
    EXPECT_GT(left->time, 8.3);
    EXPECT_LT(left->time, 8.45);
    EXPECT_LT(left->time, LeftUp(before)->time - 0.1);
    EXPECT_EQ(left->to, target < 0.5 ? GaitLibrary::kFlat : GaitLibrary::kDown);
    EXPECT_LT(left->slope, 0.0);
    EXPECT_GT(left->slope, -0.03);
    // The climb is walked as before: the same switch up.
    EXPECT_EQ(w.switches[0].to, GaitLibrary::kUp);
    EXPECT_DOUBLE_EQ(w.switches[0].time, before.switches[0].time);
  }
}

TEST(GaitLibraryCrestTriggerTest, ItsBlendIsSj) {
  std::map<std::string, double> genes = WithTrigger(0);
  const Walk fast = Feed(genes);
  genes["Sj"] = 0.5;
  const Walk slow = Feed(genes);
  const GaitLibrary::Switch* left = LeftUp(fast);
  ASSERT_NE(left, nullptr);
  ASSERT_DOUBLE_EQ(left->time, LeftUp(slow)->time);
  const size_t k = static_cast<size_t>(std::lround(left->time / kTick));
  for (size_t i = 0; i < k; ++i) ASSERT_EQ(fast.targets[i], slow.targets[i]) << i;
  EXPECT_NE(fast.targets[k + 1], slow.targets[k + 1]);
}

TEST(GaitLibraryCrestTriggerTest, OnlyTheUpGaitIsLeftByIt) {
  const Walk plain = Feed(LibraryGenes(), Descent);
  const Walk trigger = Feed(WithTrigger(1), Descent);
  EXPECT_EQ(plain.targets, trigger.targets);
  ASSERT_FALSE(plain.switches.empty());
  EXPECT_EQ(plain.switches[0].to, GaitLibrary::kDown);
}

TEST(GaitLibraryCrestTriggerTest, NegativeGenesAreRefused) {
  for (const char* gene : {"Sw", "Sk", "Sg", "Sj"}) {
    std::map<std::string, double> genes = WithTrigger(0);
    genes[gene] = -1;
    EXPECT_THROW(GaitLibrary(genes, kTick), std::invalid_argument) << gene;
  }
}

}  // namespace
}  // namespace walkopt
