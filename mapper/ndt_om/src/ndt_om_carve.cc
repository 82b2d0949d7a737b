// Free-space carving of one scan: exact voxel traversal of every ray, Gaussian-aware updates summed
// per cell in fixed point, then applied once per cell.
//
// Two threads: the rays are split by the sign of their x direction. A ray with dx ≥ 0 only visits
// cells with key.x ≥ the origin's key.x, a ray with dx < 0 only cells with key.x ≤ it, so the two
// workers' blocks are disjoint except the column of blocks holding the origin, which is summed
// (integer sums) into worker 0 before the updates are applied. Each cell thus gets the same single
// update whatever the thread count.
#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>

#include "ndt_om_internal.h"
#include "steadymap/ndt_om/ray_traversal.h"

namespace steadymap {

void NdtOmBuilder::Impl::carve(const Eigen::Vector3d& origin, std::size_t first, std::size_t last, CarveWorker* w) const {
  const double voxel = config.voxel_size;
  const double stop = config.occupancy.stop_before_hit_cells * voxel;
  std::uint64_t last_key = kEmptyPackedKey;
  std::uint32_t local = 0;
  RayGaussian g;
  for (std::size_t r = first; r < last; ++r) {
    const Ray& ray = rays[r];
    const Eigen::Vector3d d = ray.end_world - origin;
    const double length = d.norm();
    if (length <= stop) continue;
    const Eigen::Vector3d b = origin + d * ((length - stop) / length);
    w->visits += traverse_voxels(origin, b, voxel, [&](const CellKey& key) {
      const std::uint64_t bk = block_key_of(key);
      if (bk != last_key) {
        local = w->local_block(bk, map);
        last_key = bk;
      }
      LocalBlock& lb = w->blocks[local];
      const int c = cell_in_block(key);
      LocalBlock::Cell& cell = lb.cells[c];
      const std::uint64_t bit = std::uint64_t{1} << c;
      if (!(lb.touched & bit)) {
        // First ray of this scan through the cell: does it hold a Gaussian?
        lb.touched |= bit;
        cell = {0, -1};
        lb.fixed[c] = 0;
      }
      if (cell.weight == 0 && lb.map_block != BlockMap::kNone) {
        const BlockMap::Block& mb = map.at(lb.map_block);
        const std::uint32_t s = mb.stats[c];
        if (s != BlockMap::kNone && s != BlockMap::kUntouched &&
            prepare_ray_gaussian(map.pool(s), mb.log_odds[c], key, voxel, config.gaussian, &g)) {
          cell.gaussian = static_cast<std::int32_t>(w->gaussians.size());
          w->gaussians.push_back(g);
        }
      }
      cell.weight += ray.weight;
      if (cell.gaussian >= 0) {
        const double u = gaussian_free_update(w->gaussians[cell.gaussian], origin, ray.end_world, config.occupancy);
        lb.fixed[c] += std::llround(u * ray.weight * kFixedPointScale);
      }
    });
  }
}

void NdtOmBuilder::Impl::carve_all(const Eigen::Vector3d& origin) {
  for (CarveWorker& w : workers) w.clear();
  if (workers.size() == 1) {
    carve(origin, 0, rays.size(), &workers[0]);
    return;
  }
  // Stable split: rays with dx ≥ 0 first (worker 0), then rays with dx < 0 (worker 1).
  rays_negative_x.clear();
  std::size_t n = 0;
  for (const Ray& r : rays) {
    if (r.end_world.x() >= origin.x()) {
      rays[n++] = r;
    } else {
      rays_negative_x.push_back(r);
    }
  }
  std::copy(rays_negative_x.begin(), rays_negative_x.end(), rays.begin() + static_cast<std::ptrdiff_t>(n));
  split = n;
  arena->execute([&] {
    tbb::parallel_for(0, 2, [&](int t) { carve(origin, t == 0 ? 0 : split, t == 0 ? split : rays.size(), &workers[t]); });
  });
}

void NdtOmBuilder::Impl::merge_workers(const Eigen::Vector3d& origin) {
  if (workers.size() == 1) return;
  const std::int32_t origin_block_x = cell_key_of(origin, config.voxel_size).x >> 2;
  CarveWorker& w0 = workers[0];
  CarveWorker& w1 = workers[1];
  for (std::uint32_t i = 0; i < w1.index.size(); ++i) {
    const std::uint64_t key = w1.index.key(i);
    if (unpack_key(key).x != origin_block_x) continue;  // disjoint from worker 0's blocks
    LocalBlock& src = w1.blocks[i];
    LocalBlock& dst = w0.blocks[w0.local_block(key, map)];
    for_each_bit(src.touched, [&](int c) {
      if (!(dst.touched & (std::uint64_t{1} << c))) {
        dst.touched |= std::uint64_t{1} << c;
        dst.cells[c] = src.cells[c];
        dst.fixed[c] = src.fixed[c];
        return;
      }
      if (src.cells[c].gaussian >= 0) dst.cells[c].gaussian = 0;  // only the sign is used from here on
      dst.cells[c].weight += src.cells[c].weight;
      dst.fixed[c] += src.fixed[c];
    });
    src.merged = true;
  }
}

void NdtOmBuilder::Impl::apply_free(CarveWorker* w) {
  const double miss = config.occupancy.miss_log_odds_empty;
  for (std::uint32_t i = 0; i < w->index.size(); ++i) {
    const LocalBlock& lb = w->blocks[i];
    if (lb.merged || lb.map_block == BlockMap::kNone) continue;
    const std::uint32_t mb = lb.map_block;
    BlockMap::Block& blk = map.at(mb);
    for_each_bit(lb.touched, [&](int c) {
      const LocalBlock::Cell& cell = lb.cells[c];
      if (blk.stats[c] == BlockMap::kUntouched) {
        if (!config.track_free_cells) return;
        map.mark_touched(mb, c);
        w->touched.emplace_back(mb, c);
      }
      const double delta = cell.gaussian >= 0 ? static_cast<double>(lb.fixed[c]) / kFixedPointScale : cell.weight * miss;
      blk.log_odds[c] = clamp(blk.log_odds[c] + delta);
      if (drops_statistics(blk.log_odds[c], config)) {
        const std::uint32_t released = map.detach_stats(mb, c);
        if (released != BlockMap::kNone) w->released.push_back(released);
      }
      ++w->free_updates;
    });
  }
}

void NdtOmBuilder::Impl::apply_free_all() {
  // Blocks new to the map are made first, from one thread; then workers update disjoint blocks.
  if (config.track_free_cells) {
    for (CarveWorker& w : workers) {
      for (std::uint32_t i = 0; i < w.index.size(); ++i) {
        LocalBlock& lb = w.blocks[i];
        if (!lb.merged && lb.map_block == BlockMap::kNone) lb.map_block = map.block(w.index.key(i));
      }
    }
  }
  if (workers.size() == 1) {
    apply_free(&workers[0]);
  } else {
    arena->execute([&] { tbb::parallel_for(0, 2, [&](int t) { apply_free(&workers[t]); }); });
  }
  for (CarveWorker& w : workers) {
    for (const auto& [b, c] : w.touched) map.count_touched(b, c);
    for (std::uint32_t s : w.released) map.recycle(s);
    counters.free_cell_updates += w.free_updates;
  }
}

}  // namespace steadymap
