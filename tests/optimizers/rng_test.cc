#include "optimizers/rng.h"

#include <gtest/gtest.h>

namespace walkopt {
namespace {

TEST(RngTest, SaveAndLoadResumesTheSameStream) {
  Rng a(42);
  for (int i = 0; i < 10; ++i) a.Normal();
  Rng b;
  b.Load(a.Save());
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.Normal(), b.Normal());
}

TEST(RngTest, UniformStaysInRange) {
  Rng r(1);
  for (int i = 0; i < 10000; ++i) {
    const double u = r.Uniform(-2.0, 3.0);
    EXPECT_GE(u, -2.0);
    EXPECT_LT(u, 3.0);
    const int64_t k = r.UniformInt(0, 4);
    EXPECT_GE(k, 0);
    EXPECT_LE(k, 4);
  }
}

TEST(RngTest, DerivedSeedsDifferPerIndex) {
  EXPECT_NE(DeriveSeed(100, 0), DeriveSeed(100, 1));
  EXPECT_EQ(DeriveSeed(100, 7), DeriveSeed(100, 7));
  EXPECT_NE(DeriveSeed(100, 0), DeriveSeed(101, 0));
}

}  // namespace
}  // namespace walkopt
