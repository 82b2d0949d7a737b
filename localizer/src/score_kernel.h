#pragma once
// The arithmetic of the measurement model's containing-cell score for W particles at once (GCC
// vector extensions: SSE2 pairs in the baseline build, AVX2 quadruples where the CPU has them).
// Every lane computes exactly the operations, in exactly the order, of the scalar formulas it
// replaces (rotate_covariance, inverse_sym, quadratic, exp_non_positive, add_pair and account of
// measurement_model.cc, score_math.h): IEEE arithmetic is lane-wise, there is no FMA (neither
// instruction set has one, and measurement_model.cc is compiled with -ffp-contract=off), so the
// scores are bit for bit those of one particle at a time, whatever W.
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace steadymap::internal {

/// The pairs of one scan cell with the map cells that hold it for the particles of a block that
/// have one, structure of arrays (lane j = the j-th such particle): the map Gaussian's covariance,
/// Δ = map mean − T·m and the particle's yaw. Lanes past the pairs hold a harmless identity.
struct PairLanes {
  static constexpr std::size_t kMax = 64;  ///< MeasurementModel's block
  alignas(32) double cov[6][kMax];         ///< Σ_map, upper triangle xx xy xz yy yz zz [m²]
  alignas(32) double dx[kMax], dy[kMax], dz[kMax];  ///< Δ [m]
  alignas(32) double c[kMax], s[kMax];     ///< cos, sin of the particle's yaw
};

/// Constants of one score evaluation.
struct KernelConstants {
  double cxx, cxy, cxz, cyy, cyz, czz;  ///< The scan cell's covariance (R_rp·C·R_rpᵀ) [m²]
  const double* c_shared;               ///< Its covariance rotated once for all particles, or nullptr
  bool d2d;
  double d2_half, d3, d4;  ///< −0.5·d2 (as the scalar code forms it), d3, d4
};

/// Where the particles of a block put one scan cell (locate_lanes): index = particle of the block.
struct CellPlaces {
  alignas(32) std::int32_t ux[PairLanes::kMax], uy[PairLanes::kMax];  ///< Cell index + kPackLimit (the packed key's form)
  alignas(32) std::int64_t inside[PairLanes::kMax];  ///< ≠ 0 where both lie within the packable range
  alignas(32) double dx[PairLanes::kMax], dy[PairLanes::kMax];  ///< cell centre − T·m [m]
};

/// Constants of locating one scan cell: its (ax, ay) and the lattice.
struct LocateConstants {
  double ax, ay, inv_voxel, voxel;
};

/// The kernel: for lanes [0, n), n a multiple of kLaneMultiple (see score_lanes).
using ScoreLanesFn = void (*)(const KernelConstants& k, const PairLanes& pairs, std::size_t n, double* term,
                              double* best_l);
inline constexpr std::size_t kLaneMultiple = 4;
/// Particles [0, n) of a block, n a multiple of kLaneMultiple: x, y, cos, sin of yaw → places.
using LocateLanesFn = void (*)(const LocateConstants& k, const double* x, const double* y, const double* c,
                               const double* s, std::size_t n, CellPlaces* out);
void locate_lanes_sse2(const LocateConstants& k, const double* x, const double* y, const double* c, const double* s,
                       std::size_t n, CellPlaces* out);
void locate_lanes_avx2(const LocateConstants& k, const double* x, const double* y, const double* c, const double* s,
                       std::size_t n, CellPlaces* out);
LocateLanesFn locate_lanes_for_this_cpu();
/// Two lanes (SSE2, any x86-64) and four (AVX2, only where the CPU has it); the same bits.
void score_lanes_sse2(const KernelConstants& k, const PairLanes& pairs, std::size_t n, double* term, double* best_l);
void score_lanes_avx2(const KernelConstants& k, const PairLanes& pairs, std::size_t n, double* term, double* best_l);
/// The widest of them this CPU runs.
ScoreLanesFn score_lanes_for_this_cpu();

template <int W>
struct Lanes {
  typedef double V __attribute__((vector_size(8 * W)));
  typedef std::int64_t I __attribute__((vector_size(8 * W)));
  typedef std::int32_t I32 __attribute__((vector_size(4 * W)));
};

template <class V>
__attribute__((always_inline)) inline V load(const double* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

template <class V>
__attribute__((always_inline)) inline void store(double* p, V v) {
  std::memcpy(p, &v, sizeof v);
}

template <class V>
__attribute__((always_inline)) inline V splat(double s) {
  V v;
  for (std::size_t k = 0; k < sizeof v / sizeof(double); ++k) v[k] = s;
  return v;
}

/// exp_non_positive of score_math.h, lane-wise: the same polynomial; floor(t + ½) by the
/// round-to-nearest of 1.5·2⁵² (exact for |t| < 2⁵¹, as fast_floor is for |t| < 2³¹), and 2ⁿ from
/// the integer n + 1023 in the low mantissa bits of n + 1023 + 2⁵², shifted into the exponent.
template <int W>
__attribute__((always_inline)) inline typename Lanes<W>::V exp_non_positive_lanes(typename Lanes<W>::V x) {
  using V = typename Lanes<W>::V;
  using I = typename Lanes<W>::I;
  const V t = x * 1.4426950408889634;
  const V y = t + 0.5;
  const V magic = splat<V>(6755399441055744.0);  // 1.5·2⁵²
  V n = (y + magic) - magic;                      // y rounded to nearest
  n = (n > y) ? n - 1.0 : n;                      // floor(y)
  const V f = (t - n) * 0.6931471805599453;
  const V f2 = f * f;
  const V p = (1.0 + f) + f2 * (0.5 + f * (1.0 / 6.0)) + (f2 * f2) * (1.0 / 24.0 + f * (1.0 / 120.0));
  const V biased = (n + 1023.0) + 4503599627370496.0;  // 2⁵²: the integer n + 1023 in the low bits
  I bits;
  std::memcpy(&bits, &biased, sizeof bits);
  bits = bits << 52;
  V scale;
  std::memcpy(&scale, &bits, sizeof scale);
  const V zero = splat<V>(0.0);
  return (x < splat<V>(-700.0)) ? zero : p * scale;
}

/// The containing cell of T·m for each particle, as measurement_model.cc's scalar code forms it:
/// q = (c·ax − s·ay + x, s·ax + c·ay + y), u = q / voxel + kPackLimit, truncated where it lies
/// within (2, 2²¹ − 2) (else the lane is outside and takes u = 2), and cell centre − q.
template <int W>
__attribute__((always_inline)) inline void locate_lanes(const LocateConstants& k, const double* x, const double* y,
                                                        const double* cos, const double* sin, std::size_t n,
                                                        CellPlaces* out) {
  using V = typename Lanes<W>::V;
  using I = typename Lanes<W>::I;
  using I32 = typename Lanes<W>::I32;
  constexpr double kOffset = 1 << 20, kLow = 2.0, kHigh = 2.0 * (1 << 20) - 2.0;
  for (std::size_t i = 0; i < n; i += W) {
    const V c = load<V>(cos + i), s = load<V>(sin + i);
    const V qx = c * k.ax - s * k.ay + load<V>(x + i), qy = s * k.ax + c * k.ay + load<V>(y + i);
    const V ux_real = qx * k.inv_voxel + kOffset, uy_real = qy * k.inv_voxel + kOffset;
    const V low = splat<V>(kLow), high = splat<V>(kHigh);
    const I inside = (ux_real > low) & (ux_real < high) & (uy_real > low) & (uy_real < high);
    const I32 ux = __builtin_convertvector(inside ? ux_real : low, I32), uy = __builtin_convertvector(inside ? uy_real : low, I32);
    std::memcpy(out->ux + i, &ux, sizeof ux);
    std::memcpy(out->uy + i, &uy, sizeof uy);
    std::memcpy(out->inside + i, &inside, sizeof inside);
    store(out->dx + i, (__builtin_convertvector(ux, V) - kOffset + 0.5) * k.voxel - qx);
    store(out->dy + i, (__builtin_convertvector(uy, V) - kOffset + 0.5) * k.voxel - qy);
  }
}

/// For lanes [0, n) (n a multiple of W): best_l = the pair's Mahalanobis l where it is finite,
/// else +∞ (add_pair skips such a pair), and with k.d2d the pair's D2D term d3 + d4·e^(−d2·l/2).
template <int W>
__attribute__((always_inline)) inline void score_lanes(const KernelConstants& k, const PairLanes& pairs, std::size_t n,
                                                       double* term, double* best_l) {
  using V = typename Lanes<W>::V;
  const V inf = splat<V>(__builtin_inf());
  for (std::size_t i = 0; i < n; i += W) {
    V r0, r1, r2, r3, r4, r5;
    if (k.c_shared) {
      r0 = splat<V>(k.c_shared[0]), r1 = splat<V>(k.c_shared[1]), r2 = splat<V>(k.c_shared[2]);
      r3 = splat<V>(k.c_shared[3]), r4 = splat<V>(k.c_shared[4]), r5 = splat<V>(k.c_shared[5]);
    } else {  // rotate_covariance
      const V c = load<V>(pairs.c + i), s = load<V>(pairs.s + i);
      const V cc = c * c, ss = s * s, cs = c * s;
      r0 = cc * k.cxx - 2.0 * cs * k.cxy + ss * k.cyy;
      r1 = cs * (k.cxx - k.cyy) + (cc - ss) * k.cxy;
      r2 = c * k.cxz - s * k.cyz;
      r3 = ss * k.cxx + 2.0 * cs * k.cxy + cc * k.cyy;
      r4 = s * k.cxz + c * k.cyz;
      r5 = splat<V>(k.czz);
    }
    const V m0 = load<V>(pairs.cov[0] + i) + r0, m1 = load<V>(pairs.cov[1] + i) + r1, m2 = load<V>(pairs.cov[2] + i) + r2;
    const V m3 = load<V>(pairs.cov[3] + i) + r3, m4 = load<V>(pairs.cov[4] + i) + r4, m5 = load<V>(pairs.cov[5] + i) + r5;
    // inverse_sym
    const V a00 = m3 * m5 - m4 * m4, a01 = m2 * m4 - m1 * m5, a02 = m1 * m4 - m2 * m3;
    const V a11 = m0 * m5 - m2 * m2, a12 = m1 * m2 - m0 * m4, a22 = m0 * m3 - m1 * m1;
    const V det = m0 * a00 + m1 * a01 + m2 * a02;
    const V r = 1.0 / det;
    const V i0 = a00 * r, i1 = a01 * r, i2 = a02 * r, i3 = a11 * r, i4 = a12 * r, i5 = a22 * r;
    // quadratic
    const V dx = load<V>(pairs.dx + i), dy = load<V>(pairs.dy + i), dz = load<V>(pairs.dz + i);
    const V l = i0 * dx * dx + i3 * dy * dy + i5 * dz * dz + 2.0 * (i1 * dx * dy + i2 * dx * dz + i4 * dy * dz);
    // add_pair: a pair counts where l is finite (l − l is 0 exactly then, NaN otherwise)
    store(best_l + i, ((l - l) == splat<V>(0.0)) ? l : inf);
    if (k.d2d) store(term + i, k.d3 + k.d4 * exp_non_positive_lanes<W>(k.d2_half * l));
  }
}

}  // namespace steadymap::internal
