#pragma once
// Streets that curve and meet at angles other than 90°. The town is laid out on a grid in frame G
// (straight streets, square junctions) and then bent into frame L by a smooth horizontal map
//   L = W(G) = (x + f(y), y + g(x)),   f, g sums of sines,
// so every street along x of G moves sideways by g(x) and every street along y by f(y): streets
// curve (curvature g'' and f''), junctions open or close by f'(y) + g'(x) rad, and lengths along a
// street change only by the second order (√(1 + g'²) − 1, under 2 % at a slope of 0.2). Heights
// are untouched. W is one-to-one while |f'|·|g'| < 1; the config keeps both far below 1.
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "steadymap/simulator/primitives.h"

namespace steadymap::sim {

struct BendConfig {
  int waves = 0;                 ///< sine waves in f and in g each (0: the grid stays straight)
  double max_slope = 0.12;       ///< rad, largest slope of one wave (f' and g' reach waves × this at most)
  double wavelength_min = 200.0; ///< m, shortest wavelength (the tightest curve: radius λ / (2π·slope))
  double wavelength_max = 500.0; ///< m
};

class StreetBend {
 public:
  /// The identity (no bend).
  StreetBend() = default;
  /// Waves drawn from the seed: wavelength uniform in [min, max], slope uniform in [½, 1] × max_slope,
  /// phase uniform. Throws std::invalid_argument on a config that is not one-to-one.
  StreetBend(const BendConfig& config, std::uint64_t seed);

  bool is_identity() const { return f_.empty() && g_.empty(); }
  /// Frame G → frame L.
  Eigen::Vector2d to_local(const Eigen::Vector2d& p_grid) const {
    return {p_grid.x() + sum(f_, p_grid.y()), p_grid.y() + sum(g_, p_grid.x())};
  }
  /// Frame L → frame G (the inverse, by fixed-point iteration to 1e-9 m).
  Eigen::Vector2d to_grid(const Eigen::Vector2d& p_local) const;
  /// The same, iterating from `start` (frame G; a neighbour's answer converges in fewer sweeps).
  Eigen::Vector2d to_grid(const Eigen::Vector2d& p_local, const Eigen::Vector2d& start) const;
  /// d to_local / d p_grid.
  Eigen::Matrix2d jacobian(const Eigen::Vector2d& p_grid) const;
  /// Yaw in L of the direction that has yaw `yaw_grid` in G at p_grid.
  double yaw_local(const Eigen::Vector2d& p_grid, double yaw_grid) const;
  /// Bound on |f'| + |g'| (rad, the sum of the waves' slopes): the most a junction's angle can change.
  double max_shear() const;

 private:
  struct Wave {
    double amplitude = 0.0, wavenumber = 0.0, phase = 0.0;  ///< m, rad/m, rad
  };
  static double sum(const std::vector<Wave>& w, double u) {
    double s = 0.0;
    for (const Wave& k : w) s += k.amplitude * std::sin(k.wavenumber * u + k.phase);
    return s;
  }
  static double slope(const std::vector<Wave>& w, double u);
  std::vector<Wave> f_, g_;  ///< f(y) shifts along x, g(x) shifts along y
};

/// Boxes longer than this follow a bend in pieces (a sagitta of 4 cm on a 200 m radius).
constexpr double kMaxRigidLength = 8.0;  ///< m

/// Carries a solid of frame G into frame L (appended to out_local). A box longer than
/// kMaxRigidLength along its x axis follows the curve in pieces of at most that length, each
/// lengthened at its joints just enough that its side faces meet the next piece's (no slit opens
/// on the outside of the curve), its window grid carried on (window_shift) and its joints not
/// treated as edges. Everything else moves rigidly: its centre mapped, its x axis turned with the
/// street there (a box long across its street, a deep house, stays whole and square to it).
void bend_primitive(const Primitive& p_grid, const StreetBend& bend, std::vector<Primitive>* out_local);

}  // namespace steadymap::sim
