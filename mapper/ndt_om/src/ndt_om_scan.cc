// NdtOmBuilder::insert: binning and hit fusion of one scan (carving: ndt_om_carve.cc).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ndt_om_internal.h"
#include "steadymap/formats/core/error.h"

namespace steadymap {
namespace {

CellKey checked_key(const Eigen::Vector3d& p_world, double voxel_size) {
  const Eigen::Vector3d q = p_world / voxel_size;
  if (!q.allFinite() || q.cwiseAbs().maxCoeff() >= kMaxPackedKey) {
    char point[96];  // %g: a number in a message never overflows into hundreds of digits
    std::snprintf(point, sizeof point, "(%.6g, %.6g, %.6g)", p_world.x(), p_world.y(), p_world.z());
    throw InputError(std::string("map scan: point ") + point +
                     " is not finite or farther than 2^20 voxels from the world origin (check the poses and odometry)");
  }
  return cell_key_of(p_world, voxel_size);
}

}  // namespace

float clamp_log_odds(double log_odds, const OccupancyParams& occupancy) {
  return static_cast<float>(std::clamp(log_odds, -occupancy.clamp, occupancy.clamp));
}

bool drops_statistics(float log_odds, const NdtOmConfig& config) { return config.drop_statistics_when_free && log_odds <= 0.0f; }

float NdtOmBuilder::Impl::clamp(double log_odds) const { return clamp_log_odds(log_odds, config.occupancy); }

void NdtOmBuilder::Impl::bin(const MapScan& scan) {
  scan_index.clear();
  scan_cells.clear();
  rays.clear();
  const bool known = !scan.classes.empty();
  if (known && scan.classes.size() != scan.points_world.size()) {
    throw InputError("map scan: " + std::to_string(scan.classes.size()) + " classes for " +
                     std::to_string(scan.points_world.size()) + " points");
  }
  if (!known && config.map_classes != ClassSet::all()) {
    throw InputError("map scan: the map keeps only classes " + config.map_classes.to_string() +
                     " but the scan's points have no classes (labels missing?)");
  }
  checked_key(scan.origin_world, config.voxel_size);
  const double max2 = config.occupancy.max_ray_length * config.occupancy.max_ray_length;
  for (std::size_t i = 0; i < scan.points_world.size(); ++i) {
    const Eigen::Vector3d& p = scan.points_world[i];
    const double r2 = (p - scan.origin_world).squaredNorm();
    if (!(r2 > 0.0) || r2 > max2) {
      ++counters.points_out_of_range;
      continue;
    }
    const CellKey key = checked_key(p, config.voxel_size);
    bool inserted = false;
    const std::uint32_t c = scan_index.find_or_insert(pack_key(key), &inserted);
    if (inserted) scan_cells.emplace_back(cell_center(key, config.voxel_size));
    ScanCell& cell = scan_cells[c];
    const bool kept = !known || config.map_classes.contains(scan.classes[i]);
    if (kept) {
      cell.kept.add(p);
      if (known) ++cell.classes[static_cast<int>(scan.classes[i])];
    }
    if (!kept && !config.carve_with_all_rays) continue;
    if (config.bundle_rays) {
      cell.ray_sum += p;
      ++cell.rays;
    } else {
      rays.push_back({p, 1});
    }
  }
  if (config.bundle_rays) {
    for (const ScanCell& cell : scan_cells) {
      if (cell.rays > 0) rays.push_back({cell.ray_sum / cell.rays, cell.rays});
    }
  }
}

void NdtOmBuilder::Impl::apply_hits() {
  const double hit = config.occupancy.hit_log_odds;
  for (std::size_t i = 0; i < scan_cells.size(); ++i) {
    const ScanCell& sc = scan_cells[i];
    const std::uint32_t n = sc.kept.n();
    if (n == 0) continue;
    const CellKey key = unpack_key(scan_index.key(static_cast<std::uint32_t>(i)));
    const std::uint32_t mb = map.block(block_key_of(key));
    const int c = cell_in_block(key);
    NdtCell& stats = map.stats_of(mb, c);
    merge_statistics(&stats, n, sc.kept.mean_offset(), sc.kept.scatter());
    for (int k = 0; k < kNumDynamicClasses; ++k) stats.class_points[k] += sc.classes[k];
    float& lo = map.at(mb).log_odds[c];
    lo = clamp(lo + n * hit);
    counters.points_fused += n;
  }
}

void NdtOmBuilder::insert(const MapScan& scan) {
  Impl& m = *impl_;
  m.bin(scan);
  m.carve_all(scan.origin_world);
  m.merge_workers(scan.origin_world);
  m.apply_free_all();
  m.apply_hits();
  ++m.counters.scans;
  m.counters.points += scan.points_world.size();
  m.counters.rays += m.rays.size();
  for (const CarveWorker& w : m.workers) m.counters.voxels_traversed += w.visits;
}

}  // namespace steadymap
