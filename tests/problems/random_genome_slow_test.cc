#include <cstdlib>

#include "tests/problems/random_genomes.h"

namespace walkopt {
namespace {

// WALKOPT_RANDOM_GENOMES overrides the count (scripts/reliability --quick uses fewer).
int Count(int fallback) {
  const char* env = std::getenv("WALKOPT_RANDOM_GENOMES");
  return env ? std::atoi(env) : fallback;
}

TEST(RandomGenomeSlowTest, TenThousandGenomes) {
  const int count = Count(10000);
  const random_genomes::Tally t = random_genomes::Check(count, 77);
  random_genomes::Print("servo_solve: diagonal at 2 ms", t);
  EXPECT_EQ(t.evaluated, count);
  EXPECT_EQ(t.non_finite, count / 4);  // every NaN/inf genome reported
  EXPECT_EQ(t.blow_ups, 0);
}

// The default physics (the full servo solve at the default step) costs several times more per
// episode: a tenth as many genomes.
TEST(RandomGenomeSlowTest, OneThousandGenomesUnderTheDefaultPhysics) {
  const int count = Count(10000) / 10;
  const random_genomes::Tally t = random_genomes::Check(count, 78, random_genomes::kDefaultPhysics);
  random_genomes::Print("the default physics", t);
  EXPECT_EQ(t.evaluated, count);
  EXPECT_EQ(t.non_finite, count / 4);
  EXPECT_EQ(t.blow_ups, 0);
}

}  // namespace
}  // namespace walkopt
