#pragma once
// Deterministic random numbers. Every work item (the town, a day, a traversal, a scan, an actor)
// gets its own stream derived by hashing the seed with the item's ids (formats/core/rng.h), so the
// files never depend on the thread count or on the order in which workers pick up scans. The
// simulator's generator is xoshiro256** seeded by splitmix64, written out instead of std::
// distributions, whose output differs between standard libraries.
#include <cmath>
#include <cstdint>

#include "steadymap/formats/core/rng.h"

namespace steadymap::sim {

/// The seed of the stream of one work item: (seed, a, b, c) hashed (formats/core/rng.h).
constexpr std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0, std::uint64_t c = 0) {
  return steadymap::stream_seed(seed, a, b, c);
}

/// A uniform number in [0, 1) from a hash of ids: for per-ray decisions that must not consume a stream.
constexpr double hash_uniform(std::uint64_t a, std::uint64_t b, std::uint64_t c = 0) {
  return unit_interval(stream_seed(a, b, c));
}

/// Stream ids of the work items (the `a` argument of stream_seed).
enum StreamId : std::uint64_t {
  kTownStream = 1,
  kDayStream = 2,
  kTraversalStream = 3,
  kScanStream = 4,
  kNavStream = 5,
  kTrafficStream = 6,
  kBendStream = 7,  ///< the town's street bend (its own stream: the grid town is the same with and without)
};

/// xoshiro256** seeded by splitmix64.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) {
    for (auto& s : s_) s = seed = splitmix64(seed);
  }
  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  /// Uniform in [0, 1).
  double uniform() { return unit_interval(next()); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [0, n).
  int index(int n) { return static_cast<int>(uniform() * n); }
  bool bernoulli(double p) { return uniform() < p; }
  /// Standard normal (Marsaglia's polar method; the second value of each pair is kept).
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u, v, s;
    do {
      u = 2.0 * uniform() - 1.0;
      v = 2.0 * uniform() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double f = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * f;
    has_spare_ = true;
    return u * f;
  }
  double normal(double mean, double sigma) { return mean + sigma * normal(); }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace steadymap::sim
