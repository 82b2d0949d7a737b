#pragma once
// The ground of the simulated town in frame L (z down): an elevation model (a gentle plane tilt
// plus one smooth ramp) and a raster of surface classes (road, sidewalk, parking, lane marking,
// terrain). Sidewalk cells are raised by a kerb. Rays are cast against it exactly enough for a
// lidar (1e-6 m on the open surface, 0.1 m on kerb faces).
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "steadymap/simulator/primitives.h"

namespace steadymap::sim {

enum class GroundClass : std::uint8_t { kTerrain = 0, kRoad, kSidewalk, kParking, kLaneMarking };

/// SemanticKITTI id of a ground class (terrain 72, road 40, sidewalk 48, parking 44, lane marking 60).
std::uint16_t semantic_of(GroundClass c);

/// Ground elevation (metres UP, so surface z = −elevation) over frame L.
struct ElevationModel {
  double tilt_x = 0.0;                        ///< rise per metre along x of L
  double tilt_y = 0.0;                        ///< rise per metre along y of L
  Eigen::Vector2d ramp_origin{0.0, 0.0};      ///< m, L: where the ramp starts
  double ramp_heading = 0.0;                  ///< rad, direction (in L, from x towards y) the ramp rises along
  double ramp_length = 100.0;                 ///< m, horizontal length of the ramp (smoothstep profile)
  double ramp_rise = 0.0;                     ///< m, total rise of the ramp
  double elevation(double x, double y) const { return elevation(x, y, std::cos(ramp_heading), std::sin(ramp_heading)); }
  /// Same, with cos and sin of ramp_heading precomputed (the ray caster's inner loop).
  double elevation(double x, double y, double cos_h, double sin_h) const {
    const double u = ((x - ramp_origin.x()) * cos_h + (y - ramp_origin.y()) * sin_h) / ramp_length;
    const double c = u < 0.0 ? 0.0 : (u > 1.0 ? 1.0 : u);
    return tilt_x * x + tilt_y * y + ramp_rise * c * c * (3.0 - 2.0 * c);
  }
  /// d elevation / d(x, y).
  Eigen::Vector2d gradient(double x, double y) const { return gradient(x, y, std::cos(ramp_heading), std::sin(ramp_heading)); }
  Eigen::Vector2d gradient(double x, double y, double cos_h, double sin_h) const {
    const double u = ((x - ramp_origin.x()) * cos_h + (y - ramp_origin.y()) * sin_h) / ramp_length;
    const double ds = (u > 0.0 && u < 1.0) ? 6.0 * u * (1.0 - u) * ramp_rise / ramp_length : 0.0;
    return {tilt_x + ds * cos_h, tilt_y + ds * sin_h};
  }
  /// Upper bound of |gradient| along the horizontal segment a → b.
  double max_slope_on(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
    return max_slope_on(a, b, std::cos(ramp_heading), std::sin(ramp_heading));
  }
  double max_slope_on(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double cos_h, double sin_h) const;
};

class Ground {
 public:
  Ground() = default;
  /// A raster of terrain cells covering [raster_min, raster_min + (cols, rows)·cell).
  Ground(const ElevationModel& elevation, const Eigen::Vector2d& raster_min, double cell, int cols, int rows,
         double kerb_height);

  /// Paints the cells whose centres lie in the rectangle (the raster's frame: G while a town is
  /// built, town.h; yaw of its length axis).
  void paint_rectangle(const Eigen::Vector2d& centre, double yaw, double length, double width, GroundClass c);
  /// The same elevation and kerbs on a new raster [raster_min, raster_min + (cols, rows)·cell):
  /// each cell takes the class of this raster at to_this(its centre). Painting is finished.
  Ground resampled(const Eigen::Vector2d& raster_min, int cols, int rows,
                   const std::function<Eigen::Vector2d(const Eigen::Vector2d&)>& to_this) const;
  double cell() const { return cell_; }
  /// Class at (x, y); terrain outside the raster.
  GroundClass at(double x, double y) const;
  const ElevationModel& elevation_model() const { return elevation_; }
  double elevation(double x, double y) const { return elevation_.elevation(x, y); }
  /// z (frame L, down) of the base surface, without kerbs.
  double base_z(double x, double y) const { return -elevation_.elevation(x, y); }
  double kerb_height() const { return kerb_height_; }
  Eigen::Vector2d raster_min() const { return min_; }
  Eigen::Vector2d raster_max() const { return min_ + cell_ * Eigen::Vector2d(cols_, rows_); }

  /// First hit of the ray (frame L) with the ground surface within (0, t_max).
  bool cast(const Ray& ray, double t_max, RayHit* hit) const;

 private:
  /// Smallest t in (0, t_max) where the ray reaches the base surface raised by `offset`; < 0 if none.
  double solve(const Ray& ray, double t_max, double offset, double rate_max) const;
  /// Where the ray meets a raised sidewalk (top or kerb face, `face` set) before t_base; < 0 if not.
  double kerb_hit(const Ray& ray, double t_base, double rate_max, bool* face) const;
  ElevationModel elevation_;
  Eigen::Vector2d min_{0.0, 0.0};
  double cell_ = 1.0;
  int cols_ = 0, rows_ = 0;
  double kerb_height_ = 0.12;
  double cos_h_ = 1.0, sin_h_ = 0.0;  ///< of the ramp heading
  std::vector<GroundClass> classes_;
  /// Coarse cells (kCoarse raster cells a side) that hold or touch a sidewalk: kerbs can be
  /// skipped elsewhere.
  std::vector<std::uint8_t> coarse_sidewalk_;
  int coarse_cols_ = 0, coarse_rows_ = 0;
  static constexpr int kCoarse = 16;
  bool near_sidewalk(double x, double y) const;
 public:
  /// Rebuilds the coarse sidewalk mask; call after painting.
  void finish_painting();
};

}  // namespace steadymap::sim
