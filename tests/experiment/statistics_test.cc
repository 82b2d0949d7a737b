// The experiment's statistics against values computed by hand on small tables.
#include <gtest/gtest.h>

#include "steadymap/experiment/statistics.h"

namespace steadymap {
namespace {

TEST(Statistics, SummaryIsTheMeanAndTheSampleVariance) {
  // {1, 2, 3, 6}: mean 3, squared deviations 4 + 1 + 0 + 9 = 14, over n − 1 = 3.
  const SampleSummary s = summarize({1.0, 2.0, 3.0, 6.0});
  EXPECT_EQ(s.n, 4u);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.variance, 14.0 / 3.0);
  EXPECT_EQ(summarize({2.5}).variance, 0.0);
  EXPECT_EQ(summarize({}).n, 0u);
}

TEST(Statistics, BootstrapIntervalMatchesTheExactBootstrapDistribution) {
  // {1, 2, 3}: the 27 equally likely resamples have sums 3..9 with counts 1, 3, 6, 7, 6, 3, 1, so
  // the resampled mean is 1 with probability 1/27 = 3.7 % and 3 with 3.7 %: the 2.5 % and 97.5 %
  // percentiles are 1 and 3 (10000 resamples: ~370 ± 19 of each, the rank 250 / 9749 lie inside).
  const Interval a = bootstrap_mean_interval({1.0, 2.0, 3.0});
  EXPECT_DOUBLE_EQ(a.low, 1.0);
  EXPECT_DOUBLE_EQ(a.high, 3.0);
  // {0, 0, 0, 1}: the mean is k/4 with k ~ Binomial(4, 1/4): P(0) = 31.6 %, P(≤ 1/2) = 94.9 %,
  // P(≤ 3/4) = 99.6 %: the percentiles are 0 and 0.75.
  const Interval b = bootstrap_mean_interval({0.0, 0.0, 0.0, 1.0});
  EXPECT_DOUBLE_EQ(b.low, 0.0);
  EXPECT_DOUBLE_EQ(b.high, 0.75);
  // One value or equal values: a point; the same seed: the same interval.
  const Interval c = bootstrap_mean_interval({4.0});
  EXPECT_EQ(c.low, 4.0);
  EXPECT_EQ(c.high, 4.0);
  const Interval d1 = bootstrap_mean_interval({0.3, 1.7, 0.2, 0.9}), d2 = bootstrap_mean_interval({0.3, 1.7, 0.2, 0.9});
  EXPECT_EQ(d1.low, d2.low);
  EXPECT_EQ(d1.high, d2.high);
}

TEST(Statistics, SignTestIsTheExactTwoSidedBinomial) {
  EXPECT_DOUBLE_EQ(sign_test_p(5, 0), 2.0 / 32.0);        // 2 · (1/2)^5
  EXPECT_DOUBLE_EQ(sign_test_p(5, 1), 2.0 * 7.0 / 64.0);  // 2 · (1 + 6) / 2^6
  EXPECT_DOUBLE_EQ(sign_test_p(1, 5), 2.0 * 7.0 / 64.0);
  EXPECT_DOUBLE_EQ(sign_test_p(2, 2), 1.0);                // 2 · 11/16 capped at 1
  EXPECT_DOUBLE_EQ(sign_test_p(0, 0), 1.0);
  EXPECT_NEAR(sign_test_p(8, 2), 2.0 * (1.0 + 10.0 + 45.0) / 1024.0, 1e-12);  // 0.109375
}

TEST(Statistics, PairedComparisonOfASmallTable) {
  // Static map − baseline map of one method on three traversals × two worlds; one tie.
  const PairedComparison c = compare_paired({-0.2, -0.1, -0.3, 0.0, -0.4, 0.1});
  EXPECT_EQ(c.pairs, 6u);
  EXPECT_EQ(c.positive, 1u);
  EXPECT_EQ(c.negative, 4u);
  EXPECT_NEAR(c.mean, -0.9 / 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.p, 2.0 * 6.0 / 32.0);  // ties dropped: n = 5, k = 1: 2 · (1 + 5) / 2^5
  EXPECT_LE(c.interval.low, c.mean);
  EXPECT_GE(c.interval.high, c.mean);
  EXPECT_GE(c.interval.low, -0.4);
  EXPECT_LE(c.interval.high, 0.1);
}

}  // namespace
}  // namespace steadymap
