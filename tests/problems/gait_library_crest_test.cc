// The gait library's crest genes (St, Sl, Ss): their defaults switch as before, and each makes
// the library leave its up gait sooner when the sensed slope falls as over a crest.
#include <gtest/gtest.h>

#include <stdexcept>

#include "problems/gait_library.h"
#include "tests/problems/gait_library_walk.h"

namespace walkopt {
namespace {

// Sensed slope (rad, > 0 uphill) at time t: flat for 4 s, 0.09 uphill for 4 s, then a steady
// fall to -0.09 over 2 s (the foot rolling over a crest into a descent), and held there.
double Slope(double t) {
  if (t < 4) return 0;
  if (t < 8) return 0.09;
  return std::max(-0.09, 0.09 - 0.09 * (t - 8));
}

// When the library left its up gait (the first switch from up), or -1.
double LeftUp(const LibraryWalk& w) {
  const GaitLibrary::Switch* left = FirstSwitchFromUp(w);
  return left ? left->time : -1;
}

TEST(GaitLibraryCrestTest, DefaultsSwitchAsBefore) {
  std::map<std::string, double> genes = CourseRecordGenes();
  const LibraryWalk implicit = FeedSlope(genes, Slope);
  genes["St"] = 0;
  genes["Sl"] = 0;
  genes["Ss"] = 1;
  const LibraryWalk explicit_defaults = FeedSlope(genes, Slope);
  EXPECT_EQ(implicit.targets, explicit_defaults.targets);
  ASSERT_GE(implicit.switches.size(), 2u);
  EXPECT_EQ(implicit.switches[0].to, GaitLibrary::kUp);
  EXPECT_GT(implicit.switches[0].time, 4.0);
  EXPECT_GT(LeftUp(implicit), 8.0);
}

TEST(GaitLibraryCrestTest, EachCrestGeneLeavesTheUpGaitSooner) {
  const std::map<std::string, double> base = CourseRecordGenes();
  const double before = LeftUp(FeedSlope(base, Slope));
  ASSERT_GT(before, 8.0);
  for (const auto& [gene, value] :
       std::vector<std::pair<std::string, double>>{{"St", 2.0}, {"Sl", 1.0}}) {
    std::map<std::string, double> genes = base;
    genes[gene] = value;
    const LibraryWalk w = FeedSlope(genes, Slope);
    const double left = LeftUp(w);
    EXPECT_GT(left, 8.0) << gene;  // not before the reading falls
    EXPECT_LT(left, before - 0.1) << gene << " " << left << " vs " << before;
  }
  // Ss 0 reads the cycle after a blend: the switch to up comes no later, and it still climbs.
  std::map<std::string, double> genes = base;
  genes["Ss"] = 0;
  const LibraryWalk w = FeedSlope(genes, Slope);
  ASSERT_FALSE(w.switches.empty());
  EXPECT_EQ(w.switches[0].to, GaitLibrary::kUp);
  EXPECT_LE(LeftUp(w), before);
}

TEST(GaitLibraryCrestTest, NegativeCrestGenesAreRefused) {
  for (const char* gene : {"St", "Sl", "Ss"}) {
    std::map<std::string, double> genes = CourseRecordGenes();
    genes[gene] = -1;
    EXPECT_THROW(GaitLibrary(genes, kLibraryTick), std::invalid_argument) << gene;
  }
}

}  // namespace
}  // namespace walkopt
