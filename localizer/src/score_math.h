#pragma once
// Small numeric kernels of the scoring, shared by the measurement model and the refinement:
// a fast e^x for the score terms and the inverse of a symmetric 3×3 (upper triangles).
#include <cstdint>
#include <cstring>

#include "steadymap/formats/core/flat_table.h"

namespace steadymap::internal {

/// e^x for x ≤ 0 (0 below −700): 2^(x·log₂e) split into 2^n·2^f, f ∈ [−½, ½], with a degree-5
/// Taylor polynomial of e^(f·ln2) in Estrin form (relative error < 3e-6, ample for a score term).
/// A fraction of the latency of std::exp; a pure function of x, so results stay thread-independent.
inline double exp_non_positive(double x) {
  if (x < -700.0) return 0.0;  // (exp(−700) ≈ 1e−304)
  const double t = x * 1.4426950408889634;  // log2(e)
  const double n = static_cast<double>(fast_floor(t + 0.5));
  const double f = (t - n) * 0.6931471805599453;  // back to base e, |f| ≤ ln2 / 2
  const double f2 = f * f;
  const double p = (1.0 + f) + f2 * (0.5 + f * (1.0 / 6.0)) + (f2 * f2) * (1.0 / 24.0 + f * (1.0 / 120.0));
  const std::uint64_t bits = static_cast<std::uint64_t>(static_cast<std::int64_t>(n) + 1023) << 52;
  double scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return p * scale;
}

/// M⁻¹ of a symmetric 3×3 M (upper triangle xx xy xz yy yz zz, any element type) by the adjugate,
/// same layout; returns det M (M is invertible and positive definite only when it is > 0 for an
/// SPD-by-construction M such as Σ_map + R·C·Rᵀ).
template <class T>
inline double inverse_sym(const T* m, double* inv) {
  const double m0 = m[0], m1 = m[1], m2 = m[2], m3 = m[3], m4 = m[4], m5 = m[5];
  const double a00 = m3 * m5 - m4 * m4, a01 = m2 * m4 - m1 * m5, a02 = m1 * m4 - m2 * m3;
  const double a11 = m0 * m5 - m2 * m2, a12 = m1 * m2 - m0 * m4, a22 = m0 * m3 - m1 * m1;
  const double det = m0 * a00 + m1 * a01 + m2 * a02;
  const double r = 1.0 / det;
  inv[0] = a00 * r, inv[1] = a01 * r, inv[2] = a02 * r, inv[3] = a11 * r, inv[4] = a12 * r, inv[5] = a22 * r;
  return det;
}

/// dᵀ·M⁻¹·d given M⁻¹ (upper triangle).
inline double quadratic(const double* inv, double dx, double dy, double dz) {
  return inv[0] * dx * dx + inv[3] * dy * dy + inv[5] * dz * dz + 2.0 * (inv[1] * dx * dy + inv[2] * dx * dz + inv[4] * dy * dz);
}

}  // namespace steadymap::internal
