#include "motion_model.h"

#include <algorithm>
#include <cmath>

namespace steadymap::internal {

Eigen::Matrix3d SharedAttitude::rotation() const {
  return (Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d roll_pitch_yaw(const Eigen::Matrix3d& R) {
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
}

double motion_sigma(const MotionAxisNoise& axis, double translation, double yaw_change) {
  return axis.trans_coeff * translation + axis.yaw_coeff * yaw_change + axis.offset;
}

MotionStep prepare_motion(const Eigen::Isometry3d& T_prev_curr, const SharedAttitude& attitude,
                          const MotionModelConfig& config) {
  MotionStep s;
  s.finite = T_prev_curr.matrix().allFinite();
  if (!s.finite) return s;
  const Eigen::Vector3d dt = T_prev_curr.translation();
  const Eigen::Matrix3d dR = T_prev_curr.rotation();
  s.translation = dt.norm();
  s.yaw_change = std::abs(roll_pitch_yaw(dR)[2]);
  s.sigma_x = motion_sigma(config.x, s.translation, s.yaw_change);
  s.sigma_y = motion_sigma(config.y, s.translation, s.yaw_change);
  s.sigma_yaw = motion_sigma(config.yaw, s.translation, s.yaw_change);
  const Eigen::Matrix3d R_rp = attitude.rotation();
  s.v = R_rp * dt;
  s.ex = R_rp.col(0);
  s.ey = R_rp.col(1);
  s.M = R_rp * dR;
  const Eigen::Vector3d rpy = roll_pitch_yaw(s.M);
  s.next = {attitude.z + s.v.z(), rpy[0], rpy[1]};
  return s;
}

}  // namespace steadymap::internal
