#include "steadymap/pipeline/odometry_noise.h"

#include <cmath>

#include "steadymap/formats/core/error.h"
#include "steadymap/formats/core/rng.h"

namespace steadymap {
namespace {

/// Standard normal number j of step k: Box–Muller on the uniforms (seed, k, 2j) and (seed, k, 2j + 1).
double normal(std::uint64_t seed, std::uint64_t k, std::uint64_t j) {
  return box_muller(unit_interval_open_low(stream_seed(seed, k, 2 * j)), unit_interval_open_low(stream_seed(seed, k, 2 * j + 1))).first;
}

}  // namespace

std::string OdometryNoiseConfig::validate() const {
  if (!(translation_per_m >= 0.0 && translation_per_m < 1.0)) return "odometry noise translation_per_m must be in [0, 1) m/m";
  if (!(yaw_per_m >= 0.0 && yaw_per_m < 1.0)) return "odometry noise yaw_per_m must be in [0, 1) rad/m";
  if (!(yaw_per_rad >= 0.0 && yaw_per_rad < 1.0)) return "odometry noise yaw_per_rad must be in [0, 1) rad/rad";
  return "";
}

Trajectory odometry_from_poses(const SensorTrajectory& poses, const std::vector<Timestamp>& stamps, const OdometryNoiseConfig& c) {
  if (const std::string e = c.validate(); !e.empty()) throw InputError(e);
  std::vector<StampedPose> out;
  out.reserve(stamps.size());
  Eigen::Isometry3d previous = Eigen::Isometry3d::Identity();
  for (std::size_t k = 0; k < stamps.size(); ++k) {
    const Eigen::Isometry3d T = poses.T_world_sensor(stamps[k]);
    if (k == 0) {
      out.push_back({stamps[k], T});
      previous = T;
      continue;
    }
    Eigen::Isometry3d inc = previous.inverse() * T;
    previous = T;
    const double d = inc.translation().head<2>().norm();
    const double dyaw = std::atan2(inc.linear()(1, 0), inc.linear()(0, 0));
    const double sd_t = c.translation_per_m * d, sd_yaw = c.yaw_per_m * d + c.yaw_per_rad * std::abs(dyaw);
    inc.translation().x() += sd_t * normal(c.seed, k, 0);
    inc.translation().y() += sd_t * normal(c.seed, k, 1);
    inc.linear() = Eigen::AngleAxisd(sd_yaw * normal(c.seed, k, 2), Eigen::Vector3d::UnitZ()).toRotationMatrix() * inc.linear();
    out.push_back({stamps[k], out.back().T_world_body * inc});
  }
  return Trajectory(std::move(out), "odometry from the poses");
}

}  // namespace steadymap
