#pragma once
// Statistics of the experiment's runs, pure functions: the cell summaries of
// Table III, a percentile bootstrap confidence interval of a mean, the paired comparisons of
// the paper's findings with an exact two-sided sign test, and the same comparisons over worlds
// (a cluster bootstrap that resamples worlds, then runs within them; the per-world means' spread
// and a sign test over them): runs of one world share that world, so when an effect varies between
// worlds the run-level interval is too narrow for a claim about worlds in general.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace steadymap {

/// Mean and sample variance (n − 1, as the paper's Table III; 0 for n < 2).
struct SampleSummary {
  std::size_t n = 0;
  double mean = 0.0, variance = 0.0;
};
SampleSummary summarize(const std::vector<double>& values);

struct Interval {
  double low = 0.0, high = 0.0;
};

/// The bootstrap of the reports: kBootstrapResamples resamples, seed kBootstrapSeed, 95 %.
constexpr std::size_t kBootstrapResamples = 10000;
constexpr std::uint64_t kBootstrapSeed = 17;
constexpr double kConfidenceLevel = 0.95;

/// Percentile bootstrap interval of the mean: `resamples` resamples of the values with
/// replacement (indices from std::mt19937_64(seed), value = index of ⌊u·n⌋ with u from
/// std::generate_canonical), their means sorted, the bounds at ranks ⌊α/2·(B−1)⌋ and
/// ⌈(1−α/2)·(B−1)⌉ (α = 1 − level). Deterministic for a seed; an empty input gives {0, 0}.
Interval bootstrap_mean_interval(const std::vector<double>& values, double level = kConfidenceLevel,
                                 std::size_t resamples = kBootstrapResamples, std::uint64_t seed = kBootstrapSeed);

/// Exact two-sided sign test: of the non-zero differences, `positive` above and `negative` below
/// zero; p = min(1, 2·P[X ≤ min(positive, negative)]) with X ~ Binomial(positive + negative, ½).
/// 1 when there is no non-zero difference.
double sign_test_p(std::size_t positive, std::size_t negative);

/// A paired comparison a − b over pairs (same world, traversals and seed): the differences' mean,
/// its bootstrap interval, the signs and the sign test.
struct PairedComparison {
  std::size_t pairs = 0, positive = 0, negative = 0;
  double mean = 0.0;
  Interval interval;
  double p = 1.0;
};
PairedComparison compare_paired(const std::vector<double>& differences);

/// Two-level percentile bootstrap of the mean of all values: each resample draws as many groups
/// as there are, with replacement, then within each drawn group as many of its values, with
/// replacement, and takes the mean of everything drawn (indices as in bootstrap_mean_interval, one
/// std::mt19937_64(seed) stream: the group, then its values). Bounds at the same ranks. Empty
/// groups are left out; no values give {0, 0}.
Interval cluster_bootstrap_mean_interval(const std::vector<std::vector<double>>& groups, double level = kConfidenceLevel,
                                         std::size_t resamples = kBootstrapResamples, std::uint64_t seed = kBootstrapSeed);

/// Paired differences a − b grouped by world (one vector per world, empty ones left out): the mean
/// over all pairs and its cluster-bootstrap interval, each world's mean, their sample standard
/// deviation (the between-world spread; 0 for one world) and range, and the exact sign test over
/// the world means.
struct WorldComparison {
  std::size_t worlds = 0, pairs = 0;
  double mean = 0.0;
  Interval interval;               ///< cluster_bootstrap_mean_interval
  std::vector<double> world_means;  ///< in the order given
  double between_world_sd = 0.0, lowest = 0.0, highest = 0.0;
  std::size_t positive = 0, negative = 0;  ///< worlds whose mean is above / below 0
  double p = 1.0;                          ///< sign_test_p(positive, negative)
};
WorldComparison compare_over_worlds(const std::vector<std::vector<double>>& by_world);

}  // namespace steadymap
