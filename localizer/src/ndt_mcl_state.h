#pragma once
// The private state of NdtMcl, shared by ndt_mcl.cc (set-up, prediction, estimate) and
// ndt_mcl_update.cc (measurement update, resampling, recovery).
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "measurement_model.h"
#include "motion_model.h"
#include "particles.h"
#include "status_tracker.h"
#include "steadymap/localizer/ndt_mcl.h"
#include "worker_pool.h"

namespace steadymap {
namespace internal {

/// Particles of a search (uniform initialisation, recovery re-seeding): see NdtMclConfig::search_particles.
inline std::size_t search_particle_count(const NdtMclConfig& c) { return std::max(c.num_particles, c.search_particles); }

}  // namespace internal

struct NdtMcl::State {
  State(const NdtMclConfig& config, const NdtMapView& map)
      : pool(config.num_threads),
        fine(config.measurement, map, false),
        coarse(config.measurement, map, true),
        tracker(config.status) {}

  internal::WorkerPool pool;
  internal::MeasurementModel fine, coarse;  ///< The map's resolution and its coarse level.
  internal::StatusTracker tracker;
  internal::Particles particles;
  internal::SharedAttitude attitude;  ///< z, roll, pitch from the odometry (z with the refinement's and the ground's corrections).

  // Counters that index the random streams: each event draws from its own stream.
  std::uint64_t initialisations = 0, predictions = 0, resamplings = 0, reseedings = 0;

  std::string message = "not initialised";
  double ess = 0.0;
  double match_fraction = 0.0;
  std::size_t scan_cells = 0;
  std::size_t updates = 0;
  bool resampled = false;
  /// The estimate of the last accepted (converged, accept_match_fraction) tracking update, moved on by the odometry since: where
  /// recovery re-seeds (the odometry-propagated estimate).
  Pose2 last_good;
  bool has_last_good = false;
  std::size_t last_reseed_update = 0;  ///< Value of `updates` at the last recovery re-seeding.
  double recovery_round = 0;           ///< Re-seedings since the filter became lost.
  std::size_t converged_bad_updates = 0;  ///< Consecutive converged updates below accept_match_fraction.
  bool used_coarse = false;  ///< The last update scored at the coarse level.
  /// The refined estimate of the last update (RefinementConfig), valid until the next predict().
  Pose2 refined;
  bool has_refined = false;
  double pending_dz = 0.0;  ///< The refinement's height correction of this update, until the status is judged [m].

  std::vector<internal::PreparedScanCell> fine_scan;  ///< The current scan at the map's resolution.
  std::vector<internal::PreparedScanCell> match_scan; ///< Its cells that constrain x, y (not horizontal).
  std::vector<internal::PreparedScanCell> scan;       ///< The current scan at the coarse level (when used).
  std::vector<internal::ParticleFit> fits;       ///< Per particle, of the current scan.
};

}  // namespace steadymap
