#pragma once
// The odometry motion model of NDT-MCL on the planar state (x, y, ψ), with z, roll and pitch
// shared by all particles and carried by the odometry (paper §V).
//
// A particle's full pose is T = [Rz(ψ)·R_rp | (x, y, z)] with R_rp = Ry(pitch)·Rx(roll). Given the
// increment Δ = T_prev_curr (vehicle frame) and noise n = (n_x, n_y, n_ψ) in the robot frame, the
// noisy increment is Δ_n = [ΔR·Rz(n_ψ) | Δt + (n_x, n_y, 0)] and T ← T·Δ_n. Left-multiplying by
// Rz(ψ) changes only the yaw of a ZYX Euler decomposition, so the new roll, pitch and z do not
// depend on the particle: they are taken from the noise-free [R_rp | (0, 0, z)]·Δ.
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "steadymap/formats/core/pose.h"
#include "steadymap/localizer/ndt_mcl_config.h"

namespace steadymap::internal {

/// z, roll, pitch of the vehicle in the world frame, from the odometry.
struct SharedAttitude {
  double z = 0.0, roll = 0.0, pitch = 0.0;
  Eigen::Matrix3d rotation() const;  ///< R_rp = Ry(pitch)·Rx(roll)
};

/// One odometry increment, prepared once for all particles.
struct MotionStep {
  bool finite = true;
  double translation = 0.0;  ///< |Δt| [m]
  double yaw_change = 0.0;   ///< |yaw(Δ)| [rad]
  double sigma_x = 0.0, sigma_y = 0.0, sigma_yaw = 0.0;  ///< [m, m, rad]
  Eigen::Vector3d v = Eigen::Vector3d::Zero();   ///< R_rp·Δt
  Eigen::Vector3d ex = Eigen::Vector3d::Zero();  ///< R_rp·(1, 0, 0): how n_x moves the particle
  Eigen::Vector3d ey = Eigen::Vector3d::Zero();  ///< R_rp·(0, 1, 0)
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();  ///< R_rp·ΔR
  SharedAttitude next;  ///< z, roll, pitch after the step
};

/// σ_axis = trans_coeff·|Δt| + yaw_coeff·|Δψ| + offset (see MotionModelConfig).
double motion_sigma(const MotionAxisNoise& axis, double translation, double yaw_change);

MotionStep prepare_motion(const Eigen::Isometry3d& T_prev_curr, const SharedAttitude& attitude,
                          const MotionModelConfig& config);

/// Moves one particle (x, y [m], yaw [rad], world frame) by the step with the given noise draw.
inline void apply_motion(const MotionStep& s, double n_x, double n_y, double n_yaw, double* x, double* y, double* yaw) {
  const Eigen::Vector3d v = s.v + n_x * s.ex + n_y * s.ey;
  const double c = std::cos(*yaw), sn = std::sin(*yaw);
  *x += c * v.x() - sn * v.y();
  *y += sn * v.x() + c * v.y();
  const double cn = std::cos(n_yaw), snn = std::sin(n_yaw);
  const double r00 = s.M(0, 0) * cn + s.M(0, 1) * snn, r10 = s.M(1, 0) * cn + s.M(1, 1) * snn;
  *yaw = wrap_angle(*yaw + std::atan2(r10, r00));
}

/// Roll, pitch, yaw of R = Rz(yaw)·Ry(pitch)·Rx(roll) (the SDK convention of se3_from_xyzrpy).
Eigen::Vector3d roll_pitch_yaw(const Eigen::Matrix3d& R);

}  // namespace steadymap::internal
