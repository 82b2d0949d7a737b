#include <string>

#include "steadymap/formats/core/map_metadata.h"

namespace steadymap {

std::string MapParameters::validate() const {
  const OccupancyParams& o = occupancy;
  // Cell keys are packed in 21 bits per axis (packed_key.h): at 1 cm a map reaches ±10 km.
  if (!(voxel_size >= 0.01 && voxel_size <= 100.0)) return "voxel_size must be in [0.01, 100] m";
  if (!(tiling.size.minCoeff() >= voxel_size)) return "tiling.size must be >= voxel_size on every axis";
  if (!(tiling.size.maxCoeff() <= 1e4)) return "tiling.size must be <= 10000 m on every axis";
  if (!tiling.origin.allFinite() || !(tiling.origin.cwiseAbs().maxCoeff() <= 1e7)) return "tiling.origin must be finite, within ±1e7 m";
  if (map_classes.empty()) return "map_classes must hold at least one class";
  if (!(o.hit_log_odds > 0.0)) return "occupancy.hit_log_odds must be > 0";
  if (!(o.miss_log_odds_empty <= 0.0)) return "occupancy.miss_log_odds_empty must be <= 0";
  if (!(o.max_ray_length > 0.0)) return "occupancy.max_ray_length must be > 0";
  if (!(o.clamp > 0.0)) return "occupancy.clamp must be > 0";
  if (!(o.free_lik_min >= 0.0 && o.free_lik_min <= 1.0)) return "occupancy.free_lik_min must be in [0, 1]";
  if (!(o.free_lik_scale > 0.0 && o.free_lik_scale < 0.5)) return "occupancy.free_lik_scale must be in (0, 0.5)";
  if (!(o.sensor_noise > 0.0)) return "occupancy.sensor_noise must be > 0";
  if (!(o.range_noise_divisor > 0.0)) return "occupancy.range_noise_divisor must be > 0";
  if (!(o.stop_before_hit_cells >= 0.0)) return "occupancy.stop_before_hit_cells must be >= 0";
  if (gaussian.min_points < 2) return "gaussian.min_points must be >= 2";
  if (!(gaussian.min_eigen_ratio > 0.0 && gaussian.min_eigen_ratio <= 1.0)) return "gaussian.min_eigen_ratio must be in (0, 1]";
  return "";
}

}  // namespace steadymap
