// evaluate against hand-computed ATE / RPE, with missing and extra stamps.
#include <gtest/gtest.h>

#include "steadymap/formats/core/error.h"
#include "steadymap/inspectors/evaluation.h"

namespace steadymap {
namespace {

StampedPose at(double t_s, double x, double y, double yaw = 0) {
  return {static_cast<Timestamp>(t_s * 1e6), to_isometry(Pose2{x, y, yaw})};
}

TEST(Evaluation, HandComputedAteAndRpe) {
  const Trajectory reference({at(0, 0, 0), at(1, 1, 0), at(2, 2, 0), at(3, 3, 0)});
  // t = -1 and t = 5 lie outside the reference: not associated. t = 0.5 is 1 m off to the side.
  const Trajectory estimate({at(-1, 0, 0), at(0.5, 0.5, 1.0), at(1.5, 1.5, 0), at(2.5, 2.5, 0), at(5, 9, 9)});
  EvaluationConfig config;
  config.convergence_threshold = 0.5;
  config.convergence_window = 1.0;
  const EvaluationResult r = evaluate_trajectory(estimate, reference, config);
  EXPECT_EQ(r.estimates, 5u);
  EXPECT_EQ(r.associated, 3u);
  EXPECT_NEAR(r.ate_rmse, std::sqrt(1.0 / 3.0), 1e-9);
  EXPECT_NEAR(r.ate_mean, 1.0 / 3.0, 1e-9);
  EXPECT_NEAR(r.ate_max, 1.0, 1e-9);
  EXPECT_NEAR(r.ate_xy_rmse, r.ate_rmse, 1e-12);  // a planar trajectory
  // Consecutive pairs: reference moves (1, 0) each time, the estimate (1, −1) then (1, 0).
  EXPECT_NEAR(r.rpe_rmse, std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(r.rpe_yaw_rmse, 0.0, 1e-9);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.convergence_time, 1.0, 1e-9);
  EXPECT_NEAR(r.ate_rmse_converged, 0.0, 1e-9);
}

TEST(Evaluation, RotationErrorShowsInRpe) {
  const Trajectory reference({at(0, 0, 0), at(1, 0, 0, 0.0), at(2, 0, 0, 0.0)});
  const Trajectory estimate({at(0, 0, 0, 0.0), at(1, 0, 0, 0.1), at(2, 0, 0, 0.1)});
  const EvaluationResult r = evaluate_trajectory(estimate, reference);
  EXPECT_NEAR(r.ate_rmse, 0.0, 1e-12);
  EXPECT_NEAR(r.rpe_yaw_rmse, std::sqrt(0.01 / 2), 1e-9);
}

TEST(Evaluation, NeverConvergedWhenErrorStaysLarge) {
  const Trajectory reference({at(0, 0, 0), at(10, 10, 0)});
  const Trajectory estimate({at(1, 1, 5), at(5, 5, 5), at(9, 9, 5)});
  const EvaluationResult r = evaluate_trajectory(estimate, reference);
  EXPECT_FALSE(r.converged);
  EXPECT_NEAR(r.ate_rmse, 5.0, 1e-9);
}

// A uniform start cloud's mean sits on the known initial pose, near the truth for the first
// seconds; a run that then drifts off for good has not converged. One that comes back has, from then.
TEST(Evaluation, ConvergenceIsLostWhenTheErrorLeavesForAWindowAndRegainedOnReturn) {
  std::vector<StampedPose> ref, good_then_gone, gone_then_back, short_excursion;
  for (int k = 0; k <= 20; ++k) {
    const double t = k;  // 1 Hz, 21 s
    ref.push_back(at(t, t, 0));
    good_then_gone.push_back(at(t, t, k < 5 ? 0.1 : 4.0));         // good for 0-4 s, then 4 m off to the end
    gone_then_back.push_back(at(t, t, k < 5 ? 0.1 : k < 12 ? 4.0 : 0.2));  // good, off 5-11 s, back from 12 s
    short_excursion.push_back(at(t, t, k == 8 || k == 9 ? 4.0 : 0.1));     // off for 2 s (< the 3 s window)
  }
  EvaluationConfig config;  // threshold 1 m, window 3 s
  const Trajectory reference(ref);
  EXPECT_FALSE(evaluate_trajectory(Trajectory(good_then_gone), reference, config).converged);
  const EvaluationResult back = evaluate_trajectory(Trajectory(gone_then_back), reference, config);
  EXPECT_TRUE(back.converged);
  EXPECT_NEAR(back.convergence_time, 12.0, 1e-9);
  EXPECT_NEAR(back.ate_rmse_converged, 0.2, 1e-9);
  const EvaluationResult excursion = evaluate_trajectory(Trajectory(short_excursion), reference, config);
  EXPECT_TRUE(excursion.converged);
  EXPECT_NEAR(excursion.convergence_time, 0.0, 1e-9);
}

TEST(Evaluation, HorizontalAteLeavesTheHeightOut) {
  const Trajectory reference({at(0, 0, 0), at(1, 1, 0)});
  Eigen::Isometry3d T0 = to_isometry(Pose2{0.3, 0.4, 0}), T1 = to_isometry(Pose2{1.0, 0.0, 0});
  T0.translation().z() = 2.0;  // 0.5 m off in xy and 2 m in z
  T1.translation().z() = -1.0;  // exact in xy, 1 m in z
  const EvaluationResult r = evaluate_trajectory(Trajectory({{0, T0}, {1000000, T1}}), reference);
  EXPECT_NEAR(r.ate_xy_rmse, std::sqrt(0.25 / 2), 1e-9);
  EXPECT_NEAR(r.ate_rmse, std::sqrt((0.25 + 4.0 + 1.0) / 2), 1e-9);
  EXPECT_NE(evaluation_to_text(r).find("ATE xy RMSE 0.3536 m"), std::string::npos) << evaluation_to_text(r);
}

TEST(Evaluation, HorizontalAteAfterConvergenceLeavesTheHeightOut) {
  // 1 Hz, 6 s: 3 m off in y for the first 2 s, then 0.3 m off in y and 0.4 m in z (0.5 m in 3-D,
  // under the 1 m threshold): converged at 2 s; from then 3-D 0.5 m, xy 0.3 m.
  std::vector<StampedPose> ref, est;
  for (int k = 0; k < 6; ++k) {
    ref.push_back(at(k, k, 0));
    StampedPose e = at(k, k, k < 2 ? 3.0 : 0.3);
    if (k >= 2) e.T_world_body.translation().z() = 0.4;
    est.push_back(e);
  }
  EvaluationConfig config;
  config.convergence_window = 2.0;
  const EvaluationResult r = evaluate_trajectory(Trajectory(est), Trajectory(ref), config);
  ASSERT_TRUE(r.converged);
  EXPECT_NEAR(r.convergence_time, 2.0, 1e-9);
  EXPECT_NEAR(r.ate_rmse_converged, 0.5, 1e-9);
  EXPECT_NEAR(r.ate_xy_rmse_converged, 0.3, 1e-9);
  EXPECT_NE(evaluation_to_json(r).find("\"ate_xy_rmse_converged\""), std::string::npos);
}

TEST(Evaluation, NothingAssociatedIsAnError) {
  const Trajectory reference({at(0, 0, 0), at(1, 1, 0)});
  const Trajectory estimate({at(5, 0, 0)});
  EXPECT_THROW(evaluate_trajectory(estimate, reference), InputError);
}

}  // namespace
}  // namespace steadymap
