// The motion model: Table II as read by this library, the exact composition with the odometry in
// 3-D, and the robot-frame noise.
#include <gtest/gtest.h>

#include "motion_model.h"

namespace steadymap::internal {
namespace {

TEST(MotionModel, TableTwoReading) {
  const MotionModelConfig c;  // x: 0.100/0.05, y: 0.050/0.05, ψ: 0.001/0.05 + offsets
  // 2 m forward while turning 0.1 rad.
  EXPECT_NEAR(motion_sigma(c.x, 2.0, 0.1), 0.100 * 2.0 + 0.05 * 0.1 + c.x.offset, 1e-12);
  EXPECT_NEAR(motion_sigma(c.y, 2.0, 0.1), 0.050 * 2.0 + 0.05 * 0.1 + c.y.offset, 1e-12);
  EXPECT_NEAR(motion_sigma(c.yaw, 2.0, 0.1), 0.001 * 2.0 + 0.05 * 0.1 + c.yaw.offset, 1e-12);
  const MotionStep s = prepare_motion(se3_from_xyzrpy(2.0, 0.0, 0.0, 0.0, 0.0, 0.1), {}, c);
  EXPECT_NEAR(s.sigma_x, 0.205 + c.x.offset, 1e-12);
  EXPECT_NEAR(s.translation, 2.0, 1e-12);
  EXPECT_NEAR(s.yaw_change, 0.1, 1e-12);
}

TEST(MotionModel, NoiseFreeStepEqualsTheComposedPose) {
  const SharedAttitude attitude{-1.8, 0.03, -0.02};
  const Eigen::Isometry3d delta = se3_from_xyzrpy(0.7, -0.2, 0.05, 0.01, 0.02, 0.15);
  double x = 12.0, y = -4.0, yaw = 2.9;
  const Eigen::Isometry3d before = se3_from_xyzrpy(x, y, attitude.z, attitude.roll, attitude.pitch, yaw);
  const MotionStep s = prepare_motion(delta, attitude, MotionModelConfig{});
  apply_motion(s, 0.0, 0.0, 0.0, &x, &y, &yaw);
  const Eigen::Isometry3d after = before * delta;
  const Eigen::Vector3d rpy = roll_pitch_yaw(after.rotation());
  EXPECT_NEAR(x, after.translation().x(), 1e-12);
  EXPECT_NEAR(y, after.translation().y(), 1e-12);
  EXPECT_NEAR(wrap_angle(yaw - rpy[2]), 0.0, 1e-12);
  EXPECT_NEAR(s.next.z, after.translation().z(), 1e-12);
  EXPECT_NEAR(s.next.roll, rpy[0], 1e-12);
  EXPECT_NEAR(s.next.pitch, rpy[1], 1e-12);
}

TEST(MotionModel, NoiseIsAppliedInTheRobotFrame) {
  const MotionStep s = prepare_motion(Eigen::Isometry3d::Identity(), {}, MotionModelConfig{});
  double x = 0.0, y = 0.0, yaw = M_PI / 2.0;  // facing world +y
  apply_motion(s, 1.0, 0.0, 0.0, &x, &y, &yaw);  // 1 m of forward noise
  EXPECT_NEAR(x, 0.0, 1e-12);
  EXPECT_NEAR(y, 1.0, 1e-12);
  apply_motion(s, 0.0, 0.0, 0.25, &x, &y, &yaw);
  EXPECT_NEAR(yaw, M_PI / 2.0 + 0.25, 1e-12);
}

TEST(MotionModel, NonFiniteIncrementIsFlagged) {
  Eigen::Isometry3d bad = Eigen::Isometry3d::Identity();
  bad.translation().x() = std::nan("");
  EXPECT_FALSE(prepare_motion(bad, {}, MotionModelConfig{}).finite);
}

}  // namespace
}  // namespace steadymap::internal
