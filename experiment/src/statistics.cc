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

}  // namespace steadymap
