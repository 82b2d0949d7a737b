#pragma once
// A fast e^x for the score terms (x ≤ 0), shared by the measurement model and the refinement.
#include <cstdint>
#include <cstring>

#include "steadymap/localizer/detail/flat_table.h"

namespace steadymap::internal {

/// e^x for x ≤ 0 (0 below −700): 2^(x·log₂e) split into 2^n·2^f, f ∈ [−½, ½], with a degree-5
/// Taylor polynomial of e^(f·ln2) in Estrin form (relative error < 3e-6, ample for a score term).
/// A fraction of the latency of std::exp; a pure function of x, so results stay thread-independent.
inline double exp_non_positive(double x) {
  if (x < -700.0) return 0.0;  // (exp(−700) ≈ 1e−304)
  const double t = x * 1.4426950408889634;  // log2(e)
  const double n = static_cast<double>(detail::fast_floor(t + 0.5));
  const double f = (t - n) * 0.6931471805599453;  // back to base e, |f| ≤ ln2 / 2
  const double f2 = f * f;
  const double p = (1.0 + f) + f2 * (0.5 + f * (1.0 / 6.0)) + (f2 * f2) * (1.0 / 24.0 + f * (1.0 / 120.0));
  const std::uint64_t bits = static_cast<std::uint64_t>(static_cast<std::int64_t>(n) + 1023) << 52;
  double scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return p * scale;
}

}  // namespace steadymap::internal
