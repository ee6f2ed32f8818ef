#include "core/common/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace smartobj::core::common {
namespace {

TEST(Rng, SameSeedAndNameGiveSameSequence) {
  Rng a = Rng::stream(42, "radio.shadowing");
  Rng b = Rng::stream(42, "radio.shadowing");
  for (int i = 0; i < 100; ++i) ASSERT_EQ(a.next_u64(), b.next_u64());
}

TEST(Rng, DifferentNamesOrSeedsDiffer) {
  Rng a = Rng::stream(42, "radio.shadowing");
  Rng b = Rng::stream(42, "radio.fading");
  Rng c = Rng::stream(43, "radio.shadowing");
  const auto x = a.next_u64();
  EXPECT_NE(x, b.next_u64());
  EXPECT_NE(x, c.next_u64());
}

TEST(Rng, UniformAndNormalMomentsMatch) {
  Rng r(7);
  const int n = 200000;
  double su = 0, sn = 0, sn2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    const double z = r.normal();
    sn += z;
    sn2 += z * z;
  }
  EXPECT_NEAR(su / n, 0.5, 0.005);
  EXPECT_NEAR(sn / n, 0.0, 0.01);
  EXPECT_NEAR(sn2 / n, 1.0, 0.02);
}

TEST(Rng, UniformIntIsInRangeAndCoversIt) {
  Rng r(3);
  std::vector<int> counts(7, 0);
  for (int i = 0; i < 70000; ++i) {
    const auto k = r.uniform_int(7);
    ASSERT_LT(k, 7u);
    ++counts[k];
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 500);
}

TEST(Rng, ExponentialMeanIsInverseRate) {
  Rng r(11);
  double s = 0;
  for (int i = 0; i < 100000; ++i) s += r.exponential(4.0);
  EXPECT_NEAR(s / 100000, 0.25, 0.005);
}

}  // namespace
}  // namespace smartobj::core::common
