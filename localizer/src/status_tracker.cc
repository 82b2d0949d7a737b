#include "status_tracker.h"

#include <algorithm>

namespace steadymap::internal {

void StatusTracker::reset(LocalizationStatus status) {
  status_ = status;
  initialising_updates_ = bad_updates_ = good_updates_ = lost_updates_ = 0;
  match_level_ = 0.0;
}

double StatusTracker::bad_below() const {
  const double relative = config_.relative_match_fraction * match_level_;
  return std::max(config_.min_match_fraction, std::min(config_.accept_match_fraction, relative));
}

LocalizationStatus StatusTracker::on_update(double match_fraction, bool converged, std::string* why) {
  const bool good = match_fraction >= (status_ == LocalizationStatus::kTracking ? bad_below() : config_.min_match_fraction);
  const bool accepted = converged && match_fraction >= config_.accept_match_fraction;
  switch (status_) {
    case LocalizationStatus::kUninitialized:
      *why = "not initialised";
      break;
    case LocalizationStatus::kInitializing:
      if (accepted) {
        status_ = LocalizationStatus::kTracking;
        *why = "converged after " + std::to_string(initialising_updates_ + 1) + " updates";
      } else if (++initialising_updates_ >= config_.max_initialising_updates) {
        status_ = LocalizationStatus::kLost;
        lost_updates_ = 1;
        *why = "not converged after " + std::to_string(initialising_updates_) + " updates: re-seeding";
      } else {
        *why = !converged ? (good ? "matching, particles not converged yet" : "particles not converged yet")
                          : "converged where the scan does not match well enough yet";
      }
      break;
    case LocalizationStatus::kTracking:
      bad_updates_ = good ? 0 : bad_updates_ + 1;
      // The level follows the good updates only: a kidnapped filter's low matches do not lower the bar.
      if (good) match_level_ += (match_fraction - match_level_) / static_cast<double>(config_.match_level_updates);
      if (bad_updates_ >= config_.lost_after_bad_updates) {
        status_ = LocalizationStatus::kLost;
        lost_updates_ = 1;
        good_updates_ = 0;
        *why = std::to_string(bad_updates_) + " consecutive scans did not match the map: re-seeding";
      } else {
        *why = good ? "scan matches the map" : "scan does not match the map well";
      }
      break;
    case LocalizationStatus::kLost:
      good_updates_ = accepted ? good_updates_ + 1 : 0;
      if (good_updates_ >= config_.recovered_after_good_updates) {
        status_ = LocalizationStatus::kTracking;
        *why = "recovered after " + std::to_string(lost_updates_) + " lost updates";
        lost_updates_ = 0;
        bad_updates_ = 0;
      } else {
        ++lost_updates_;
        *why = "lost for " + std::to_string(lost_updates_) + " updates: re-seeding";
      }
      break;
  }
  return status_;
}

}  // namespace steadymap::internal
