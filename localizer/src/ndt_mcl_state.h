#pragma once
// The private state of NdtMcl, shared by ndt_mcl.cc (set-up, prediction, estimate) and
// ndt_mcl_update.cc (measurement update, resampling, recovery): the filter's phase (its state
// machine, filter_phase.h), the particles, what the last update reports and the update's scratch.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "filter_phase.h"
#include "measurement_model.h"
#include "motion_model.h"
#include "particles.h"
#include "steadymap/localizer/ndt_mcl.h"
#include "worker_pool.h"

namespace steadymap {
namespace internal {

/// Particles of a search (uniform initialisation, recovery re-seeding): see NdtMclConfig::search_particles.
inline std::size_t search_particle_count(const NdtMclConfig& c) { return std::max(c.num_particles, c.search_particles); }

/// Counters that index the random streams (rng.h): each event draws from its own stream, the
/// counter of its kind of event.
struct StreamCounters {
  std::uint64_t initialisations = 0, predictions = 0, resamplings = 0, reseedings = 0;
};

/// What one update computes for its own steps, reset when the next begins. `refined` outlives the
/// update: estimate() reports it until the next predict() or update.
struct UpdateScratch {
  bool used_coarse = false;  ///< This update scores at the coarse level.
  /// The refined estimate of this update (RefinementConfig), when its fit was accepted.
  std::optional<Pose2> refined;
  double pending_dz = 0.0;  ///< The refinement's height correction of this update, until the status is judged [m].
  std::vector<PreparedScanCell> fine_scan;    ///< The scan at the map's resolution.
  std::vector<PreparedScanCell> match_scan;   ///< Its cells that constrain x, y (not horizontal).
  std::vector<PreparedScanCell> coarse_scan;  ///< The scan at the coarse level (when used).
  std::vector<ParticleFit> fits;              ///< Per particle, of the scan.

  void reset() {
    used_coarse = false;
    refined.reset();
    pending_dz = 0.0;
    fine_scan.clear();
    match_scan.clear();
    coarse_scan.clear();
    fits.clear();
  }
};

}  // namespace internal

struct NdtMcl::State {
  State(const NdtMclConfig& config, const NdtMapView& map)
      : pool(config.num_threads),
        fine(config.measurement, map, false),
        coarse(config.measurement, map, true),
        phase(config.status) {}

  internal::WorkerPool pool;
  internal::MeasurementModel fine, coarse;  ///< The map's resolution and its coarse level.

  internal::FilterPhase phase;  ///< Uninitialised, initialising, tracking or lost, and the recovery's memory.
  internal::Particles particles;
  internal::SharedAttitude attitude;  ///< z, roll, pitch from the odometry (z with the refinement's and the ground's corrections).
  internal::StreamCounters streams;

  // What estimate() reports besides the particles.
  std::string message = "not initialised";
  double ess = 0.0;
  double match_fraction = 0.0;
  std::size_t scan_cells = 0;
  std::size_t updates = 0;  ///< Weight-changing updates since the initialisation.
  bool resampled = false;

  internal::UpdateScratch scratch;
};

}  // namespace steadymap
