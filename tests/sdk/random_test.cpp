#include <cmath>

#include <gtest/gtest.h>

#include "skillforge/random.hpp"

using skillforge::Random;

TEST(Random, SameSeedSameSequence) {
  Random a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const auto x = a.next();
    EXPECT_EQ(x, b.next());
    differs = differs || x != c.next();
  }
  EXPECT_TRUE(differs);
}

// Old seeds must keep repeating old runs: this sequence may never change. These are the
// reference xoshiro256** outputs for a state seeded by SplitMix64 from 1.
TEST(Random, SequenceIsFrozen) {
  Random r(1);
  EXPECT_EQ(r.next(), 0xb3f2af6d0fc710c5ULL);
  EXPECT_EQ(r.next(), 0x853b559647364ceaULL);
  EXPECT_EQ(r.next(), 0x92f89756082a4514ULL);
}

TEST(Random, UniformStaysInRangeWithTheRightMean) {
  Random r(7);
  double sum = 0;
  for (int i = 0; i < 100000; ++i) {
    const double u = r.uniform(-2.0, 3.0);
    ASSERT_GE(u, -2.0);
    ASSERT_LT(u, 3.0);
    sum += u;
  }
  EXPECT_NEAR(sum / 100000, 0.5, 0.02);
}

TEST(Random, NormalHasUnitVariance) {
  Random r(9);
  double sum = 0, squares = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double z = r.normal();
    sum += z;
    squares += z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(squares / n, 1.0, 0.015);
}
