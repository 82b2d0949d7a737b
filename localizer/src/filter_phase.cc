#include "filter_phase.h"

#include <algorithm>
#include <cmath>

#include "rng.h"

namespace steadymap::internal {

ReseedExtent reseed_extent(const StatusConfig& c, std::size_t round) {
  const double growth = std::pow(c.recovery_radius_growth, static_cast<double>(round));
  ReseedExtent e;
  e.half_side = std::min(c.recovery_radius_initial * growth, c.recovery_radius_max);
  e.yaw_half_width = std::min(0.5 * kTwoPi, c.recovery_yaw_initial * growth);
  return e;
}

void FilterPhase::initialise() {
  tracker_.reset(LocalizationStatus::kInitializing);
  anchor_.reset();
  converged_bad_updates_ = 0;
  recovery_round_ = 0;
  last_reseed_update_ = 0;
}

LocalizationStatus FilterPhase::on_update(double match_fraction, bool converged, const Pose2& estimate, std::string* why) {
  const bool accepted = converged && match_fraction >= config_.accept_match_fraction;
  converged_bad_updates_ = (converged && !accepted) ? converged_bad_updates_ + 1 : 0;
  const LocalizationStatus before = tracker_.status();
  const LocalizationStatus after = tracker_.on_update(match_fraction, converged, why);
  if (after == LocalizationStatus::kLost && before != LocalizationStatus::kLost) recovery_round_ = 0;
  // The anchor of a re-seeding: only a pose the search would accept, not a lost cloud's wrong mode
  // nor a kidnapped one that still matches a little (its yaw, propagated, would carry it away).
  if (accepted && after == LocalizationStatus::kTracking) anchor_ = estimate;
  return after;
}

bool FilterPhase::reseed_due(std::size_t update, bool accepted) const {
  if (status() != LocalizationStatus::kLost) return false;
  const bool entering = tracker_.lost_updates() <= 1;
  // Converged, yet the scans keep not matching there (at the map's resolution).
  const bool wrong_mode = converged_bad_updates_ >= config_.lost_after_bad_updates;
  // Searched for recovery_interval updates and what it found is not accepted (spread out, or
  // converged where the scan does not match).
  const bool stalled = update - last_reseed_update_ >= config_.recovery_interval && !accepted;
  return entering || wrong_mode || stalled;
}

ReseedExtent FilterPhase::reseed(std::size_t update) {
  const ReseedExtent e = reseed_extent(config_, recovery_round_);
  ++recovery_round_;
  last_reseed_update_ = update;
  return e;
}

void FilterPhase::move_anchor(const MotionStep& step) {
  if (anchor_) apply_motion(step, 0.0, 0.0, 0.0, &anchor_->x, &anchor_->y, &anchor_->yaw);
}

}  // namespace steadymap::internal
