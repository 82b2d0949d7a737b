#pragma once
// The project's random numbers, written once. Every work item (a particle at a step, a traversal, a
// scan) draws from a stream that is a pure function of the seed and the item's ids, so results never
// depend on the thread count or on the order in which workers pick up items. SplitMix64 (Steele,
// Lea and Flood 2014) mixes the ids and generates a stream; normals come from Box–Muller. Both are
// written out here instead of std:: distributions, whose output differs between standard libraries.
#include <cmath>
#include <cstdint>
#include <utility>

namespace steadymap {

inline constexpr double kTwoPi = 6.283185307179586;

/// SplitMix64's output function of state x (the state advanced by the golden gamma, then mixed).
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// The seed of the stream of one work item: splitmix64 of the seed, then of it xor each id in turn.
constexpr std::uint64_t stream_seed(std::uint64_t seed) { return splitmix64(seed); }
template <typename... Ids>
constexpr std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t id, Ids... ids) {
  return stream_seed(stream_seed(seed) ^ id, static_cast<std::uint64_t>(ids)...) ;
}

/// Uniform in [0, 1) from the top 53 bits of `bits`.
constexpr double unit_interval(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }
/// Uniform in (0, 1] from the top 53 bits of `bits` (a log of it is finite).
constexpr double unit_interval_open_low(std::uint64_t bits) {
  return (static_cast<double>(bits >> 11) + 1.0) * 0x1.0p-53;
}

/// Box–Muller: two independent standard normals (r cos θ, r sin θ) from u1 in (0, 1] and u2 in [0, 1).
inline std::pair<double, double> box_muller(double u1, double u2) {
  const double r = std::sqrt(-2.0 * std::log(u1));
  return {r * std::cos(kTwoPi * u2), r * std::sin(kTwoPi * u2)};
}

/// A SplitMix64 stream started at stream_seed(seed, ids...): uniform and normal numbers.
class StreamRng {
 public:
  template <typename... Ids>
  explicit StreamRng(std::uint64_t seed, Ids... ids) : state_(stream_seed(seed, static_cast<std::uint64_t>(ids)...)) {}
  std::uint64_t next() {
    const std::uint64_t out = splitmix64(state_);
    state_ += 0x9E3779B97F4A7C15ull;
    return out;
  }
  /// Uniform in [0, 1) with 53 random bits.
  double uniform() { return unit_interval(next()); }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal (Box–Muller; the second value of each pair is kept for the next call).
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - uniform();
    const auto [a, b] = box_muller(u1, uniform());
    spare_ = b;
    has_spare_ = true;
    return a;
  }

 private:
  std::uint64_t state_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace steadymap
