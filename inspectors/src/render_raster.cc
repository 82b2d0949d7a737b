// The raster passes of render_map: the extent and height range of the drawn cells, the per-pixel
// column accumulation and the diff overlay, each streaming one submap at a time.
#include <algorithm>
#include <cmath>

#include "render_internal.h"

namespace steadymap::render {
namespace {

bool overlay_candidate(const NdtCell& c) { return c.n > 0 && c.log_odds > 0; }
/// Height above the world origin (world z points down) of a cell's content [m].
double height_of(const CellKey& key, const NdtCell& c, double voxel) { return -c.mean_world(key, voxel).z(); }

}  // namespace

bool drawn(const NdtCell& c, RenderColor color) { return color == RenderColor::kOccupancy || (c.n > 0 && c.log_odds > 0); }

void Extent::add(const CellKey& k, bool count_height) {
  kx_min = std::min<std::int64_t>(kx_min, k.x), kx_max = std::max<std::int64_t>(kx_max, k.x);
  ky_min = std::min<std::int64_t>(ky_min, k.y), ky_max = std::max<std::int64_t>(ky_max, k.y);
  if (count_height) ++z_keys[k.z], ++cells;
}

void scan_extent(const ArchiveReader& map, RenderColor color, const ArchiveReader* other, Extent* e) {
  for (const SubmapInfo& info : map.index()) {
    const Submap s = map.load_submap(info.key);
    for (std::size_t i = 0; i < s.cells.size(); ++i) {
      if (drawn(s.cells[i], color)) e->add(s.keys[i], true);
    }
  }
  if (!other) return;
  for (const SubmapInfo& info : other->index()) {
    const Submap s = other->load_submap(info.key);
    for (std::size_t i = 0; i < s.cells.size(); ++i) {
      if (overlay_candidate(s.cells[i])) e->add(s.keys[i], false);
    }
  }
}

/// Heights (−z) at the 2nd and 98th percentile of the drawn cells' voxel centres [m].
std::pair<double, double> height_range(const Extent& e, double voxel) {
  std::vector<double> heights;
  std::vector<std::uint64_t> counts;
  for (auto it = e.z_keys.rbegin(); it != e.z_keys.rend(); ++it) {  // Ascending height = descending z.
    heights.push_back(-(it->first + 0.5) * voxel);
    counts.push_back(it->second);
  }
  const auto at = [&](double q) {
    std::uint64_t seen = 0;
    for (std::size_t i = 0; i < counts.size(); ++i) {
      seen += counts[i];
      if (double(seen) >= q * double(e.cells)) return heights[i];
    }
    return heights.back();
  };
  const double lo = at(0.02), hi = at(0.98);
  return {lo, hi > lo ? hi : lo + voxel};
}

void Canvas::footprint(const CellKey& k, double v, int* c0, int* c1, int* r0, int* r1) const {
  *c0 = int(std::ceil((k.y * v - y_min) / res - 0.5)), *c1 = int(std::ceil(((k.y + 1) * v - y_min) / res - 0.5));
  *r0 = int(std::floor((x_max - (k.x + 1) * v) / res - 0.5)) + 1, *r1 = int(std::floor((x_max - k.x * v) / res - 0.5)) + 1;
  if (*c1 <= *c0) *c0 = int(std::floor(((k.y + 0.5) * v - y_min) / res)), *c1 = *c0 + 1;
  if (*r1 <= *r0) *r0 = int(std::floor((x_max - (k.x + 0.5) * v) / res)), *r1 = *r0 + 1;
  *c0 = std::clamp(*c0, 0, w), *c1 = std::clamp(*c1, 0, w), *r0 = std::clamp(*r0, 0, h), *r1 = std::clamp(*r1, 0, h);
}

void accumulate_map(const ArchiveReader& reader, RenderColor color, Canvas* canvas, std::uint64_t* cells_drawn) {
  const double v = reader.metadata().voxel_size;
  for (const SubmapInfo& info : reader.index()) {
    const Submap s = reader.load_submap(info.key);
    for (std::size_t i = 0; i < s.cells.size(); ++i) {
      const NdtCell& c = s.cells[i];
      if (!drawn(c, color)) continue;
      ++*cells_drawn;
      const auto h = static_cast<float>(height_of(s.keys[i], c, v));
      const int dominant = dominant_class(c.class_points);
      int c0, c1, r0, r1;
      canvas->footprint(s.keys[i], v, &c0, &c1, &r0, &r1);
      for (int r = r0; r < r1; ++r) {
        for (int col = c0; col < c1; ++col) {
          Pixel& p = canvas->px[std::size_t(r) * canvas->w + col];
          if (h > p.top) p.top = h, p.top_class = static_cast<std::int8_t>(dominant);
          if (c.log_odds > 0) p.top_occupied = std::max(p.top_occupied, h);
          p.max_log_odds = std::max(p.max_log_odds, c.log_odds);
        }
      }
    }
  }
}

/// Marks the occupied cells (with points) of `other` whose key `map` lacks.
void accumulate_overlay(const ArchiveReader& map, const ArchiveReader& other, Canvas* canvas, std::uint64_t* count) {
  const double v = map.metadata().voxel_size;
  for (const SubmapInfo& info : other.index()) {
    const Submap o = other.load_submap(info.key);
    const Submap m = map.find(info.key) ? map.load_submap(info.key) : Submap{};
    std::size_t j = 0;
    for (std::size_t i = 0; i < o.cells.size(); ++i) {
      while (j < m.keys.size() && m.keys[j] < o.keys[i]) ++j;
      if ((j < m.keys.size() && m.keys[j] == o.keys[i]) || !overlay_candidate(o.cells[i])) continue;
      ++*count;
      int c0, c1, r0, r1;
      canvas->footprint(o.keys[i], v, &c0, &c1, &r0, &r1);
      for (int r = r0; r < r1; ++r)
        for (int col = c0; col < c1; ++col) canvas->overlay[std::size_t(r) * canvas->w + col] = 1;
    }
  }
}

}  // namespace steadymap::render
