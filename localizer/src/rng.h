#pragma once
// Counter-based random streams: the stream of (seed, purpose, index, counter) is a pure function of
// those four numbers, so particle i draws the same numbers at step k whatever thread runs it.
// SplitMix64 (Steele et al. 2014) as mixer and generator; normals by Box–Muller (portable, unlike
// std::normal_distribution whose output differs between standard libraries).
#include <cmath>
#include <cstdint>

namespace steadymap::internal {

/// What a stream is used for: keeps the streams of different uses of one particle apart.
enum class RngPurpose : std::uint64_t { kInit = 1, kMotion = 2, kResample = 3, kRecovery = 4, kRoughen = 5 };

inline std::uint64_t splitmix64(std::uint64_t* state) {
  std::uint64_t z = (*state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

inline constexpr double kTwoPi = 6.283185307179586;

class StreamRng {
 public:
  StreamRng(std::uint64_t seed, RngPurpose purpose, std::uint64_t index, std::uint64_t counter) {
    std::uint64_t s = seed;
    state_ = splitmix64(&s);
    s = state_ ^ static_cast<std::uint64_t>(purpose);
    state_ = splitmix64(&s);
    s = state_ ^ index;
    state_ = splitmix64(&s);
    s = state_ ^ counter;
    state_ = splitmix64(&s);
  }
  std::uint64_t next() { return splitmix64(&state_); }
  /// Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal (Box–Muller; the second value of each pair is kept for the next call).
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - uniform();  // (0, 1]: log is finite
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(kTwoPi * u2);
    has_spare_ = true;
    return r * std::cos(kTwoPi * u2);
  }

 private:
  std::uint64_t state_ = 0;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace steadymap::internal
