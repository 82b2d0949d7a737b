#include <gtest/gtest.h>

#include "steadymap/formats/core/error.h"
#include "steadymap/formats/core/pose.h"

namespace steadymap {
namespace {

TEST(Pose, Se3FollowsTheSdkEulerConvention) {
  // Rz(yaw)·Ry(pitch)·Rx(roll): yaw of 90° maps x to y.
  const Eigen::Isometry3d T = se3_from_xyzrpy(1, 2, 3, 0, 0, M_PI / 2);
  EXPECT_LT((T * Eigen::Vector3d(1, 0, 0) - Eigen::Vector3d(1, 3, 3)).norm(), 1e-12);
  const Eigen::Isometry3d R = se3_from_xyzrpy(0, 0, 0, 0.1, 0.2, 0.3);
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX())).toRotationMatrix();
  EXPECT_LT((R.linear() - expected).norm(), 1e-12);
}

TEST(Pose, TrajectoryInterpolatesWithRealFractions) {
  Trajectory traj({{1000, se3_from_xyzrpy(0, 0, 0, 0, 0, 0)}, {2000, se3_from_xyzrpy(10, 0, 0, 0, 0, 1.0)}});
  Eigen::Isometry3d T;
  ASSERT_TRUE(traj.at(1250, &T));
  EXPECT_NEAR(T.translation().x(), 2.5, 1e-12);
  EXPECT_NEAR(to_pose2(T).yaw, 0.25, 1e-12);
  EXPECT_FALSE(traj.at(999, &T));
  EXPECT_FALSE(traj.at(2001, &T));
  ASSERT_TRUE(traj.at(2000, &T));
  EXPECT_NEAR(T.translation().x(), 10.0, 1e-12);
}

TEST(Pose, TrajectoryRefusesUnsortedStamps) {
  EXPECT_THROW(Trajectory({{2000, {}}, {1000, {}}}, "x.tum"), InputError);
  EXPECT_THROW(Trajectory({{1000, {}}, {1000, {}}}, "x.tum"), InputError);
}

TEST(Pose, WrapAngle) {
  EXPECT_NEAR(wrap_angle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrap_angle(-M_PI / 2 - 2 * M_PI), -M_PI / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(0.1), 0.1, 1e-15);
}

}  // namespace
}  // namespace steadymap
