// Same lattice and world frame of two archives (archive_compare.h).
#include "steadymap/formats/io/archive_compare.h"

#include <cmath>
#include <cstdio>
#include <functional>

#include "steadymap/formats/core/error.h"

namespace steadymap {
namespace {

using Fail = std::function<void(const std::string& object, const std::string& what)>;

std::string fmt(const char* format, double a, double b) {
  char buf[128];
  std::snprintf(buf, sizeof buf, format, a, b);
  return buf;
}

std::string vec(const Eigen::Vector3d& v, const char* format = "(%.6g %.6g %.6g)") {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, v.x(), v.y(), v.z());
  return buf;
}
constexpr const char* kMetres = "(%.3f %.3f %.3f)";
constexpr const char* kRadians = "(%.6f %.6f %.6f)";

double angle_difference(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * M_PI)); }

void check_grid(const ArchiveMetadata& a, const ArchiveMetadata& b, const Fail& fail) {
  if (std::abs(a.voxel_size - b.voxel_size) > 1e-9) {
    fail("/parameters@voxel_size", fmt("voxel size %g m in A, %g m in B", a.voxel_size, b.voxel_size));
  }
  if ((a.tiling.size - b.tiling.size).cwiseAbs().maxCoeff() > 1e-9) {
    fail("/parameters@submap_size", "submap size " + vec(a.tiling.size) + " m in A, " + vec(b.tiling.size) + " m in B");
  }
  if ((a.tiling.origin - b.tiling.origin).cwiseAbs().maxCoeff() > 1e-9) {
    fail("/parameters@submap_origin", "submap origin " + vec(a.tiling.origin) + " in A, " + vec(b.tiling.origin) + " in B");
  }
}

void check_frame(const Georeference& ga, const Georeference& gb, const FrameTolerance& tolerance, const Fail& fail) {
  if (ga.utm_zone != gb.utm_zone) {
    fail("/frame@utm_zone", "UTM zone '" + ga.utm_zone + "' in A, '" + gb.utm_zone + "' in B (different world frames)");
  }
  if ((ga.origin_ned - gb.origin_ned).norm() > tolerance.origin_tolerance_m) {
    fail("/frame@origin_northing_easting_down", "world origin N E D " + vec(ga.origin_ned, kMetres) + " in A, " +
                                                    vec(gb.origin_ned, kMetres) + " in B (different world frames)");
  }
  for (int i = 0; i < 3; ++i) {
    if (angle_difference(ga.origin_rpy[i], gb.origin_rpy[i]) > tolerance.rotation_tolerance_rad) {
      fail("/frame@origin_roll_pitch_yaw", "world orientation " + vec(ga.origin_rpy, kRadians) + " rad in A, " +
                                               vec(gb.origin_rpy, kRadians) + " rad in B (different world frames)");
    }
  }
}

}  // namespace

void require_same_lattice_and_frame(const ArchiveMetadata& a, const ArchiveMetadata& b, const FrameTolerance& tolerance,
                                    const std::string& path_a, const std::string& path_b, const std::string& relation) {
  const Fail fail = [&](const std::string& object, const std::string& what) {
    throw InputError(located(path_b, object, relation + " " + path_a + ": " + what));
  };
  check_grid(a, b, fail);
  check_frame(a.georeference, b.georeference, tolerance, fail);
}

bool same_gaussian(const GaussianParams& a, const GaussianParams& b) {
  return a.min_points == b.min_points && a.min_eigen_ratio == b.min_eigen_ratio;
}

bool same_occupancy(const OccupancyParams& a, const OccupancyParams& b) {
  return a.hit_log_odds == b.hit_log_odds && a.miss_log_odds_empty == b.miss_log_odds_empty &&
         a.max_ray_length == b.max_ray_length && a.clamp == b.clamp && a.free_lik_min == b.free_lik_min &&
         a.free_lik_scale == b.free_lik_scale && a.sensor_noise == b.sensor_noise &&
         a.range_noise_divisor == b.range_noise_divisor && a.stop_before_hit_cells == b.stop_before_hit_cells;
}

}  // namespace steadymap
