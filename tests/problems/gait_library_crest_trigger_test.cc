// The gait library's crest trigger (Sw, Sk, Sg, Sj): off by default, and when on it leaves the up
// gait within a cycle of the per-tick reading's fall, for the gait Sg names, over Sj.
#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>

#include "problems/gait_library.h"
#include "tests/problems/gait_library_walk.h"

namespace walkopt {
namespace {

// Sensed slope (rad, > 0 uphill): flat for 4 s, 0.09 uphill for 4 s, then a fall to -0.09
// over 0.5 s (the foot rolling over a crest straight into a descent), held there.
double Crest(double t) {
  if (t < 4) return 0;
  if (t < 8) return 0.09;
  return std::max(-0.09, 0.09 - 0.36 * (t - 8));
}

// Flat for 4 s, then a 0.09 descent: no up gait on the way.
double Descent(double t) { return t < 4 ? 0 : -0.09; }

// The up gait reads the slope plus its flat-ground reading.
LibraryWalk Feed(const std::map<std::string, double>& genes,
                 const std::function<double(double)>& slope = Crest) {
  return FeedSlope(genes, slope, genes.at("Zu"));
}

std::map<std::string, double> WithTrigger(double target) {
  std::map<std::string, double> genes = CourseRecordGenes();
  genes["Sw"] = 10;
  genes["Sk"] = 0;
  genes["Sg"] = target;
  genes["Sj"] = 0.1;
  return genes;
}

TEST(GaitLibraryCrestTriggerTest, OffByDefault) {
  std::map<std::string, double> genes = CourseRecordGenes();
  const LibraryWalk implicit = Feed(genes);
  genes["Sw"] = 0;
  genes["Sk"] = 0.03;
  genes["Sg"] = 1;
  genes["Sj"] = 0.05;
  const LibraryWalk off = Feed(genes);
  EXPECT_EQ(implicit.targets, off.targets);
  ASSERT_EQ(implicit.switches.size(), off.switches.size());
  ASSERT_NE(FirstSwitchFromUp(implicit), nullptr);
  EXPECT_GT(FirstSwitchFromUp(implicit)->time, 8.5);
}

TEST(GaitLibraryCrestTriggerTest, LeavesTheUpGaitAsTheWindowedReadingFalls) {
  const LibraryWalk before = Feed(CourseRecordGenes());
  for (double target : {0.0, 1.0}) {
    const LibraryWalk w = Feed(WithTrigger(target));
    const GaitLibrary::Switch* left = FirstSwitchFromUp(w);
    ASSERT_NE(left, nullptr);
    // The slope crosses 0 at 8.25 s; a 10-tick mean of it crosses 0.1125 s later.
    EXPECT_GT(left->time, 8.3);
    EXPECT_LT(left->time, 8.45);
    EXPECT_LT(left->time, FirstSwitchFromUp(before)->time - 0.1);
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
  const LibraryWalk fast = Feed(genes);
  genes["Sj"] = 0.5;
  const LibraryWalk slow = Feed(genes);
  const GaitLibrary::Switch* left = FirstSwitchFromUp(fast);
  ASSERT_NE(left, nullptr);
  ASSERT_DOUBLE_EQ(left->time, FirstSwitchFromUp(slow)->time);
  const size_t k = static_cast<size_t>(std::lround(left->time / kLibraryTick));
  for (size_t i = 0; i < k; ++i) ASSERT_EQ(fast.targets[i], slow.targets[i]) << i;
  EXPECT_NE(fast.targets[k + 1], slow.targets[k + 1]);
}

TEST(GaitLibraryCrestTriggerTest, OnlyTheUpGaitIsLeftByIt) {
  const LibraryWalk plain = Feed(CourseRecordGenes(), Descent);
  const LibraryWalk trigger = Feed(WithTrigger(1), Descent);
  EXPECT_EQ(plain.targets, trigger.targets);
  ASSERT_FALSE(plain.switches.empty());
  EXPECT_EQ(plain.switches[0].to, GaitLibrary::kDown);
}

TEST(GaitLibraryCrestTriggerTest, NegativeGenesAreRefused) {
  for (const char* gene : {"Sw", "Sk", "Sg", "Sj"}) {
    std::map<std::string, double> genes = WithTrigger(0);
    genes[gene] = -1;
    EXPECT_THROW(GaitLibrary(genes, kLibraryTick), std::invalid_argument) << gene;
  }
}

}  // namespace
}  // namespace walkopt
