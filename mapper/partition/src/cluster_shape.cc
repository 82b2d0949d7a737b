// The measured shape of the auto labeller's clusters (auto_labels.h): the box, the vertical
// profile and the scatter along the rings.
#include <algorithm>
#include <cmath>
#include <limits>

#include "steadymap/formats/core/flat_table.h"
#include "steadymap/partition/auto_labels.h"

namespace steadymap {

/// Flags the points of a cluster whose range leaves the mean of their two ring neighbours' by
/// more than scatter_step (1), else 0; −1 where a neighbour is missing, in another cluster or more
/// than ring_step_deg away in bearing (the scan's order is not a ring's there).
void flag_scattered(const std::vector<Eigen::Vector3f>& level, const std::vector<std::int32_t>& cluster_of, const StructureCues& cues,
                    std::vector<std::int8_t>* scattered) {
  const std::size_t n = level.size();
  scattered->assign(n, -1);
  if (n < 3) return;
  const float cos_step = static_cast<float>(std::cos(cues.ring_step_deg * 3.141592653589793 / 180.0));
  const float step = static_cast<float>(cues.scatter_step);
  std::vector<float> range(n);
  for (std::size_t i = 0; i < n; ++i) range[i] = level[i].norm();
  const auto near = [&](std::size_t a, std::size_t b) {
    return level[a].dot(level[b]) >= cos_step * range[a] * range[b];  // bearings within ring_step_deg
  };
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const std::int32_t c = cluster_of[i];
    if (c < 0 || cluster_of[i - 1] != c || cluster_of[i + 1] != c || !near(i - 1, i) || !near(i, i + 1)) continue;
    (*scattered)[i] = std::abs(range[i] - 0.5f * (range[i - 1] + range[i + 1])) > step ? 1 : 0;
  }
}

void AutoLabeller::measure(const std::vector<std::uint32_t>* points, const std::vector<std::int32_t>& cluster_of, std::size_t clusters,
                           double body_top, double angle_step, std::vector<ClusterShape>* shapes) const {
  const StructureCues& cues = config_.structure;
  const double seed_height = cluster_config_.min_height;
  std::vector<std::vector<Eigen::Vector2f>> body(clusters);
  // The shares of the profile count the points up to a car's roof (a lorry's upper body says
  // nothing about the bumpers and doors below it).
  const double car_top = config_.vehicle.max_car_height + config_.size_tolerance;
  std::vector<std::uint32_t> low(clusters, 0), mid(clusters, 0), lower(clusters, 0), rings(clusters, 0), rough(clusters, 0);
  shapes->assign(clusters, ClusterShape{});
  for (ClusterShape& s : *shapes) {
    s.top = -std::numeric_limits<double>::infinity();
    s.bottom = std::numeric_limits<double>::infinity();
  }
  // Gap cue: per (cluster, ground cell), bit 1 = body points, bit 2 = points just above the ground.
  constexpr double kBodyCellTop = 1.2;  // [m]
  FlatIndex columns;
  std::vector<std::uint8_t> column_bits;
  const double inv_column = 1.0 / cues.column_size;
  bool inserted = false;
  const std::size_t n = points ? points->size() : level_.size();
  for (std::size_t j = 0; j < n; ++j) {
    const std::int32_t c = cluster_of[j];
    if (c < 0) continue;
    const std::size_t i = points ? (*points)[j] : j;
    const double h = ground_.height_above_ground[i];
    ClusterShape& s = (*shapes)[c];
    s.top = std::max(s.top, h);
    s.bottom = std::min(s.bottom, h);
    ++s.points;
    lower[c] += h < car_top;
    low[c] += h < cues.low_band_top;
    mid[c] += h >= cues.low_band_top && h < cues.body_band_top;
    if (scattered_[i] >= 0) ++rings[c], rough[c] += scattered_[i];
    const bool in_body = h >= cues.low_band_top && h < kBodyCellTop, under = h >= config_.vehicle_floor && h < cues.sill_height;
    if (in_body || under) {
      const CellKey k{static_cast<std::int32_t>(std::floor(level_[i].x() * inv_column)), static_cast<std::int32_t>(std::floor(level_[i].y() * inv_column)), c};
      if (packable(k)) {
        const std::uint32_t col = columns.find_or_insert(pack_key(k), &inserted);
        if (inserted) column_bits.push_back(0);
        column_bits[col] |= static_cast<std::uint8_t>((in_body ? 1 : 0) | (under ? 2 : 0));
      }
    }
    // The footprint from the body points (seed heights up to body_top): canopy or a balcony
    // above, which joins a cluster as a column, must not widen it.
    if (h >= seed_height && h <= body_top) body[c].push_back(level_[i].head<2>());
  }
  std::vector<std::uint32_t> body_cells(clusters, 0), grounded_cells(clusters, 0);
  for (std::uint32_t col = 0; col < columns.size(); ++col) {
    if (!(column_bits[col] & 1)) continue;
    const std::int32_t c = unpack_key(columns.key(col)).z;
    ++body_cells[c];
    grounded_cells[c] += (column_bits[col] & 2) ? 1 : 0;
  }
  for (std::size_t c = 0; c < clusters; ++c) {
    ClusterShape& s = (*shapes)[c];
    s.grounded_share = body_cells[c] ? static_cast<double>(grounded_cells[c]) / body_cells[c] : 0.0;
    s.footprint = fit_footprint(body[c], angle_step);
    if (s.points == 0) continue;
    s.low_share = lower[c] ? static_cast<double>(low[c]) / lower[c] : 0.0;
    s.body_share = lower[c] ? static_cast<double>(mid[c]) / lower[c] : 0.0;
    s.scatter = rings[c] >= static_cast<std::uint32_t>(cues.min_scatter_points) ? static_cast<double>(rough[c]) / rings[c] : -1.0;
  }
}

}  // namespace steadymap
