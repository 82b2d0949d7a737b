#pragma once
// NDT-MCL (Saarinen et al. 2013) on an NDT-OM archive, as used by the paper (§V): a particle filter
// over the planar state (x, y, ψ) in the map (world) frame; roll and pitch come from the
// odometry, and so does z, corrected while tracking by the refinement's fit to flat map cells and
// while lost by following the ground (RefinementConfig).
// Use:
//
//   auto map = std::make_shared<steadymap::NdtMapView>("map.h5");
//   steadymap::NdtMcl mcl(config, map);
//   // or, without a file: steadymap::NdtMcl mcl(config, std::make_shared<const steadymap::NdtMap>(builder.finish()));
//   mcl.initialize_uniform(T_world_vehicle0);          // ±20 m, [0, 2π) (the paper's set-up)
//   for each scan:  mcl.predict(T_prev_curr);  result = mcl.update(points_vehicle);
//
// Deterministic: the same config (seed) and inputs give the same estimates for any num_threads.
// Bad situations (empty scans, odometry gaps, leaving the map) give a status and a message, never
// an exception; only a bad config or an unreadable archive throws InputError.
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "steadymap/localizer/localization_result.h"
#include "steadymap/localizer/ndt_map_view.h"
#include "steadymap/localizer/ndt_mcl_config.h"
#include "steadymap/localizer/scan_ndt.h"

namespace steadymap {
namespace internal {
struct PreparedScanCell;
}

class NdtMcl {
 public:
  /// Throws InputError naming the field when the config is invalid. `map` is shared: the filter
  /// calls its prepare() before each update.
  NdtMcl(const NdtMclConfig& config, std::shared_ptr<NdtMapView> map);
  /// Opens the archive with config.map.
  NdtMcl(const NdtMclConfig& config, const std::string& archive_path);
  /// Runs on a map in memory (MapBuilder::finish, read_map) with config.map; no file is touched.
  NdtMcl(const NdtMclConfig& config, std::shared_ptr<const NdtMap> map);
  ~NdtMcl();
  NdtMcl(const NdtMcl&) = delete;
  NdtMcl& operator=(const NdtMcl&) = delete;

  /// Particles uniform in x, y ∈ ±half_extent around T_world_vehicle's position and yaw in
  /// [yaw_min, yaw_max), max(num_particles, search_particles) of them (a search); z, roll, pitch
  /// taken from T_world_vehicle (world frame).
  void initialize_uniform(const Eigen::Isometry3d& T_world_vehicle, const UniformInit& init = {});
  /// num_particles particles Gaussian around T_world_vehicle (world frame); z, roll, pitch taken
  /// from it. The filter still starts initialising: it tracks once the pose is accepted.
  void initialize_gaussian(const Eigen::Isometry3d& T_world_vehicle, const GaussianInit& init = {});

  /// Moves every particle by the odometry increment T_prev_curr (pose of the current vehicle frame
  /// in the previous one) with the motion model's noise. A non-finite increment is ignored and
  /// reported in the message; one longer than motion.gap_translation is applied and reported.
  void predict(const Eigen::Isometry3d& T_prev_curr);

  /// Weighs the particles by the scan (points in the vehicle frame, metres, already filtered by
  /// the caller), refines the estimate against the scan and shifts the cloud onto it
  /// (RefinementConfig: while tracking, or once a search has converged), judges the status at
  /// that pose, resamples when the ESS falls below the threshold (every update while searching)
  /// and re-seeds while lost. A scan without usable cells leaves the weights unchanged.
  LocalizationResult update(const Eigen::Ref<const Eigen::Matrix3Xf>& points_vehicle);
  LocalizationResult update(const std::vector<Eigen::Vector3f>& points_vehicle);

  /// The current estimate (cheap: a pass over the particles).
  LocalizationResult estimate() const;

  const NdtMclConfig& config() const { return config_; }
  const NdtMapView& map() const { return *map_; }
  /// Particle states (x, y [m], yaw [rad], world frame) and normalised weights, for inspection.
  std::vector<Eigen::Vector3d> particle_states() const;
  std::vector<double> particle_weights() const;
  /// Counts of the last scan conversion.
  const ScanNdtStats& last_scan_stats() const { return scan_stats_; }

 private:
  struct State;
  void finish_initialisation(const Eigen::Isometry3d& T_world_vehicle);
  void score_particles(const std::vector<internal::PreparedScanCell>& scan);
  void update_status(const MapPrepareStats& map_stats);
  void resample_if_needed();
  void roughen();
  void recover();
  std::string refine_estimate();  ///< Returns the status message's part about the fit.
  std::string follow_ground(const std::vector<ScanCell>& cells);  ///< A search's z from the ground; message part.
  bool use_coarse_level() const;

  NdtMclConfig config_;
  std::shared_ptr<NdtMapView> map_;
  ScanNdtBuilder scan_builder_, coarse_scan_builder_;
  ScanNdtStats scan_stats_;
  std::unique_ptr<State> state_;
};

}  // namespace steadymap
