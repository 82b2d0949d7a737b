// The status state machine (status_tracker.h): a search ends only at an accepted pose (converged
// and matching accept_match_fraction), tracking is lost after lost_after_bad_updates bad updates
// (below min_match_fraction, or below relative_match_fraction of the recent level), and a lost
// filter recovers after recovered_after_good_updates accepted updates.
#include <gtest/gtest.h>

#include <string>

#include "status_tracker.h"

namespace steadymap::internal {
namespace {

StatusConfig config() {
  StatusConfig c;  // min 0.2, accept 0.5
  c.lost_after_bad_updates = 3;
  c.recovered_after_good_updates = 2;
  c.max_initialising_updates = 5;
  return c;
}

TEST(StatusTracker, ASearchEndsOnlyWhereTheScanMatchesWellEnough) {
  StatusTracker t(config());
  t.reset(LocalizationStatus::kInitializing);
  std::string why;
  // Converged on a place that matches 40 %: a self-similar street's wrong place, not accepted.
  EXPECT_EQ(t.on_update(0.4, true, &why), LocalizationStatus::kInitializing);
  EXPECT_EQ(why, "converged where the scan does not match well enough yet");
  // Matching well but spread out: not yet.
  EXPECT_EQ(t.on_update(0.9, false, &why), LocalizationStatus::kInitializing);
  EXPECT_EQ(t.on_update(0.6, true, &why), LocalizationStatus::kTracking);
}

TEST(StatusTracker, TrackingIsLostBelowTheMinimumAndRecoversWhenAccepted) {
  StatusTracker t(config());
  t.reset(LocalizationStatus::kInitializing);
  std::string why;
  ASSERT_EQ(t.on_update(0.8, true, &why), LocalizationStatus::kTracking);
  // 30 % is below the acceptance bar but above the minimum: still tracking.
  for (int i = 0; i < 5; ++i) EXPECT_EQ(t.on_update(0.3, true, &why), LocalizationStatus::kTracking);
  EXPECT_EQ(t.on_update(0.1, true, &why), LocalizationStatus::kTracking);
  EXPECT_EQ(t.on_update(0.1, true, &why), LocalizationStatus::kTracking);
  EXPECT_EQ(t.on_update(0.1, true, &why), LocalizationStatus::kLost);
  // Lost: matching 40 % does not count, two accepted updates in a row do.
  EXPECT_EQ(t.on_update(0.4, true, &why), LocalizationStatus::kLost);
  EXPECT_EQ(t.on_update(0.7, true, &why), LocalizationStatus::kLost);
  EXPECT_EQ(t.on_update(0.4, true, &why), LocalizationStatus::kLost);  // the run starts over
  EXPECT_EQ(t.on_update(0.7, true, &why), LocalizationStatus::kLost);
  EXPECT_EQ(t.on_update(0.7, true, &why), LocalizationStatus::kTracking);
}

// After a long run at 85 %, a kidnapped filter matching 30 % is bad (the bar is clamped to
// accept_match_fraction = 0.5 at most); without the relative rule 30 % stays good.
TEST(StatusTracker, LossIsJudgedAgainstTheRecentLevel) {
  for (double relative : {0.5, 0.0}) {
    StatusConfig c = config();
    c.relative_match_fraction = relative;
    StatusTracker t(c);
    t.reset(LocalizationStatus::kInitializing);
    std::string why;
    for (int i = 0; i < 300; ++i) ASSERT_NE(t.on_update(0.85, true, &why), LocalizationStatus::kLost);
    EXPECT_NEAR(t.bad_below(), relative > 0 ? 0.425 : 0.2, 0.01);
    LocalizationStatus s = LocalizationStatus::kTracking;
    for (int i = 0; i < 3; ++i) s = t.on_update(0.3, true, &why);
    EXPECT_EQ(s, relative > 0 ? LocalizationStatus::kLost : LocalizationStatus::kTracking);
  }
}

TEST(StatusTracker, ASearchThatNeverConvergesIsLost) {
  StatusTracker t(config());
  t.reset(LocalizationStatus::kInitializing);
  std::string why;
  for (int i = 0; i < 4; ++i) EXPECT_EQ(t.on_update(0.4, true, &why), LocalizationStatus::kInitializing);
  EXPECT_EQ(t.on_update(0.4, true, &why), LocalizationStatus::kLost);
}

}  // namespace
}  // namespace steadymap::internal
