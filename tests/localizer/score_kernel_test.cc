// The scoring's vector kernels (score_kernel.h) give the bits of the scalar formulas they replace
// (score_math.h and the rotation of a scan covariance), with two lanes and with four; the bricks'
// layout (cell_bricks.h) finds what the hash table finds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "cell_bricks.h"
#include "score_kernel.h"
#include "score_math.h"
#include "steadymap/formats/core/flat_table.h"

namespace steadymap::internal {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// The scalar score of one pair, as measurement_model.cc computed it one particle at a time.
void scalar_pair(const KernelConstants& k, const PairLanes& p, std::size_t j, double* term, double* best) {
  double r[6];
  if (k.c_shared) {
    for (int a = 0; a < 6; ++a) r[a] = k.c_shared[a];
  } else {
    const double c = p.c[j], s = p.s[j], cc = c * c, ss = s * s, cs = c * s;
    r[0] = cc * k.cxx - 2.0 * cs * k.cxy + ss * k.cyy;
    r[1] = cs * (k.cxx - k.cyy) + (cc - ss) * k.cxy;
    r[2] = c * k.cxz - s * k.cyz;
    r[3] = ss * k.cxx + 2.0 * cs * k.cxy + cc * k.cyy;
    r[4] = s * k.cxz + c * k.cyz;
    r[5] = k.czz;
  }
  double m[6], inv[6];
  for (int a = 0; a < 6; ++a) m[a] = p.cov[a][j] + r[a];
  inverse_sym(m, inv);
  const double l = quadratic(inv, p.dx[j], p.dy[j], p.dz[j]);
  *best = std::isfinite(l) ? l : std::numeric_limits<double>::infinity();
  *term = k.d3 + k.d4 * exp_non_positive(k.d2_half * l);
}

TEST(ScoreKernel, BothWidthsGiveTheBitsOfTheScalarFormulas) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double shared[6] = {0.02, 0.003, -0.001, 0.05, 0.002, 0.01};
  std::size_t compared = 0;
  for (int round = 0; round < 200; ++round) {
    PairLanes p;
    for (std::size_t j = 0; j < PairLanes::kMax; ++j) {
      const double yaw = 3.2 * u(rng);
      p.c[j] = std::cos(yaw), p.s[j] = std::sin(yaw);
      const double a = 0.01 + 0.05 * std::abs(u(rng)), b = 0.01 + 0.05 * std::abs(u(rng)), c = 0.001 + 0.01 * std::abs(u(rng));
      const double o = 0.005 * u(rng);  // off-diagonals small: positive definite
      const double cov[6] = {a, o, 0.5 * o, b, -0.5 * o, c};
      for (int k = 0; k < 6; ++k) p.cov[k][j] = static_cast<float>(cov[k]);
      // Δ from 0 to far (l up to thousands: the exp underflows below −700 for some)
      const double scale = round % 3 == 0 ? 0.05 : round % 3 == 1 ? 0.5 : 20.0;
      p.dx[j] = scale * u(rng), p.dy[j] = scale * u(rng), p.dz[j] = scale * u(rng);
    }
    if (round == 1) p.cov[0][3] = p.cov[3][3] = p.cov[5][3] = 0.0, p.cov[1][3] = p.cov[2][3] = p.cov[4][3] = 0.0;  // singular
    const KernelConstants k{0.03, 0.004, 0.002, 0.02, -0.001, 0.008, round % 2 ? shared : nullptr, true,
                            -0.5 * 0.05, 0.1, 0.9};
    double t2[PairLanes::kMax], l2[PairLanes::kMax], t4[PairLanes::kMax], l4[PairLanes::kMax];
    score_lanes_sse2(k, p, PairLanes::kMax, t2, l2);
    const bool avx2 = score_lanes_for_this_cpu() == score_lanes_avx2;
    if (avx2) score_lanes_avx2(k, p, PairLanes::kMax, t4, l4);
    for (std::size_t j = 0; j < PairLanes::kMax; ++j) {
      double term = 0, best = 0;
      scalar_pair(k, p, j, &term, &best);
      ASSERT_TRUE(same_bits(l2[j], best)) << "round " << round << " lane " << j << ": " << l2[j] << " vs " << best;
      if (std::isfinite(best)) {
        ASSERT_TRUE(same_bits(t2[j], term)) << "round " << round << " lane " << j;
      }
      if (avx2) {
        ASSERT_TRUE(same_bits(l4[j], best)) << "round " << round << " lane " << j;
        if (std::isfinite(best)) {
          ASSERT_TRUE(same_bits(t4[j], term)) << "round " << round << " lane " << j;
        }
      }
      compared += std::isfinite(best);
    }
  }
  EXPECT_GT(compared, 12000u);  // nearly every pair is finite: the test compares terms, not just infinities
}

TEST(ScoreKernel, LocatingGivesTheCellsAndOffsetsOfTheScalarCode) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  constexpr double kOffset = kPackLimit, kLow = 2.0, kHigh = 2.0 * kPackLimit - 2.0;
  for (int round = 0; round < 100; ++round) {
    double x[PairLanes::kMax], y[PairLanes::kMax], c[PairLanes::kMax], s[PairLanes::kMax];
    for (std::size_t i = 0; i < PairLanes::kMax; ++i) {
      const double yaw = 3.2 * u(rng);
      c[i] = std::cos(yaw), s[i] = std::sin(yaw);
      x[i] = 1000.0 * u(rng), y[i] = 1000.0 * u(rng);
    }
    x[5] = 7e5;                                       // beyond the packable range
    y[6] = std::numeric_limits<double>::quiet_NaN();  // not a position
    const LocateConstants k{40.0 * u(rng), 40.0 * u(rng), 1.0 / 0.6, 0.6};
    CellPlaces two, four;
    locate_lanes_sse2(k, x, y, c, s, PairLanes::kMax, &two);
    const bool avx2 = locate_lanes_for_this_cpu() == locate_lanes_avx2;
    if (avx2) locate_lanes_avx2(k, x, y, c, s, PairLanes::kMax, &four);
    for (std::size_t i = 0; i < PairLanes::kMax; ++i) {
      const double qx = c[i] * k.ax - s[i] * k.ay + x[i], qy = s[i] * k.ax + c[i] * k.ay + y[i];
      const double ux_real = qx * k.inv_voxel + kOffset, uy_real = qy * k.inv_voxel + kOffset;
      const bool inside = ux_real > kLow && ux_real < kHigh && uy_real > kLow && uy_real < kHigh;
      ASSERT_EQ(two.inside[i] != 0, inside) << i;
      if (avx2) {
        ASSERT_EQ(four.inside[i] != 0, inside) << i;
      }
      if (!inside) continue;
      const auto ux = static_cast<std::int64_t>(ux_real), uy = static_cast<std::int64_t>(uy_real);
      const double dx = (static_cast<double>(ux) - kOffset + 0.5) * k.voxel - qx;
      const double dy = (static_cast<double>(uy) - kOffset + 0.5) * k.voxel - qy;
      for (const CellPlaces* out : {&two, avx2 ? &four : &two}) {
        ASSERT_EQ(out->ux[i], ux);
        ASSERT_EQ(out->uy[i], uy);
        ASSERT_TRUE(same_bits(out->dx[i], dx));
        ASSERT_TRUE(same_bits(out->dy[i], dy));
      }
    }
  }
}

TEST(CellBricks, FindsWhatTheHashTableFinds) {
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> xy(-60, 60), z(-8, 8);
  std::vector<std::pair<std::uint64_t, MapGaussian>> cells;
  FlatTable<MapGaussian> table(4000);
  for (int i = 0; i < 3000; ++i) {
    const CellKey k{xy(rng), xy(rng), z(rng)};
    bool inserted = false;
    MapGaussian* g = table.find_or_insert(pack_key(k), &inserted);
    if (!inserted) continue;
    g->mean = {static_cast<float>(i), 0.5f, -0.5f};
    g->cov[0] = static_cast<float>(i) * 0.001f;
    cells.emplace_back(pack_key(k), *g);
  }
  std::vector<std::pair<std::uint64_t, const MapGaussian*>> refs;
  for (const auto& [key, g] : cells) refs.emplace_back(key, &g);
  CellBricks bricks;
  bricks.build(refs);
  ASSERT_TRUE(bricks.dense());
  std::size_t hits = 0;
  for (int x = -66; x <= 66; ++x) {
    for (int y = -66; y <= 66; ++y) {
      for (int zz = -10; zz <= 10; ++zz) {
        const CellKey k{x, y, zz};
        const MapGaussian* want = table.find(pack_key(k));
        const MapGaussian* got = bricks.find(x + kPackLimit, y + kPackLimit, zz + kPackLimit);
        ASSERT_EQ(want == nullptr, got == nullptr) << x << " " << y << " " << zz;
        if (!want) continue;
        ++hits;
        ASSERT_EQ(std::memcmp(want, got, sizeof *want), 0) << x << " " << y << " " << zz;
      }
    }
  }
  EXPECT_EQ(hits, cells.size());
  // An extent beyond the grid's bound: not dense, the hash table serves.
  CellBricks far;
  const MapGaussian g;
  far.build({{pack_key({-900000, 0, 0}), &g}, {pack_key({900000, 900000, 0}), &g}});
  EXPECT_FALSE(far.dense());
  CellBricks empty;
  empty.build({});
  ASSERT_TRUE(empty.dense());
  EXPECT_EQ(empty.find(kPackLimit, kPackLimit, kPackLimit), nullptr);
}

}  // namespace
}  // namespace steadymap::internal
