#include "steadymap/formats/core/rng.h"

#include <cmath>

#include <gtest/gtest.h>

namespace steadymap {
namespace {

TEST(Rng, SplitMix64MatchesTheReferenceSequence) {
  // SplitMix64 seeded with 0 (Vigna's reference splitmix64.c): 0xe220a8397b1dcdaf, 0x6e789e6aa1b965f4, ...
  EXPECT_EQ(splitmix64(0), 0xe220a8397b1dcdafull);
  EXPECT_EQ(splitmix64(0x9E3779B97F4A7C15ull), 0x6e789e6aa1b965f4ull);
}

TEST(Rng, StreamSeedMixesEachIdInTurn) {
  EXPECT_EQ(stream_seed(5), splitmix64(5));
  EXPECT_EQ(stream_seed(5, 7, 9), splitmix64(splitmix64(splitmix64(5) ^ 7) ^ 9));
  EXPECT_NE(stream_seed(5, 7, 9), stream_seed(5, 9, 7));
}

TEST(Rng, StreamRngIsSplitMix64FromTheStreamSeed) {
  StreamRng rng(0);  // state splitmix64(0); the stream continues from there
  const std::uint64_t s = splitmix64(0);
  EXPECT_EQ(rng.next(), splitmix64(s));
  EXPECT_EQ(rng.next(), splitmix64(s + 0x9E3779B97F4A7C15ull));
}

TEST(Rng, UnitIntervalsUseTheTop53Bits) {
  EXPECT_EQ(unit_interval(0), 0.0);
  EXPECT_EQ(unit_interval(~0ull), 1.0 - 0x1.0p-53);
  EXPECT_EQ(unit_interval_open_low(0), 0x1.0p-53);
  EXPECT_EQ(unit_interval_open_low(~0ull), 1.0);
}

TEST(Rng, BoxMullerKnownAnswer) {
  // u1 = e^-1/2 gives radius 1; u2 = 1/8 gives the angle π/4.
  const auto [a, b] = box_muller(std::exp(-0.5), 0.125);
  EXPECT_NEAR(a, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(b, std::sqrt(0.5), 1e-15);
}

TEST(Rng, NormalsHaveUnitVariance) {
  StreamRng rng(42, 1, 2);
  const int n = 200000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal();
    sum += x, sum2 += x * x;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 0.01);  // 4.5 standard errors
  EXPECT_NEAR(var, 1.0, 0.015);
}

}  // namespace
}  // namespace steadymap
