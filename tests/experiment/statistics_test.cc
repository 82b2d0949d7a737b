// The experiment's statistics against values computed by hand on small tables.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "steadymap/experiment/report.h"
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

TEST(Statistics, ClusterBootstrapResamplesWorldsFirst) {
  // Worlds A = {1, 1}, B = {3, 3, 3, 3}. Resampling worlds: AA (1/4) gives mean 1, BB (1/4) mean 3,
  // AB or BA (1/2) (2 + 12) / 6 = 7/3, whatever the runs drawn within; so the 2.5 % and 97.5 %
  // percentiles are 1 and 3. Resampling the six runs instead: the mean is 3 − k/3 with
  // k ~ Binomial(6, 1/3) ones, P(k ≥ 5) = 1.8 %, P(k ≥ 4) = 10 %, P(k = 0) = 8.8 %: [5/3, 3].
  const Interval worlds = cluster_bootstrap_mean_interval({{1.0, 1.0}, {3.0, 3.0, 3.0, 3.0}});
  EXPECT_DOUBLE_EQ(worlds.low, 1.0);
  EXPECT_DOUBLE_EQ(worlds.high, 3.0);
  const Interval runs = bootstrap_mean_interval({1.0, 1.0, 3.0, 3.0, 3.0, 3.0});
  EXPECT_NEAR(runs.low, 5.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(runs.high, 3.0);
  // Deterministic for a seed; empty worlds left out; nothing gives {0, 0}.
  const Interval again = cluster_bootstrap_mean_interval({{1.0, 1.0}, {}, {3.0, 3.0, 3.0, 3.0}});
  EXPECT_EQ(again.low, worlds.low);
  EXPECT_EQ(again.high, worlds.high);
  const Interval none = cluster_bootstrap_mean_interval({{}, {}});
  EXPECT_EQ(none.low, 0.0);
  EXPECT_EQ(none.high, 0.0);
}

TEST(Statistics, ComparisonOverWorldsOfATwoLevelTable) {
  // Three worlds × three pairs: world means −0.2, 0.1, −0.4; all nine pairs −1.5 / 9.
  // SD of the world means: deviations from −1/6 are −1/30, 8/30, −7/30, squares (1 + 64 + 49) / 900,
  // over n − 1 = 2: 114 / 1800. Two worlds better, one worse: p = 2 · (1 + 3) / 8, capped at 1.
  const WorldComparison w = compare_over_worlds({{-0.2, -0.1, -0.3}, {0.1, 0.2, 0.0}, {}, {-0.4, -0.5, -0.3}});
  EXPECT_EQ(w.worlds, 3u);
  EXPECT_EQ(w.pairs, 9u);
  EXPECT_NEAR(w.mean, -1.5 / 9.0, 1e-12);
  ASSERT_EQ(w.world_means.size(), 3u);
  EXPECT_NEAR(w.world_means[0], -0.2, 1e-12);
  EXPECT_NEAR(w.world_means[1], 0.1, 1e-12);
  EXPECT_NEAR(w.world_means[2], -0.4, 1e-12);
  EXPECT_NEAR(w.between_world_sd, std::sqrt(114.0 / 1800.0), 1e-12);
  EXPECT_NEAR(w.lowest, -0.4, 1e-12);
  EXPECT_NEAR(w.highest, 0.1, 1e-12);
  EXPECT_EQ(w.negative, 2u);
  EXPECT_EQ(w.positive, 1u);
  EXPECT_DOUBLE_EQ(w.p, 1.0);
  // The interval lies within the range of the pairs and holds the mean.
  EXPECT_LE(w.interval.low, w.mean);
  EXPECT_GE(w.interval.high, w.mean);
  EXPECT_GE(w.interval.low, -0.5);
  EXPECT_LE(w.interval.high, 0.2);
  // Six worlds all better: the sign test over worlds reaches 2 / 64.
  const WorldComparison six = compare_over_worlds({{-0.1}, {-0.2, -0.1}, {-0.3}, {-0.05}, {-0.2}, {-0.1, 0.1, -0.3}});
  EXPECT_EQ(six.negative, 6u);
  EXPECT_DOUBLE_EQ(six.p, 2.0 / 64.0);
  EXPECT_EQ(compare_over_worlds({{0.2}}).between_world_sd, 0.0);
}

TEST(Statistics, TableIiiAfterConvergenceOfAHandMadeTable) {
  // One world, baseline and static maps, method baseline, three localisation traversals (seeds
  // 1, 2, 3). Converged runs (tracking-phase ATE, convergence time): baseline map seeds 1, 2
  // (0.30 m, 4 s; 0.50 m, 6 s), static map seeds 1, 3 (0.20 m, 2 s; 0.40 m, 8 s). Per cell: 2 of 3
  // converged, median time 5 s, mean 0.40 / 0.30 m, variance 0.1² · 2 / 1 = 0.02; the bootstrap of
  // two values puts 1/4 on each alone: the interval is the two values. Finding 1 pairs seed 1 only
  // (both converged): 0.20 − 0.30 = −0.10 m.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Row {
    const char* map;
    std::uint64_t seed;
    bool converged;
    double after, time;
  };
  std::vector<RunResult> results;
  for (const Row& row : std::vector<Row>{{"baseline", 1, true, 0.30, 4}, {"baseline", 2, true, 0.50, 6}, {"baseline", 3, false, nan, 0},
                                         {"static", 1, true, 0.20, 2}, {"static", 2, false, nan, 0}, {"static", 3, true, 0.40, 8}}) {
    RunResult r;
    r.job.world = "w";
    r.job.localizer = "steadymap";
    r.job.map_traversal = "m";
    r.job.localization_traversal = "l" + std::to_string(row.seed);
    r.job.seed = row.seed;
    r.job.map_type = row.map;
    r.job.method = "baseline";
    r.job.reference = "truth.tum";
    r.job.reference_gt = "gt.tum";
    r.ate_rmse = r.ate_gt = 2.0;  // the whole run's
    r.converged = row.converged;
    r.convergence_time = row.time;
    r.ate_after_convergence = row.after;
    results.push_back(r);
  }
  const std::string md = statistics_report(results);
  const std::size_t at = md.find("### Profile `steadymap`, reference: truth after convergence");
  ASSERT_NE(at, std::string::npos) << md;
  const std::string section = md.substr(at);
  EXPECT_NE(section.find("| baseline | baseline | 2/3 | 5.0 (4.0 … 6.0) | 0.4000 | 0.0200 | [0.3000, 0.5000] |"), std::string::npos)
      << section;
  EXPECT_NE(section.find("| baseline | static | 2/3 | 5.0 (2.0 … 8.0) | 0.3000 | 0.0200 | [0.2000, 0.4000] |"), std::string::npos)
      << section;
  EXPECT_NE(section.find("| 1: static map helps | static map + baseline − baseline map + baseline | 1 | -0.1000 | [-0.1000, -0.1000] | 1 / 0 |"),
            std::string::npos)
      << section;
  // The whole-run table still counts every run.
  EXPECT_NE(md.find("| baseline | baseline | 3 | 2.0000 | 0.0000 | [2.0000, 2.0000] | 2/3 |"), std::string::npos) << md;
}

}  // namespace
}  // namespace steadymap
