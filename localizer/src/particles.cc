#include "particles.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace steadymap::internal {

void Particles::resize(std::size_t n) {
  x.assign(n, 0.0);
  y.assign(n, 0.0);
  yaw.assign(n, 0.0);
  set_uniform_weights();
}

void Particles::set_uniform_weights() {
  const double n = static_cast<double>(x.size());
  log_w.assign(x.size(), -std::log(n));
  w.assign(x.size(), 1.0 / n);
}

double normalise_weights(Particles* p) {
  double max_log = -std::numeric_limits<double>::infinity();
  for (double l : p->log_w) {
    if (std::isfinite(l)) max_log = std::max(max_log, l);
  }
  if (!std::isfinite(max_log)) {
    p->set_uniform_weights();
    return static_cast<double>(p->size());
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < p->size(); ++i) {
    p->w[i] = std::isfinite(p->log_w[i]) ? std::exp(p->log_w[i] - max_log) : 0.0;
    sum += p->w[i];
  }
  double sum_sq = 0.0;
  const double log_sum = std::log(sum) + max_log;
  for (std::size_t i = 0; i < p->size(); ++i) {
    p->w[i] /= sum;
    sum_sq += p->w[i] * p->w[i];
    p->log_w[i] = p->w[i] > 0.0 ? p->log_w[i] - log_sum : -std::numeric_limits<double>::infinity();
  }
  return 1.0 / sum_sq;
}

std::vector<std::size_t> systematic_resample(const std::vector<double>& w, double u0) {
  return systematic_resample(w, u0, w.size());
}

std::vector<std::size_t> systematic_resample(const std::vector<double>& w, double u0, std::size_t count) {
  const std::size_t n = w.size();
  if (n == 0) return {};  // nothing to copy from
  std::vector<std::size_t> parents(count);
  double cumulative = w[0];
  std::size_t j = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const double u = (u0 + static_cast<double>(i)) / static_cast<double>(count);
    while (cumulative <= u && j + 1 < n) cumulative += w[++j];  // smallest j with Σ_{≤j} w > u
    parents[i] = j;
  }
  return parents;
}

void apply_resampling(const std::vector<std::size_t>& parents, Particles* p) {
  Particles out;
  out.resize(parents.size());
  for (std::size_t i = 0; i < parents.size(); ++i) {
    out.x[i] = p->x[parents[i]];
    out.y[i] = p->y[parents[i]];
    out.yaw[i] = p->yaw[parents[i]];
  }
  *p = std::move(out);
}

void weighted_estimate(const Particles& p, Pose2* mean, Eigen::Matrix3d* covariance) {
  double mx = 0, my = 0, ms = 0, mc = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    mx += p.w[i] * p.x[i];
    my += p.w[i] * p.y[i];
    ms += p.w[i] * std::sin(p.yaw[i]);
    mc += p.w[i] * std::cos(p.yaw[i]);
  }
  *mean = {mx, my, std::atan2(ms, mc)};
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector3d d(p.x[i] - mx, p.y[i] - my, wrap_angle(p.yaw[i] - mean->yaw));
    cov.noalias() += p.w[i] * d * d.transpose();
  }
  *covariance = cov;
}

}  // namespace steadymap::internal
