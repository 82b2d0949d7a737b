#include "steadymap/localizer/ndt_map_view.h"

#include <algorithm>
#include <array>
#include <optional>
#include <cmath>
#include <unordered_map>
#include <utility>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "cell_bricks.h"
#include "steadymap/formats/core/cell_key.h"
#include "steadymap/formats/core/error.h"

namespace steadymap {
namespace {

/// One submap's usable cells, converted once at load, and its share of the coarse cells (a coarse
/// cell may straddle submaps: its statistics are completed when the table is built).
struct ResidentSubmap {
  TileKey key;
  std::vector<std::pair<std::uint64_t, MapGaussian>> cells;
  std::unordered_map<CellKey, NdtCell, CellKeyHash> coarse;
  std::uint64_t last_wanted = 0;
};

MapGaussian to_map_gaussian(const Eigen::Vector3d& mean, const Eigen::Matrix3d& cov) {
  MapGaussian g;
  for (int a = 0; a < 3; ++a) g.mean[a] = static_cast<float>(mean[a]);
  g.cov = {static_cast<float>(cov(0, 0)), static_cast<float>(cov(0, 1)), static_cast<float>(cov(0, 2)),
           static_cast<float>(cov(1, 1)), static_cast<float>(cov(1, 2)), static_cast<float>(cov(2, 2))};
  return g;
}

std::int32_t floor_div(std::int32_t a, std::int32_t b) { return a / b - ((a % b != 0) && ((a < 0) != (b < 0))); }

/// Adds an occupied fine cell's statistics to its coarse cell.
void add_to_coarse(const CellKey& k, const NdtCell& cell, double voxel, int factor,
                   std::unordered_map<CellKey, NdtCell, CellKeyHash>* coarse) {
  const CellKey ck{floor_div(k.x, factor), floor_div(k.y, factor), floor_div(k.z, factor)};
  const Eigen::Vector3d mean = cell.mean_world(k, voxel) - cell_center(ck, voxel * factor);
  merge_statistics(&(*coarse)[ck], cell.n, mean, cell.scatter_matrix());
}

ResidentSubmap convert_submap(const Submap& submap, const ArchiveMetadata& metadata, const std::string& path, int factor) {
  ResidentSubmap r;
  r.key = submap.key;
  r.cells.reserve(submap.cells.size());
  for (std::size_t i = 0; i < submap.cells.size(); ++i) {
    const NdtCell& cell = submap.cells[i];
    if (!(cell.log_odds > 0.0f)) continue;  // free or unknown: not part of the map's surface
    const CellKey& k = submap.keys[i];
    if (factor > 1) add_to_coarse(k, cell, metadata.voxel_size, factor, &r.coarse);
    Eigen::Vector3d mean;
    Eigen::Matrix3d cov;
    if (!cell_gaussian(cell, metadata.gaussian, &mean, &cov)) continue;  // too few points or degenerate
    if (!packable(k)) {
      throw InputError(located(path, "/submaps/" + submap_group_name(submap.key) + " cell " + std::to_string(i),
                               "expected cell keys within ±" + std::to_string(kPackLimit - 1) +
                                   " per axis, found (" + std::to_string(k.x) + ", " + std::to_string(k.y) +
                                   ", " + std::to_string(k.z) + ")"));
    }
    r.cells.emplace_back(pack_key(k), to_map_gaussian(mean, cov));
  }
  return r;
}

/// xy distance between a submap's extent and a box (0 when they overlap).
double xy_distance(const SubmapInfo& info, const Eigen::AlignedBox2d& box) {
  const double dx = std::max({0.0, info.bounds_min.x() - box.max().x(), box.min().x() - info.bounds_max.x()});
  const double dy = std::max({0.0, info.bounds_min.y() - box.max().y(), box.min().y() - info.bounds_max.y()});
  return std::hypot(dx, dy);
}

}  // namespace

/// Where the submaps come from: an archive read lazily, or a map already in memory.
struct NdtMapView::Impl {
  std::optional<ArchiveReader> reader;
  std::shared_ptr<const NdtMap> memory;
  std::vector<SubmapInfo> memory_index;
  MapViewConfig config;
  std::vector<ResidentSubmap> resident;
  internal::CellBricks bricks, coarse_bricks;  ///< The tables' cells laid out for the scoring (cell_bricks.h)
  std::uint64_t tick = 0;
  std::size_t reads = 0;

  const ArchiveMetadata& metadata() const { return reader ? reader->metadata() : memory->metadata; }
  const std::vector<SubmapInfo>& index() const { return reader ? reader->index() : memory_index; }
  const std::string& source() const {
    static const std::string kMemory = "<map in memory>";
    return reader ? reader->path() : kMemory;
  }
  ResidentSubmap convert(const TileKey& key) const {
    if (reader) return convert_submap(reader->load_submap(key), metadata(), source(), config.coarse_factor);
    const Submap* submap = memory->find(key);
    if (submap == nullptr) throw InputError(located(source(), "/submaps/" + submap_group_name(key), "no such submap"));
    return convert_submap(*submap, metadata(), source(), config.coarse_factor);
  }
};

NdtMapView::NdtMapView(const std::string& archive_path, const MapViewConfig& config)
    : NdtMapView(ArchiveReader(archive_path), config) {}

NdtMapView::NdtMapView(ArchiveReader reader, const MapViewConfig& config) : impl_(new Impl) {
  impl_->reader.emplace(std::move(reader));
  impl_->config = config;
  voxel_size_ = impl_->metadata().voxel_size;
  coarse_voxel_size_ = voxel_size_ * std::max(config.coarse_factor, 1);
}

NdtMapView::NdtMapView(std::shared_ptr<const NdtMap> map, const MapViewConfig& config) : impl_(new Impl) {
  if (!map) throw InputError("NdtMapView: expected a map, found a null pointer");
  impl_->memory = std::move(map);
  impl_->memory_index = impl_->memory->index();
  for (std::size_t i = 1; i < impl_->memory_index.size(); ++i) {
    if (impl_->memory_index[i - 1].key == impl_->memory_index[i].key) {
      throw InputError(located(impl_->source(), "/submaps/" + submap_group_name(impl_->memory_index[i].key),
                               "expected every tile key once, found it twice"));
    }
  }
  impl_->config = config;
  voxel_size_ = impl_->metadata().voxel_size;
  coarse_voxel_size_ = voxel_size_ * std::max(config.coarse_factor, 1);
}

NdtMapView::~NdtMapView() = default;

const ArchiveMetadata& NdtMapView::metadata() const { return impl_->metadata(); }
const std::vector<SubmapInfo>& NdtMapView::index() const { return impl_->index(); }
double NdtMapView::voxel_size() const { return voxel_size_; }
const MapViewConfig& NdtMapView::config() const { return impl_->config; }
std::size_t NdtMapView::submap_reads() const { return impl_->reads; }

std::vector<TileKey> NdtMapView::resident_tiles() const {
  std::vector<TileKey> keys;
  for (const ResidentSubmap& r : impl_->resident) keys.push_back(r.key);
  std::sort(keys.begin(), keys.end());
  return keys;
}

MapPrepareStats NdtMapView::prepare(const Eigen::AlignedBox2d& xy_box_world) {
  Impl& m = *impl_;
  MapPrepareStats stats;
  std::vector<std::pair<double, TileKey>> wanted;
  for (const SubmapInfo& info : m.index()) {
    const double d = xy_distance(info, xy_box_world);
    if (d <= m.config.load_radius) wanted.emplace_back(d, info.key);
  }
  std::sort(wanted.begin(), wanted.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : a.second < b.second;
  });
  stats.wanted = wanted.size();
  if (wanted.size() > m.config.max_cached_submaps) {
    wanted.resize(m.config.max_cached_submaps);
    stats.truncated = true;
  }
  ++m.tick;
  std::vector<TileKey> to_load;
  for (const auto& w : wanted) {
    auto it = std::find_if(m.resident.begin(), m.resident.end(), [&](const ResidentSubmap& r) { return r.key == w.second; });
    if (it != m.resident.end()) it->last_wanted = m.tick;
    else to_load.push_back(w.second);
  }
  // Evict first (least recently wanted), so that memory stays within the bound while loading.
  while (!to_load.empty() && m.resident.size() + to_load.size() > m.config.max_cached_submaps) {
    auto oldest = std::min_element(m.resident.begin(), m.resident.end(), [](const auto& a, const auto& b) {
      return a.last_wanted != b.last_wanted ? a.last_wanted < b.last_wanted : a.key < b.key;
    });
    m.resident.erase(oldest);
    ++stats.evicted;
  }
  for (const TileKey& key : to_load) {
    ResidentSubmap r = m.convert(key);
    r.last_wanted = m.tick;
    m.resident.push_back(std::move(r));
    ++m.reads;
    ++stats.loaded;
  }
  if (stats.loaded > 0 || stats.evicted > 0) rebuild_table();
  return stats;
}

void NdtMapView::rebuild_table() {
  std::size_t total = 0;
  for (const ResidentSubmap& r : impl_->resident) total += r.cells.size();
  table_.reset(total);
  std::vector<std::pair<std::uint64_t, const MapGaussian*>> cells;
  cells.reserve(total);
  for (const ResidentSubmap& r : impl_->resident) {
    for (const auto& [key, gaussian] : r.cells) {
      cells.emplace_back(key, &gaussian);
      bool inserted = false;
      *table_.find_or_insert(key, &inserted) = gaussian;
      if (!inserted) {
        throw InputError(located(impl_->source(), "/submaps/" + submap_group_name(r.key),
                                 "expected every cell key in exactly one submap, found a key twice"));
      }
    }
  }
  impl_->bricks.build(cells);
  rebuild_coarse_table();
}

void NdtMapView::rebuild_coarse_table() {
  std::unordered_map<CellKey, NdtCell, CellKeyHash> merged;
  for (const ResidentSubmap& r : impl_->resident) {
    for (const auto& [key, part] : r.coarse) merge_statistics(&merged[key], part.n, part.mean_vector(), part.scatter_matrix());
  }
  coarse_table_.reset(merged.size());
  std::vector<std::pair<std::uint64_t, MapGaussian>> cells;
  for (const auto& [key, cell] : merged) {
    Eigen::Vector3d mean;
    Eigen::Matrix3d cov;
    if (!packable(key) || !cell_gaussian(cell, impl_->metadata().gaussian, &mean, &cov)) continue;
    bool inserted = false;
    const MapGaussian g = to_map_gaussian(mean, cov);
    *coarse_table_.find_or_insert(pack_key(key), &inserted) = g;
    cells.emplace_back(pack_key(key), g);
  }
  std::vector<std::pair<std::uint64_t, const MapGaussian*>> refs;
  refs.reserve(cells.size());
  for (const auto& [key, g] : cells) refs.emplace_back(key, &g);
  impl_->coarse_bricks.build(refs);
}

const internal::CellBricks& NdtMapView::bricks(bool coarse) const {
  return coarse && coarse_voxel_size_ != voxel_size_ ? impl_->coarse_bricks : impl_->bricks;
}

namespace {

/// The normal of the Gaussian (the eigenvector of its least variance) within ~25° of the z axis.
bool is_flat(const Eigen::Matrix3d& cov) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
  eigen.computeDirect(cov);  // eigenvalues ascending: column 0 is the normal
  return std::abs(eigen.eigenvectors()(2, 0)) > 0.9;
}

}  // namespace

PointMatch match_points(const NdtMapView& map, const Eigen::Isometry3d& T_world_vehicle,
                        const std::vector<Eigen::Vector3f>& points_vehicle, const PointMatchParams& params) {
  static constexpr std::array<std::array<std::int32_t, 3>, 7> kCells{
      {{0, 0, 0}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};
  const double voxel = map.voxel_size();
  const double tolerance2 = params.tolerance * params.tolerance;
  const std::size_t n = points_vehicle.size();
  const std::size_t max_points = params.max_points;
  const std::size_t stride = max_points == 0 || n <= max_points ? 1 : (n + max_points - 1) / max_points;
  PointMatch out;
  for (std::size_t i = 0; i < n; i += stride) {
    const Eigen::Vector3d p = T_world_vehicle * points_vehicle[i].cast<double>();
    if (!p.allFinite()) continue;
    ++out.points;
    if (!((p / voxel).cwiseAbs().maxCoeff() < kPackLimit - 2)) continue;  // beyond every key: no map cell
    const CellKey k = cell_key_of(p, voxel);
    bool flat = false, matched = false;
    for (const auto& o : kCells) {
      const CellKey q{k.x + o[0], k.y + o[1], k.z + o[2]};
      const MapGaussian* g = map.find(q);
      if (g == nullptr) continue;
      const Eigen::Vector3d d = p - cell_center(q, voxel) - Eigen::Vector3d(g->mean[0], g->mean[1], g->mean[2]);
      Eigen::Matrix3d cov;
      cov << g->cov[0], g->cov[1], g->cov[2], g->cov[1], g->cov[3], g->cov[4], g->cov[2], g->cov[4], g->cov[5];
      if (!(d.dot((cov + tolerance2 * Eigen::Matrix3d::Identity()).ldlt().solve(d)) < params.max_mahalanobis)) continue;
      if (!is_flat(cov)) {  // a cell that is not flat decides; a flat one may have one beside it
        matched = true;
        break;
      }
      flat = true;
    }
    out.matched += matched;
    out.flat += flat && !matched;
  }
  return out;
}

}  // namespace steadymap
