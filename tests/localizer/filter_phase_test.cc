// The filter's phase machine (filter_phase.h): entering lost re-seeds and starts the rounds at 0,
// the re-seeding square grows per round, a lost search re-seeds again when it stalls or converges
// where the scan does not match, and only an accepted tracking estimate becomes the anchor.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "filter_phase.h"

namespace steadymap::internal {
namespace {

StatusConfig config() {
  StatusConfig c;  // min 0.2, accept 0.5; recovery 5 m ·2 up to 20 m, yaw π/4 ·2 up to π
  c.lost_after_bad_updates = 3;
  c.recovered_after_good_updates = 2;
  c.max_initialising_updates = 5;
  c.recovery_interval = 4;
  return c;
}

const Pose2 kA{10.0, 20.0, 0.5}, kB{-3.0, 4.0, 1.0}, kC{7.0, -8.0, -0.25};

/// Tracking at kA (one accepted update), then three bad, not converged updates: lost.
FilterPhase lost_after_tracking_at_a() {
  FilterPhase phase(config());
  phase.initialise();
  std::string why;
  EXPECT_EQ(phase.on_update(0.8, true, kA, &why), LocalizationStatus::kTracking);
  EXPECT_EQ(phase.on_update(0.1, false, kB, &why), LocalizationStatus::kTracking);
  EXPECT_EQ(phase.on_update(0.1, false, kB, &why), LocalizationStatus::kTracking);
  EXPECT_EQ(phase.on_update(0.1, false, kB, &why), LocalizationStatus::kLost);
  EXPECT_EQ(why, "3 consecutive scans did not match the map: re-seeding");
  return phase;
}

TEST(FilterPhase, StartsUninitialisedAndInitialisesToASearch) {
  FilterPhase phase(config());
  EXPECT_EQ(phase.status(), LocalizationStatus::kUninitialized);
  EXPECT_FALSE(phase.searching());
  phase.initialise();
  EXPECT_EQ(phase.status(), LocalizationStatus::kInitializing);
  EXPECT_TRUE(phase.searching());
  EXPECT_FALSE(phase.anchor().has_value());
  EXPECT_FALSE(phase.reseed_due(0, false));  // only a lost filter re-seeds
}

TEST(FilterPhase, ReseedExtentGrowsPerRoundUpToTheLimits) {
  const StatusConfig c;  // 5 m, ×2, up to 20 m; π/4, ×2, up to π
  const double expected_side[] = {5.0, 10.0, 20.0, 20.0};
  const double expected_yaw[] = {0.785398, 1.570796, 3.141592, 3.141592653589793};
  for (std::size_t round = 0; round < 4; ++round) {
    const ReseedExtent e = reseed_extent(c, round);
    EXPECT_DOUBLE_EQ(e.half_side, expected_side[round]) << "round " << round;
    EXPECT_DOUBLE_EQ(e.yaw_half_width, expected_yaw[round]) << "round " << round;
  }
}

TEST(FilterPhase, FromTrackingALossReseedsAroundTheAnchorInGrowingRounds) {
  FilterPhase phase = lost_after_tracking_at_a();
  EXPECT_TRUE(phase.searching());
  // The anchor is the accepted tracking estimate, not the bad updates' estimates.
  ASSERT_TRUE(phase.anchor().has_value());
  EXPECT_EQ(phase.anchor()->x, kA.x);
  EXPECT_EQ(phase.anchor()->y, kA.y);
  // Entering lost: due at once, round 0.
  EXPECT_TRUE(phase.reseed_due(4, false));
  EXPECT_DOUBLE_EQ(phase.reseed(4).half_side, 5.0);
  std::string why;
  EXPECT_EQ(phase.on_update(0.1, false, kB, &why), LocalizationStatus::kLost);
  // Not again before recovery_interval (4) updates of search, nor when the search is accepted.
  EXPECT_FALSE(phase.reseed_due(5, false));
  EXPECT_FALSE(phase.reseed_due(7, false));
  EXPECT_TRUE(phase.reseed_due(8, false));
  EXPECT_FALSE(phase.reseed_due(8, true));
  EXPECT_DOUBLE_EQ(phase.reseed(8).half_side, 10.0);
  EXPECT_DOUBLE_EQ(phase.reseed(12).half_side, 20.0);
  const ReseedExtent last = phase.reseed(16);
  EXPECT_DOUBLE_EQ(last.half_side, 20.0);
  EXPECT_DOUBLE_EQ(last.yaw_half_width, 3.141592653589793);
}

TEST(FilterPhase, ALostCloudConvergedWhereTheScanDoesNotMatchReseeds) {
  FilterPhase phase = lost_after_tracking_at_a();
  phase.reseed(4);
  std::string why;
  // Converged at 30 % (not accepted): the third such update in a row is a wrong mode.
  phase.on_update(0.3, true, kB, &why);
  phase.on_update(0.3, true, kB, &why);
  EXPECT_FALSE(phase.reseed_due(6, false));
  phase.on_update(0.3, true, kB, &why);
  EXPECT_TRUE(phase.reseed_due(7, false));
  EXPECT_EQ(phase.anchor()->x, kA.x);  // a lost cloud's wrong mode is no anchor
}

TEST(FilterPhase, RecoveryMakesANewAnchorAndTheNextLossStartsAtRoundZero) {
  FilterPhase phase = lost_after_tracking_at_a();
  phase.reseed(4);
  phase.reseed(8);
  std::string why;
  EXPECT_EQ(phase.on_update(0.7, true, kC, &why), LocalizationStatus::kLost);
  EXPECT_EQ(phase.anchor()->x, kA.x);  // accepted, but not tracking yet
  EXPECT_EQ(phase.on_update(0.7, true, kC, &why), LocalizationStatus::kTracking);
  EXPECT_EQ(phase.anchor()->x, kC.x);
  EXPECT_FALSE(phase.reseed_due(100, false));
  for (int i = 0; i < 3; ++i) phase.on_update(0.1, false, kB, &why);
  ASSERT_EQ(phase.status(), LocalizationStatus::kLost);
  EXPECT_TRUE(phase.reseed_due(15, false));
  EXPECT_DOUBLE_EQ(phase.reseed(15).half_side, 5.0);
  // An initialisation forgets it all.
  phase.initialise();
  EXPECT_EQ(phase.status(), LocalizationStatus::kInitializing);
  EXPECT_FALSE(phase.anchor().has_value());
}

TEST(FilterPhase, TheAnchorMovesOnWithTheOdometry) {
  FilterPhase phase = lost_after_tracking_at_a();
  // 1 m forward and a quarter turn left, from kA's heading.
  const MotionStep step = prepare_motion(se3_from_xyzrpy(1.0, 0.0, 0.0, 0.0, 0.0, 1.5707963267948966), {}, MotionModelConfig{});
  phase.move_anchor(step);
  EXPECT_NEAR(phase.anchor()->x, kA.x + std::cos(kA.yaw), 1e-12);
  EXPECT_NEAR(phase.anchor()->y, kA.y + std::sin(kA.yaw), 1e-12);
  EXPECT_NEAR(phase.anchor()->yaw, kA.yaw + 1.5707963267948966, 1e-12);
}

}  // namespace
}  // namespace steadymap::internal
