#pragma once
// The filter's phase (the status it reports) as a state machine, with every transition here and
// what the phases remember for the recovery (expanding re-seeding, StatusConfig):
//
//   uninitialised ──initialise()──▶ initialising        (any phase: the same, all memory forgotten)
//   initialising ──on_update: accepted──▶ tracking
//   initialising ──on_update: max_initialising_updates without acceptance──▶ lost
//   tracking ──on_update: lost_after_bad_updates bad updates──▶ lost
//   lost ──on_update: recovered_after_good_updates accepted updates──▶ tracking
//   lost ──reseed()──▶ lost                              (the next round's square is larger)
//
// The rules of good, bad and accepted are StatusTracker's (status_tracker.h). Entering lost starts
// the recovery rounds at 0; an accepted tracking estimate becomes the anchor of a re-seeding and
// moves on with the odometry (move_anchor).
#include <cstddef>
#include <optional>
#include <string>

#include "motion_model.h"
#include "status_tracker.h"
#include "steadymap/formats/core/pose.h"
#include "steadymap/localizer/ndt_mcl_config.h"

namespace steadymap::internal {

/// Where a re-seeding draws: x, y in ±half_side around the anchor, yaw in ±yaw_half_width of its yaw.
struct ReseedExtent {
  double half_side = 0.0;       ///< [m]
  double yaw_half_width = 0.0;  ///< [rad]
};

/// The extent of re-seeding round `round` (0 for the first since the filter became lost):
/// recovery_radius_initial·growth^round up to recovery_radius_max, and
/// recovery_yaw_initial·growth^round up to π.
ReseedExtent reseed_extent(const StatusConfig& config, std::size_t round);

class FilterPhase {
 public:
  explicit FilterPhase(const StatusConfig& config) : config_(config), tracker_(config) {}

  // Transitions.
  /// Any phase → initialising: forgets the anchor, the recovery rounds and the counts of updates.
  void initialise();
  /// One judged (weight-changing) update: the estimate (world frame) with its match fraction and
  /// whether the cloud has converged. Moves the phase by StatusTracker's rules; entering lost
  /// starts the recovery rounds at 0; an accepted estimate while tracking becomes the anchor.
  /// *why explains the phase.
  LocalizationStatus on_update(double match_fraction, bool converged, const Pose2& estimate, std::string* why);
  /// While lost: records a re-seeding at update number `update` and returns this round's extent.
  ReseedExtent reseed(std::size_t update);

  // The odometry.
  /// Moves the anchor (when there is one) on by the odometry step, without noise.
  void move_anchor(const MotionStep& step);

  // Queries.
  LocalizationStatus status() const { return tracker_.status(); }
  /// Initialising or lost: the cloud searches (resampled every update, coarse level, re-seeded when lost).
  bool searching() const {
    return status() == LocalizationStatus::kInitializing || status() == LocalizationStatus::kLost;
  }
  /// Whether the lost filter re-seeds at update number `update`: on becoming lost; when the cloud
  /// has converged lost_after_bad_updates updates in a row where the scan does not match
  /// (accept_match_fraction); or when it has searched recovery_interval updates since the last
  /// re-seeding and `accepted` (converged and matching accept_match_fraction now) is false.
  bool reseed_due(std::size_t update, bool accepted) const;
  /// The last accepted tracking estimate moved on by the odometry since (world frame), if any.
  const std::optional<Pose2>& anchor() const { return anchor_; }

 private:
  StatusConfig config_;
  StatusTracker tracker_;
  std::optional<Pose2> anchor_;
  std::size_t converged_bad_updates_ = 0;  ///< Consecutive converged updates below accept_match_fraction.
  std::size_t recovery_round_ = 0;         ///< Re-seedings since the filter became lost.
  std::size_t last_reseed_update_ = 0;     ///< Update number of the last re-seeding.
};

}  // namespace steadymap::internal
