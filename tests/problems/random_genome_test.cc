#include "tests/problems/random_genomes.h"

namespace walkopt {
namespace {

// A few dozen genomes in the default suite; random_genome_slow_test.cc runs 10,000.
TEST(RandomGenomeTest, FarOutsideTheBoxIsFiniteDataNotACrash) {
  const random_genomes::Tally t = random_genomes::Check(40, 2024);
  EXPECT_EQ(t.evaluated, 40);
  // The 10 NaN/inf genomes and genomes the gait cannot run (far outside the box: a negative
  // period...), each reported in `error`; the rest walked or fell.
  EXPECT_GE(t.errors, 10);
  EXPECT_LT(t.errors, 40);
}

}  // namespace
}  // namespace walkopt
