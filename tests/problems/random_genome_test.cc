#include "tests/problems/random_genomes.h"

namespace walkopt {
namespace {

// A few dozen genomes in the default suite, under the cheap physics of the 10,000-genome run
// and under the default physics; random_genome_slow_test.cc runs 10,000 and 1,000.
TEST(RandomGenomeTest, FarOutsideTheBoxIsFiniteDataNotACrash) {
  const random_genomes::Tally t = random_genomes::Check(40, 2024);
  random_genomes::Print("servo_solve: diagonal at 2 ms", t);
  EXPECT_EQ(t.evaluated, 40);
  // The 10 NaN/inf genomes and genomes the gait cannot run (far outside the box: a negative
  // period...), each reported in `error`; the rest walked or fell, none blew up.
  EXPECT_EQ(t.non_finite, 10);
  EXPECT_GE(t.errors, 10);
  EXPECT_LT(t.errors, 40);
  EXPECT_EQ(t.blow_ups, 0);
}

TEST(RandomGenomeTest, UnderTheDefaultPhysicsToo) {
  const random_genomes::Tally t = random_genomes::Check(20, 2025, random_genomes::kDefaultPhysics);
  random_genomes::Print("the default physics", t);
  EXPECT_EQ(t.evaluated, 20);
  EXPECT_EQ(t.non_finite, 5);
  EXPECT_LT(t.errors, 20);
  EXPECT_EQ(t.blow_ups, 0);
}

}  // namespace
}  // namespace walkopt
