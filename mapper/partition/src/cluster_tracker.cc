#include "steadymap/partition/cluster_tracker.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "steadymap/formats/core/error.h"
#include "steadymap/partition/cluster_motion.h"

namespace steadymap {

std::string TrackerConfig::validate() const {
  if (!(gate > 0.0)) return "tracker.gate must be > 0";
  if (!(max_unseen > 0.0)) return "tracker.max_unseen must be > 0";
  if (!(velocity_window > 0.0)) return "tracker.velocity_window must be > 0";
  if (!(min_velocity_span > 0.0 && min_velocity_span <= velocity_window)) return "tracker.min_velocity_span must be in (0, velocity_window]";
  if (min_observations < 2) return "tracker.min_observations must be >= 2";
  if (!(icp_radius_start >= icp_radius_end && icp_radius_end > 0.0)) return "tracker.icp_radius_start must be >= icp_radius_end > 0";
  if (icp_iterations < 1) return "tracker.icp_iterations must be >= 1";
  if (!(icp_min_inliers >= 0.0 && icp_min_inliers <= 1.0)) return "tracker.icp_min_inliers must be in [0, 1]";
  if (!(icp_line_weight >= 0.0)) return "tracker.icp_line_weight must be >= 0";
  if (max_points < 3) return "tracker.max_points must be >= 3";
  if (!(position_noise >= 0.0)) return "tracker.position_noise must be >= 0";
  if (!(speed_confidence >= 0.0)) return "tracker.speed_confidence must be >= 0";
  if (!(label_motion_share >= 0.0 && label_motion_share <= 1.0)) return "tracker.label_motion_share must be in [0, 1]";
  if (label_motion_points < 0) return "tracker.label_motion_points must be >= 0";
  if (label_still_points < 0) return "tracker.label_still_points must be >= 0";
  if (!(moving_speed > 0.0)) return "tracker.moving_speed must be > 0";
  if (!(stop_speed >= 0.0 && stop_speed <= moving_speed)) return "tracker.stop_speed must be in [0, moving_speed]";
  if (!(small_extent >= 0.0)) return "tracker.small_extent must be >= 0";
  if (!(moving_speed_small > 0.0)) return "tracker.moving_speed_small must be > 0";
  if (!(stop_speed_small >= 0.0 && stop_speed_small <= moving_speed_small)) return "tracker.stop_speed_small must be in [0, moving_speed_small]";
  return "";
}

ClusterTracker::ClusterTracker(const TrackerConfig& config) : config_(config) {}

void ClusterTracker::restore(std::vector<Track> tracks, std::uint64_t next_id, Timestamp last_stamp, bool motion_labels_seen) {
  motion_labels_seen_ = motion_labels_seen;
  tracks_ = std::move(tracks);
  next_id_ = next_id;
  last_stamp_ = last_stamp;
}

namespace {

/// Least-squares line through values over times (seconds relative to any origin): its slope and
/// the standard error of the slope, from the residual scatter about the line, at least noise_floor
/// per coordinate [same unit as the values].
template <class V>
struct SlopeFit {
  V slope = V::Zero();
  double sigma = 0.0;
};

template <class V>
SlopeFit<V> fit_slope(const std::vector<double>& t, const std::vector<V>& v, double noise_floor) {
  const std::size_t n = t.size();
  double t_mean = 0.0;
  V v_mean = V::Zero();
  for (std::size_t i = 0; i < n; ++i) t_mean += t[i], v_mean += v[i];
  t_mean /= n;
  v_mean /= static_cast<double>(n);
  double stt = 0.0;
  V stv = V::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    stt += (t[i] - t_mean) * (t[i] - t_mean);
    stv += (t[i] - t_mean) * (v[i] - v_mean);
  }
  SlopeFit<V> f;
  if (!(stt > 0.0)) return f;
  f.slope = stv / stt;
  double rss = 0.0;
  for (std::size_t i = 0; i < n; ++i) rss += (v[i] - v_mean - f.slope * (t[i] - t_mean)).squaredNorm();
  const double scatter = n > 2 ? std::sqrt(rss / (static_cast<double>(V::RowsAtCompileTime) * (n - 2))) : 0.0;
  f.sigma = std::max(noise_floor, scatter) / std::sqrt(stt);
  return f;
}

/// Times of a track's observations relative to `now` [s].
std::vector<double> relative_times(const std::vector<Timestamp>& stamps_us, Timestamp now) {
  std::vector<double> times;
  times.reserve(stamps_us.size());
  for (Timestamp s : stamps_us) times.push_back((s - now) * 1e-6);
  return times;
}

template <class T>
void drop_front(std::vector<T>* v, std::size_t n) {
  v->erase(v->begin(), v->begin() + static_cast<std::ptrdiff_t>(n));
}

}  // namespace

void ClusterTracker::observe(Track* t, Timestamp stamp_us, const TrackedCluster& c) const {
  // Points of this observation, evenly subsampled; only movable objects need them.
  const bool can_move = !c.labelled || c.movable;
  std::vector<Eigen::Vector2f> points;
  const std::size_t stride = (c.points_xy.size() + config_.max_points - 1) / config_.max_points;
  for (std::size_t i = 0; can_move && i < c.points_xy.size(); i += std::max<std::size_t>(stride, 1)) points.push_back(c.points_xy[i]);
  // Extend the registered path by the points' shift since the last observation.
  Eigen::Vector2d reg = c.centroid_world.head<2>();
  if (!t->stamps_us.empty() && can_move && !t->last_points.empty()) {
    const double dt = (stamp_us - t->stamps_us.back()) * 1e-6;
    const Registration r = register_motion(*t, points, dt);
    const Eigen::Vector2d shift = r.inlier_fraction >= config_.icp_min_inliers
                                      ? r.shift
                                      : Eigen::Vector2d((c.centroid_world - t->positions.back()).head<2>());
    reg = t->registered.back() + shift;
  }
  t->stamps_us.push_back(stamp_us);
  t->point_counts.push_back(c.labelled ? static_cast<std::uint32_t>(c.points_xy.size()) : 0u);
  t->motion_labels.push_back(c.motion_labels);
  t->positions.push_back(c.centroid_world);
  t->registered.push_back(reg);
  t->last_points = std::move(points);
  ++t->observations;
  const Timestamp window = static_cast<Timestamp>(config_.velocity_window * 1e6);
  std::size_t drop = 0;
  while (t->stamps_us.size() - drop > 2 && t->stamps_us[drop] < stamp_us - window) ++drop;
  drop_front(&t->stamps_us, drop);
  drop_front(&t->positions, drop);
  drop_front(&t->registered, drop);
  drop_front(&t->point_counts, drop);
  drop_front(&t->motion_labels, drop);
  const std::vector<double> times = relative_times(t->stamps_us, stamp_us);
  t->velocity_valid = -times.front() >= config_.min_velocity_span;
  t->velocity = t->velocity_valid ? fit_slope(times, t->positions, 0.0).slope : Eigen::Vector3d::Zero();
  const SlopeFit<Eigen::Vector2d> motion = fit_slope(times, t->registered, config_.position_noise);
  t->motion = t->velocity_valid ? motion.slope : Eigen::Vector2d::Zero();
  t->speed = t->motion.norm();
  t->extent = c.extent;
  if (c.labelled) {
    t->movable = c.movable;
    t->labelled = true;
  }
  const LabelEvidence evidence = label_evidence(*t, c);
  const bool may_move = t->movable && t->velocity_valid && t->observations >= static_cast<std::uint32_t>(config_.min_observations);
  if (t->movable && evidence == LabelEvidence::kMoving) {
    t->moving = true;
    return;
  }
  if (!may_move || evidence == LabelEvidence::kStill) {
    t->moving = false;
    return;
  }
  const bool small = t->extent < config_.small_extent;
  if (t->moving) {
    t->moving = t->speed >= (small ? config_.stop_speed_small : config_.stop_speed);
  } else {
    // Starts moving only when the speed is significantly above the threshold: a velocity from few
    // or scattered positions (the odometry jitters by centimetres per scan, sparse clusters register
    // poorly) is uncertain.
    const double lower = t->speed - config_.speed_confidence * motion.sigma;
    t->moving = lower > (small ? config_.moving_speed_small : config_.moving_speed);
  }
}

ClusterTracker::LabelEvidence ClusterTracker::label_evidence(const Track& t, const TrackedCluster& c) const {
  std::uint64_t labelled = 0, motion = 0;
  for (std::size_t i = 0; i < t.point_counts.size(); ++i) labelled += t.point_counts[i], motion += t.motion_labels[i];
  const auto enough = [&](std::uint64_t m, std::uint64_t n) {
    return config_.label_motion_points > 0 && m >= static_cast<std::uint64_t>(config_.label_motion_points) && m >= config_.label_motion_share * n;
  };
  // The window, or this observation alone: a moving car that has just parted from the parked
  // cars it was clustered with has a window diluted by their points.
  if (enough(motion, labelled) || enough(c.motion_labels, t.point_counts.back())) return LabelEvidence::kMoving;
  // Absence of motion labels is evidence only from a labeller known to give them.
  if (motion_labels_seen_ && config_.label_still_points > 0 && motion == 0 &&
      labelled >= static_cast<std::uint64_t>(config_.label_still_points)) {
    return LabelEvidence::kStill;
  }
  return LabelEvidence::kNone;
}

Registration ClusterTracker::register_motion(const Track& t, const std::vector<Eigen::Vector2f>& points, double dt) const {
  // Where points slide along a side, the registration keeps its start: starting from the track's
  // own motion would feed that motion back into itself (a parked car seen from a stopped vehicle
  // drifts to metres per second). So a track not (yet) moving starts from its motion only when
  // that is significant and its centroid, which has no such feedback, moves nearer to that motion
  // than to standing still. A moving track keeps its motion as the start (constant velocity).
  const Eigen::Vector2d centroid_velocity = t.velocity.head<2>();
  const bool motion_start = config_.icp_from_motion && t.velocity_valid &&
                            (t.moving || (motion_is_significant(t) && centroid_velocity.dot(t.motion) > 0.5 * t.motion.squaredNorm()));
  const Eigen::Vector2d initial = motion_start ? Eigen::Vector2d(t.motion * dt) : Eigen::Vector2d::Zero();
  return register_translation(t.last_points, points, initial, config_.icp_radius_start, config_.icp_radius_end,
                              config_.icp_iterations, config_.icp_line_weight);
}

bool ClusterTracker::motion_is_significant(const Track& t) const {
  if (!t.velocity_valid || t.stamps_us.size() < 2) return false;
  const SlopeFit<Eigen::Vector2d> f = fit_slope(relative_times(t.stamps_us, t.stamps_us.back()), t.registered, config_.position_noise);
  return t.speed > config_.speed_confidence * f.sigma;
}

std::vector<std::uint8_t> ClusterTracker::update(Timestamp stamp_us, const std::vector<TrackedCluster>& clusters) {
  if (!tracks_.empty() && stamp_us <= last_stamp_) {
    throw InputError("dynamic filter: scan stamp " + std::to_string(stamp_us) + " does not follow " + std::to_string(last_stamp_));
  }
  last_stamp_ = stamp_us;
  // Candidate pairs within the gate, nearest first (ties by index: deterministic). The clusters are
  // bucketed by their centroid in cells wider than the gate, so a track looks at the 3 × 3 cells
  // around its prediction only: the same pairs as against every cluster.
  const double inv_gate = 1.0 / (1.01 * config_.gate);  // cells a little wider than the gate, against rounding
  const auto cell_of = [inv_gate](const Eigen::Vector3d& p) {
    return std::make_pair(static_cast<std::int64_t>(std::floor(p.x() * inv_gate)), static_cast<std::int64_t>(std::floor(p.y() * inv_gate)));
  };
  std::vector<std::tuple<std::int64_t, std::int64_t, std::size_t>> buckets;  // cell x, cell y, cluster
  buckets.reserve(clusters.size());
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    const auto [cx, cy] = cell_of(clusters[c].centroid_world);
    buckets.emplace_back(cx, cy, c);
  }
  std::sort(buckets.begin(), buckets.end());
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t t = 0; t < tracks_.size(); ++t) {
    const Track& tr = tracks_[t];
    const double dt = (stamp_us - tr.stamps_us.back()) * 1e-6;
    const Eigen::Vector3d predicted = tr.positions.back() + tr.velocity * dt;
    if (!predicted.head<2>().allFinite()) continue;
    const auto [px, py] = cell_of(predicted);
    for (std::int64_t cx = px - 1; cx <= px + 1; ++cx) {
      auto it = std::lower_bound(buckets.begin(), buckets.end(), std::make_tuple(cx, py - 1, std::size_t{0}));
      for (; it != buckets.end() && std::get<0>(*it) == cx && std::get<1>(*it) <= py + 1; ++it) {
        const std::size_t c = std::get<2>(*it);
        if (tr.labelled && clusters[c].labelled && tr.movable != clusters[c].movable) continue;
        const double d = (clusters[c].centroid_world - predicted).head<2>().norm();
        if (d <= config_.gate) pairs.emplace_back(d, t, c);
      }
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<std::int64_t> track_of(clusters.size(), -1);
  std::vector<std::uint8_t> track_used(tracks_.size(), 0);
  for (const auto& [d, t, c] : pairs) {
    if (track_used[t] || track_of[c] >= 0) continue;
    track_used[t] = 1;
    track_of[c] = static_cast<std::int64_t>(t);
  }
  for (const TrackedCluster& c : clusters) motion_labels_seen_ = motion_labels_seen_ || (c.labelled && c.motion_labels > 0);
  std::vector<std::uint8_t> moving(clusters.size(), 0);
  last_track_ids_.assign(clusters.size(), 0);
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    if (track_of[c] < 0) {
      Track fresh;
      fresh.id = next_id_++;
      tracks_.push_back(fresh);
      track_used.push_back(1);
      track_of[c] = static_cast<std::int64_t>(tracks_.size() - 1);
    }
    Track& tr = tracks_[static_cast<std::size_t>(track_of[c])];
    observe(&tr, stamp_us, clusters[c]);
    moving[c] = tr.moving ? 1 : 0;
    last_track_ids_[c] = tr.id;
  }
  const Timestamp max_unseen = static_cast<Timestamp>(config_.max_unseen * 1e6);
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [&](const Track& t) { return stamp_us - t.stamps_us.back() > max_unseen; }),
                tracks_.end());
  return moving;
}

}  // namespace steadymap
