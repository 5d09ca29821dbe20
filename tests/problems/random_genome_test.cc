#include "tests/problems/random_genomes.h"

namespace walkopt {
namespace {

// A few dozen genomes in the default suite; random_genome_slow_test.cc runs 10,000.
TEST(RandomGenomeTest, FarOutsideTheBoxIsFiniteDataNotACrash) {
  const random_genomes::Tally t = random_genomes::Check(40, 2024);
  EXPECT_EQ(t.evaluated, 40);
  EXPECT_EQ(t.errors, 10);  // the NaN/inf genomes, reported as data
}

}  // namespace
}  // namespace walkopt
