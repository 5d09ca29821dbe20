#include <cstdlib>
#include <iostream>

#include "tests/problems/random_genomes.h"

namespace walkopt {
namespace {

// WALKOPT_RANDOM_GENOMES overrides the count (scripts/reliability --quick uses fewer).
TEST(RandomGenomeSlowTest, TenThousandGenomes) {
  const char* env = std::getenv("WALKOPT_RANDOM_GENOMES");
  const int count = env ? std::atoi(env) : 10000;
  const random_genomes::Tally t = random_genomes::Check(count, 77);
  std::cout << t.evaluated << " genomes: " << t.errors << " reported errors, " << t.falls
            << " falls, " << t.blow_ups << " blow-ups\n";
  EXPECT_EQ(t.evaluated, count);
}

}  // namespace
}  // namespace walkopt
