// Statistics of the experiment's runs (statistics.h).
#include "steadymap/experiment/statistics.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace steadymap {

SampleSummary summarize(const std::vector<double>& v) {
  SampleSummary s;
  s.n = v.size();
  if (v.empty()) return s;
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  for (double x : v) s.variance += (x - s.mean) * (x - s.mean);
  s.variance = v.size() > 1 ? s.variance / static_cast<double>(v.size() - 1) : 0.0;
  return s;
}

Interval bootstrap_mean_interval(const std::vector<double>& v, double level, std::size_t resamples, std::uint64_t seed) {
  if (v.empty() || resamples == 0) return {};
  std::mt19937_64 rng(seed);
  const std::size_t n = v.size();
  std::vector<double> means(resamples);
  for (double& m : means) {
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double u = std::generate_canonical<double, 53>(rng);
      sum += v[std::min(n - 1, static_cast<std::size_t>(u * static_cast<double>(n)))];
    }
    m = sum / static_cast<double>(n);
  }
  std::sort(means.begin(), means.end());
  const double alpha = 1.0 - level, last = static_cast<double>(resamples - 1);
  const auto low = static_cast<std::size_t>(std::floor(0.5 * alpha * last));
  const auto high = static_cast<std::size_t>(std::ceil((1.0 - 0.5 * alpha) * last));
  return {means[low], means[std::min(high, resamples - 1)]};
}

double sign_test_p(std::size_t positive, std::size_t negative) {
  const std::size_t n = positive + negative;
  if (n == 0) return 1.0;
  const std::size_t k = std::min(positive, negative);
  // Σ_{i ≤ k} C(n, i) / 2ⁿ: the binomial coefficients by C(n, i+1) = C(n, i)·(n − i)/(i + 1), exact
  // in double for small n (hand-computable tables give exact p); in logarithms beyond 1000 pairs.
  double tail = 0.0;
  if (n <= 1000) {
    double c = 1.0;
    for (std::size_t i = 0; i <= k; ++i) {
      tail += c;
      c = c * static_cast<double>(n - i) / static_cast<double>(i + 1);
    }
    tail = std::ldexp(tail, -static_cast<int>(n));
  } else {
    for (std::size_t i = 0; i <= k; ++i) {
      const double log_c = std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0);
      tail += std::exp(log_c - static_cast<double>(n) * std::log(2.0));
    }
  }
  return std::min(1.0, 2.0 * tail);
}

PairedComparison compare_paired(const std::vector<double>& d) {
  PairedComparison c;
  c.pairs = d.size();
  c.mean = summarize(d).mean;
  c.interval = bootstrap_mean_interval(d);
  for (double x : d) c.positive += x > 0.0, c.negative += x < 0.0;
  c.p = sign_test_p(c.positive, c.negative);
  return c;
}

namespace {

std::size_t draw_index(std::mt19937_64& rng, std::size_t n) {
  const double u = std::generate_canonical<double, 53>(rng);
  return std::min(n - 1, static_cast<std::size_t>(u * static_cast<double>(n)));
}

Interval percentile_bounds(std::vector<double> means, double level) {
  std::sort(means.begin(), means.end());
  const std::size_t b = means.size();
  const double alpha = 1.0 - level, last = static_cast<double>(b - 1);
  const auto low = static_cast<std::size_t>(std::floor(0.5 * alpha * last));
  const auto high = static_cast<std::size_t>(std::ceil((1.0 - 0.5 * alpha) * last));
  return {means[low], means[std::min(high, b - 1)]};
}

}  // namespace

Interval cluster_bootstrap_mean_interval(const std::vector<std::vector<double>>& all_groups, double level, std::size_t resamples,
                                         std::uint64_t seed) {
  std::vector<const std::vector<double>*> groups;
  for (const std::vector<double>& g : all_groups) {
    if (!g.empty()) groups.push_back(&g);
  }
  if (groups.empty() || resamples == 0) return {};
  std::mt19937_64 rng(seed);
  std::vector<double> means(resamples);
  for (double& m : means) {
    double sum = 0.0;
    std::size_t count = 0;
    for (std::size_t k = 0; k < groups.size(); ++k) {
      const std::vector<double>& g = *groups[draw_index(rng, groups.size())];
      for (std::size_t i = 0; i < g.size(); ++i) sum += g[draw_index(rng, g.size())];
      count += g.size();
    }
    m = sum / static_cast<double>(count);
  }
  return percentile_bounds(std::move(means), level);
}

WorldComparison compare_over_worlds(const std::vector<std::vector<double>>& by_world) {
  WorldComparison c;
  std::vector<double> all;
  for (const std::vector<double>& d : by_world) {
    if (d.empty()) continue;
    all.insert(all.end(), d.begin(), d.end());
    c.world_means.push_back(summarize(d).mean);
  }
  c.worlds = c.world_means.size();
  c.pairs = all.size();
  if (c.worlds == 0) return c;
  c.mean = summarize(all).mean;
  c.interval = cluster_bootstrap_mean_interval(by_world);
  c.between_world_sd = std::sqrt(summarize(c.world_means).variance);
  c.lowest = *std::min_element(c.world_means.begin(), c.world_means.end());
  c.highest = *std::max_element(c.world_means.begin(), c.world_means.end());
  for (double m : c.world_means) c.positive += m > 0.0, c.negative += m < 0.0;
  c.p = sign_test_p(c.positive, c.negative);
  return c;
}

}  // namespace steadymap
