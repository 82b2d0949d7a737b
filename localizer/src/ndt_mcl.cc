// NdtMcl: set-up, initialisation, prediction and the estimate. The update is in ndt_mcl_update.cc.
#include <cmath>
#include <cstdio>
#include <utility>

#include "ndt_mcl_state.h"
#include "rng.h"
#include "steadymap/formats/core/error.h"

namespace steadymap {
namespace {

std::shared_ptr<NdtMapView> checked(std::shared_ptr<NdtMapView> map) {
  if (!map) throw InputError("NdtMcl: map: expected an NdtMapView, found none");
  return map;
}

NdtMclConfig validated(const NdtMclConfig& config) {
  if (const std::string error = config.validate(); !error.empty()) throw InputError("NdtMclConfig: " + error);
  return config;
}

std::string format_metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f m", v);
  return buf;
}

}  // namespace

NdtMcl::NdtMcl(const NdtMclConfig& config, std::shared_ptr<NdtMapView> map)
    : config_(validated(config)),
      map_(checked(std::move(map))),
      scan_builder_(map_->voxel_size(), config_.measurement.scan_min_points, config_.measurement.scan_min_eigen_ratio),
      coarse_scan_builder_(map_->coarse_voxel_size(), config_.measurement.scan_min_points,
                           config_.measurement.scan_min_eigen_ratio),
      state_(new State(config_, *map_)) {}

NdtMcl::NdtMcl(const NdtMclConfig& config, const std::string& archive_path)
    : NdtMcl(config, std::make_shared<NdtMapView>(archive_path, validated(config).map)) {}

NdtMcl::NdtMcl(const NdtMclConfig& config, std::shared_ptr<const NdtMap> map)
    : NdtMcl(config, std::make_shared<NdtMapView>(std::move(map), validated(config).map)) {}

NdtMcl::~NdtMcl() = default;

void NdtMcl::initialize_uniform(const Eigen::Isometry3d& T_world_vehicle, const UniformInit& init) {
  State& s = *state_;
  const Pose2 centre = to_pose2(T_world_vehicle);
  const std::size_t n = internal::search_particle_count(config_);
  s.particles.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    internal::StreamRng rng(config_.seed, internal::RngPurpose::kInit, i, s.streams.initialisations);
    s.particles.x[i] = centre.x + rng.uniform(-init.half_extent, init.half_extent);
    s.particles.y[i] = centre.y + rng.uniform(-init.half_extent, init.half_extent);
    s.particles.yaw[i] = wrap_angle(rng.uniform(init.yaw_min, init.yaw_max));
  }
  finish_initialisation(T_world_vehicle);
  s.message = "initialised uniformly in ±" + format_metres(init.half_extent);
}

void NdtMcl::initialize_gaussian(const Eigen::Isometry3d& T_world_vehicle, const GaussianInit& init) {
  State& s = *state_;
  const Pose2 centre = to_pose2(T_world_vehicle);
  s.particles.resize(config_.num_particles);
  for (std::size_t i = 0; i < config_.num_particles; ++i) {
    internal::StreamRng rng(config_.seed, internal::RngPurpose::kInit, i, s.streams.initialisations);
    s.particles.x[i] = centre.x + init.sigma_xy * rng.normal();
    s.particles.y[i] = centre.y + init.sigma_xy * rng.normal();
    s.particles.yaw[i] = wrap_angle(centre.yaw + init.sigma_yaw * rng.normal());
  }
  finish_initialisation(T_world_vehicle);
  s.message = "initialised around the pose with σ = " + format_metres(init.sigma_xy);
}

void NdtMcl::finish_initialisation(const Eigen::Isometry3d& T_world_vehicle) {
  State& s = *state_;
  const Eigen::Vector3d rpy = internal::roll_pitch_yaw(T_world_vehicle.rotation());
  s.attitude = {T_world_vehicle.translation().z(), rpy[0], rpy[1]};
  s.particles.set_uniform_weights();
  s.phase.initialise();
  s.ess = static_cast<double>(s.particles.size());
  s.match_fraction = 0.0;
  s.scan_cells = 0;
  s.updates = 0;
  s.resampled = false;
  s.scratch.reset();
  ++s.streams.initialisations;
}

void NdtMcl::predict(const Eigen::Isometry3d& T_prev_curr) {
  State& s = *state_;
  if (s.phase.status() == LocalizationStatus::kUninitialized) {
    s.message = "prediction before initialisation: ignored";
    return;
  }
  s.scratch.refined.reset();
  const internal::MotionStep step = internal::prepare_motion(T_prev_curr, s.attitude, config_.motion);
  if (!step.finite) {
    s.message = "odometry increment is not finite: prediction ignored";
    return;
  }
  internal::Particles& p = s.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    internal::StreamRng rng(config_.seed, internal::RngPurpose::kMotion, i, s.streams.predictions);
    const double nx = step.sigma_x * rng.normal(), ny = step.sigma_y * rng.normal(), nyaw = step.sigma_yaw * rng.normal();
    internal::apply_motion(step, nx, ny, nyaw, &p.x[i], &p.y[i], &p.yaw[i]);
  }
  s.phase.move_anchor(step);
  s.attitude = step.next;
  ++s.streams.predictions;
  if (step.translation > config_.motion.gap_translation) {
    s.message = "odometry gap: increment of " + format_metres(step.translation) + " applied with σ_x = " +
                format_metres(step.sigma_x);
  }
}

LocalizationResult NdtMcl::estimate() const {
  const State& s = *state_;
  LocalizationResult r;
  r.status = s.phase.status();
  r.message = s.message;
  r.num_particles = s.particles.size();
  r.ess = s.ess;
  r.match_fraction = s.match_fraction;
  r.scan_cells = s.scan_cells;
  r.updates = s.updates;
  r.resampled = s.resampled;
  if (r.status == LocalizationStatus::kUninitialized) return r;
  internal::weighted_estimate(s.particles, &r.particle_mean, &r.covariance);
  r.refined = s.scratch.refined.has_value();
  r.pose = s.scratch.refined.value_or(r.particle_mean);
  r.T_world_vehicle = se3_from_xyzrpy(r.pose.x, r.pose.y, s.attitude.z, s.attitude.roll, s.attitude.pitch, r.pose.yaw);
  return r;
}

std::vector<Eigen::Vector3d> NdtMcl::particle_states() const {
  const internal::Particles& p = state_->particles;
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < p.size(); ++i) out.emplace_back(p.x[i], p.y[i], p.yaw[i]);
  return out;
}

std::vector<double> NdtMcl::particle_weights() const { return state_->particles.w; }

}  // namespace steadymap
