#include "steadymap/pipeline/odometry_noise.h"

#include <cmath>

#include "steadymap/formats/error.h"

namespace steadymap {
namespace {

constexpr double kTwoPi = 6.283185307179586;

constexpr std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// Uniform in (0, 1] from (seed, k, j).
double uniform(std::uint64_t seed, std::uint64_t k, std::uint64_t j) {
  return (static_cast<double>(mix(mix(mix(seed) ^ k) ^ j) >> 11) + 1.0) * 0x1.0p-53;
}

/// Standard normal number j of step k (Box–Muller).
double normal(std::uint64_t seed, std::uint64_t k, std::uint64_t j) {
  return std::sqrt(-2.0 * std::log(uniform(seed, k, 2 * j))) * std::cos(kTwoPi * uniform(seed, k, 2 * j + 1));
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
