#pragma once
// The filter's health as a small state machine:
//   initializing ──accepted──▶ tracking ──lost_after_bad_updates bad──▶ lost
//   initializing ──max_initialising_updates without converging──▶ lost
//   lost ──recovered_after_good_updates accepted──▶ tracking
// "bad" (while tracking) = the estimate matches less than bad_below(): relative_match_fraction of
// the recent level of good updates, clamped to [min_match_fraction, accept_match_fraction];
// "accepted" = converged (the particle spread is below the configured position and yaw bounds)
// and the estimate matches at least accept_match_fraction of them.
// The rules only: the filter's phase machine (filter_phase.h) adds what the phases remember.
#include <cstddef>
#include <string>

#include "steadymap/localizer/localization_result.h"
#include "steadymap/localizer/ndt_mcl_config.h"

namespace steadymap::internal {

class StatusTracker {
 public:
  explicit StatusTracker(const StatusConfig& config) : config_(config) {}
  /// Starts over (after an initialisation).
  void reset(LocalizationStatus status);
  /// Accounts one weight-changing update with the estimate's match fraction; *why explains the status.
  LocalizationStatus on_update(double match_fraction, bool converged, std::string* why);
  LocalizationStatus status() const { return status_; }
  /// Consecutive updates spent lost so far (drives the recovery radius); 0 unless lost.
  std::size_t lost_updates() const { return lost_updates_; }
  /// While tracking, an update below this match fraction is bad: relative_match_fraction of the
  /// recent level, within [min_match_fraction, accept_match_fraction].
  double bad_below() const;

 private:
  StatusConfig config_;
  LocalizationStatus status_ = LocalizationStatus::kUninitialized;
  std::size_t initialising_updates_ = 0, bad_updates_ = 0, good_updates_ = 0, lost_updates_ = 0;
  double match_level_ = 0.0;  ///< Running mean of the good tracking updates' match fraction.
};

}  // namespace steadymap::internal
