#pragma once
// The particle set (structure of arrays), weight normalisation, systematic resampling and the
// weighted estimate. All reductions run in index order, so they do not depend on threads.
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "steadymap/formats/core/pose.h"

namespace steadymap::internal {

struct Particles {
  std::vector<double> x, y, yaw;  ///< World frame [m, m, rad].
  std::vector<double> log_w;      ///< Normalised log-weights.
  std::vector<double> w;          ///< Normalised weights (Σ w = 1), kept in step with log_w.

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n);
  void set_uniform_weights();
};

/// Normalises log_w in place (log-sum-exp), fills w and returns the ESS 1 / Σ w².
/// Non-finite log-weights get weight 0; if all are, the weights become uniform.
double normalise_weights(Particles* p);

/// Systematic (low-variance) resampling: parents[i] = the particle that slot i copies, for the
/// comb u0/N + i/N with u0 ∈ [0, 1). parents is sorted ascending.
std::vector<std::size_t> systematic_resample(const std::vector<double>& w, double u0);
/// The same with a comb of `count` teeth u0/count + i/count: resizes the set to count particles.
std::vector<std::size_t> systematic_resample(const std::vector<double>& w, double u0, std::size_t count);

/// Copies particles per parents (slot i ← parents[i]) and sets uniform weights.
void apply_resampling(const std::vector<std::size_t>& parents, Particles* p);

/// Weighted mean (circular for yaw) and covariance of (x, y, yaw), yaw deviations wrapped.
void weighted_estimate(const Particles& p, Pose2* mean, Eigen::Matrix3d* covariance);

}  // namespace steadymap::internal
