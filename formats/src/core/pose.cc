#include "steadymap/formats/core/pose.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "steadymap/formats/core/error.h"

namespace steadymap {

Eigen::Isometry3d se3_from_xyzrpy(double x, double y, double z, double roll, double pitch, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

Eigen::Isometry3d interpolate(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double f) {
  const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = qa.slerp(f, qb).toRotationMatrix();
  T.translation() = (1.0 - f) * a.translation() + f * b.translation();
  return T;
}

double wrap_angle(double a) {
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a <= 0) a += 2.0 * M_PI;
  return a - M_PI;
}

Eigen::Isometry3d to_isometry(const Pose2& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.x, p.y, 0.0);
  return T;
}

Pose2 to_pose2(const Eigen::Isometry3d& T) {
  // Yaw of the x axis projected on the xy plane: robust to small roll and pitch.
  const Eigen::Vector3d x_axis = T.linear().col(0);
  return {T.translation().x(), T.translation().y(), std::atan2(x_axis.y(), x_axis.x())};
}

Trajectory::Trajectory(std::vector<StampedPose> poses, const std::string& source) : poses_(std::move(poses)) {
  for (std::size_t i = 1; i < poses_.size(); ++i) {
    if (poses_[i].stamp_us <= poses_[i - 1].stamp_us) {
      throw InputError(located(source, "pose " + std::to_string(i),
                               "expected strictly increasing time stamps, found " + std::to_string(poses_[i].stamp_us) +
                                   " after " + std::to_string(poses_[i - 1].stamp_us)));
    }
  }
}

bool Trajectory::covers(Timestamp t) const { return !poses_.empty() && t >= first_stamp() && t <= last_stamp(); }

bool Trajectory::at(Timestamp t, Eigen::Isometry3d* T_world_body) const {
  if (!covers(t)) return false;
  auto it = std::lower_bound(poses_.begin(), poses_.end(), t,
                             [](const StampedPose& p, Timestamp s) { return p.stamp_us < s; });
  if (it->stamp_us == t) {
    *T_world_body = it->T_world_body;
    return true;
  }
  const StampedPose& b = *it;
  const StampedPose& a = *(it - 1);
  // Fraction in floating point (the SDK's integer division is a known bug).
  const double f = static_cast<double>(t - a.stamp_us) / static_cast<double>(b.stamp_us - a.stamp_us);
  *T_world_body = interpolate(a.T_world_body, b.T_world_body, f);
  return true;
}

}  // namespace steadymap
