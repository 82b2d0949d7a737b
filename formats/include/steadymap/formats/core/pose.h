#pragma once
// Rigid poses. Names carry frames: T_a_b maps points from frame b into frame a (p_a = T_a_b * p_b).
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

namespace steadymap {

using Timestamp = std::int64_t;  ///< UNIX time in microseconds (UTC), as in every RobotCar file.

/// No coordinate of a position on Earth in a UTM, map or world frame lies farther from its origin
/// than this [m] (UTM northings stay below 1e7 m): every reader refuses a larger one as corrupt.
inline constexpr double kMaxCoordinate_m = 1e8;

/// A pose at a time: T_world_body(t).
struct StampedPose {
  Timestamp stamp_us = 0;
  Eigen::Isometry3d T_world_body = Eigen::Isometry3d::Identity();
};

/// The SDK's Euler convention: R = Rz(yaw) · Ry(pitch) · Rx(roll), T = [R | t].
Eigen::Isometry3d se3_from_xyzrpy(double x, double y, double z, double roll, double pitch, double yaw);

/// Interpolates between a and b at fraction f ∈ [0, 1]: linear in position, SLERP in rotation.
Eigen::Isometry3d interpolate(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double f);

/// Planar pose (x, y, yaw) and its embedding as a rotation about z.
struct Pose2 {
  double x = 0, y = 0, yaw = 0;
};
Eigen::Isometry3d to_isometry(const Pose2& p);
Pose2 to_pose2(const Eigen::Isometry3d& T);
/// Wraps an angle to (−π, π].
double wrap_angle(double a);

/// A time-sorted trajectory with interpolation. Stamps must be strictly increasing.
class Trajectory {
 public:
  Trajectory() = default;
  /// Throws InputError (naming `source`) if stamps are not strictly increasing.
  explicit Trajectory(std::vector<StampedPose> poses, const std::string& source = "trajectory");
  const std::vector<StampedPose>& poses() const { return poses_; }
  bool empty() const { return poses_.empty(); }
  std::size_t size() const { return poses_.size(); }
  Timestamp first_stamp() const { return poses_.front().stamp_us; }
  Timestamp last_stamp() const { return poses_.back().stamp_us; }
  /// True when t lies within [first, last].
  bool covers(Timestamp t) const;
  /// T_world_body at t by SLERP + linear interpolation; false when t is outside [first, last].
  bool at(Timestamp t, Eigen::Isometry3d* T_world_body) const;

 private:
  std::vector<StampedPose> poses_;
};

}  // namespace steadymap
