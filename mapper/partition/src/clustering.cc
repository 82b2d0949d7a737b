#include "steadymap/partition/clustering.h"

#include <algorithm>
#include <cmath>

#include "steadymap/formats/core/flat_table.h"

namespace steadymap {

std::string ClusterConfig::validate() const {
  if (!(cell_size > 0.0)) return "cluster.cell_size must be > 0";
  if (!(min_height < max_height)) return "cluster.min_height must be < cluster.max_height";
  if (!(column_height >= max_height)) return "cluster.column_height must be >= cluster.max_height";
  if (!(max_range > 0.0)) return "cluster.max_range must be > 0";
  if (min_points < 1) return "cluster.min_points must be >= 1";
  if (!(max_extent > 0.0)) return "cluster.max_extent must be > 0";
  if (!(foot_cell_size >= 0.0)) return "cluster.foot_cell_size must be >= 0";
  if (!(foot_depth >= 0.0)) return "cluster.foot_depth must be >= 0";
  if (!(join_distance >= 0.0)) return "cluster.join_distance must be >= 0";
  return "";
}

namespace {

/// floor(v) as an int for v in the int32 range (what static_cast<int32_t>(std::floor(v)) gives),
/// without the libm call.
std::int32_t floor_int(double v) {
  const std::int32_t i = static_cast<std::int32_t>(v);
  return i - (v < i ? 1 : 0);
}

/// Grid cell of p; `group` separates movable-labelled points (1) from the rest (0).
std::uint64_t grid_key(const Eigen::Vector3f& p, double inv_cell, int group) {
  return pack_key({floor_int(p.x() * inv_cell), floor_int(p.y() * inv_cell), group});
}

/// Labels connected grid cells (8-neighbourhood) by breadth-first search, in cell order.
std::vector<std::int32_t> connect_cells(const FlatIndex& cells) {
  std::vector<std::int32_t> component(cells.size(), -1);
  std::vector<std::uint32_t> queue;
  std::int32_t next = 0;
  for (std::uint32_t seed = 0; seed < cells.size(); ++seed) {
    if (component[seed] >= 0) continue;
    component[seed] = next;
    queue.assign(1, seed);
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const CellKey k = unpack_key(cells.key(queue[q]));
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          const std::uint32_t nb = cells.find(pack_key({k.x + dx, k.y + dy, k.z}));  // same group only
          if (nb == FlatIndex::kNotFound || component[nb] >= 0) continue;
          component[nb] = next;
          queue.push_back(nb);
        }
      }
    }
    ++next;
  }
  return component;
}

/// Components with fewer than min_points points (fragments: a few mislabelled or sparse returns of
/// an object) join a big movable component within join_distance, if any.
void join_fragments(const FlatIndex& cells, const std::vector<std::int32_t>& cell_of, const ClusterConfig& c,
                    std::vector<std::int32_t>* component, std::int32_t n_components) {
  if (c.join_distance <= 0.0) return;
  std::vector<std::uint32_t> size(static_cast<std::size_t>(n_components), 0);
  for (std::int32_t cell : cell_of) {
    if (cell >= 0) ++size[(*component)[cell]];
  }
  const int reach = static_cast<int>(std::ceil(c.join_distance / c.cell_size));
  const auto big = [&](std::int32_t comp) { return size[comp] >= static_cast<std::uint32_t>(c.min_points); };
  std::vector<std::int32_t> target(static_cast<std::size_t>(n_components), -1);
  for (std::uint32_t cell = 0; cell < cells.size(); ++cell) {
    const std::int32_t comp = (*component)[cell];
    if (big(comp) || target[comp] >= 0) continue;
    const CellKey k = unpack_key(cells.key(cell));
    for (int d = 1; d <= reach && target[comp] < 0; ++d) {
      for (int dx = -d; dx <= d && target[comp] < 0; ++dx) {
        for (int dy = -d; dy <= d; ++dy) {
          if (std::max(std::abs(dx), std::abs(dy)) != d) continue;  // the ring at distance d
          const std::uint32_t nb = cells.find(pack_key({k.x + dx, k.y + dy, 1}));
          if (nb != FlatIndex::kNotFound && big((*component)[nb])) {
            target[comp] = (*component)[nb];
            break;
          }
        }
      }
    }
  }
  for (std::int32_t& comp : *component) {
    if (target[comp] >= 0) comp = target[comp];
  }
}

/// Cluster statistics of the components; object-sized ones are kept, renumbered in order.
void collect_clusters(const std::vector<Eigen::Vector3f>& p_level, const std::vector<std::int32_t>& cell_of,
                      const std::vector<std::int32_t>& component, std::int32_t n_components, const ClusterConfig& c,
                      std::vector<std::int32_t>* cluster_of, std::vector<Cluster>* clusters) {
  const std::size_t n = p_level.size();
  std::vector<Cluster> raw(static_cast<std::size_t>(n_components));
  for (std::size_t i = 0; i < n; ++i) {
    if (cell_of[i] < 0) continue;
    Cluster& cl = raw[component[cell_of[i]]];
    const Eigen::Vector3f& p = p_level[i];
    const Eigen::Vector2d xy(p.x(), p.y());
    if (cl.points == 0) cl.min_xy = cl.max_xy = xy;
    cl.min_xy = cl.min_xy.cwiseMin(xy);
    cl.max_xy = cl.max_xy.cwiseMax(xy);
    cl.centroid_level += p.cast<double>();
    ++cl.points;
  }
  std::vector<std::int32_t> renumber(raw.size(), -1);
  clusters->clear();
  for (std::size_t k = 0; k < raw.size(); ++k) {
    Cluster& cl = raw[k];
    if (cl.points < static_cast<std::uint32_t>(c.min_points)) continue;
    if ((cl.max_xy - cl.min_xy).maxCoeff() > c.max_extent) continue;
    cl.centroid_level /= cl.points;
    renumber[k] = static_cast<std::int32_t>(clusters->size());
    clusters->push_back(cl);
  }
  cluster_of->assign(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    if (cell_of[i] >= 0) (*cluster_of)[i] = renumber[component[cell_of[i]]];
  }
}

}  // namespace

void cluster_points(const std::vector<Eigen::Vector3f>& p_level, const std::vector<float>& hag,
                    const std::vector<std::uint8_t>* movable, const ClusterConfig& c, std::vector<std::int32_t>* cluster_of,
                    std::vector<Cluster>* clusters) {
  const std::size_t n = p_level.size();
  const double inv = 1.0 / c.cell_size;
  const double inv_foot = c.foot_cell_size > 0.0 ? 1.0 / c.foot_cell_size : 0.0;
  const double max_r2 = c.max_range * c.max_range;
  const auto in_range = [&](const Eigen::Vector3f& p) { return p.x() * p.x() + p.y() * p.y() <= max_r2; };
  const auto is_seed = [&](std::size_t i) { return hag[i] >= c.min_height && hag[i] <= c.max_height && in_range(p_level[i]); };
  FlatIndex cells, feet;
  std::vector<std::int32_t> foot_cell;  // foot cell → grid cell of a seed in it
  std::vector<std::int32_t> cell_of(n, -1);
  bool inserted = false;
  const auto add_feet = [&](int group) {
    if (c.foot_cell_size <= 0.0) return;
    for (std::size_t i = 0; i < n; ++i) {
      if (cell_of[i] < 0 || unpack_key(cells.key(static_cast<std::uint32_t>(cell_of[i]))).z != group) continue;
      feet.find_or_insert(grid_key(p_level[i], inv_foot, group), &inserted);
      if (inserted) foot_cell.push_back(cell_of[i]);
    }
  };
  const auto foot_of = [&](const Eigen::Vector3f& p, int group) -> std::int32_t {
    if (c.foot_cell_size <= 0.0) return -1;
    const std::uint32_t f = feet.find(grid_key(p, inv_foot, group));
    return f == FlatIndex::kNotFound ? -1 : foot_cell[f];
  };
  // Seeds of movable-labelled points make their own cells (with labels; without, all are group 0).
  if (movable) {
    for (std::size_t i = 0; i < n; ++i) {
      if ((*movable)[i] && is_seed(i)) cell_of[i] = static_cast<std::int32_t>(cells.find_or_insert(grid_key(p_level[i], inv, 1), &inserted));
    }
    add_feet(1);
  }
  // Other seeds: on a movable object (its fine cell) they join it (labels at an object's edges are
  // noisy), else they make group-0 cells.
  for (std::size_t i = 0; i < n; ++i) {
    if (cell_of[i] >= 0 || !is_seed(i)) continue;
    const std::int32_t on_object = movable ? foot_of(p_level[i], 1) : -1;
    cell_of[i] = on_object >= 0 ? on_object : static_cast<std::int32_t>(cells.find_or_insert(grid_key(p_level[i], inv, 0), &inserted));
  }
  add_feet(0);
  // Columns: higher points join an existing cell; lower ones (wheels, feet) the cell of their fine cell.
  for (std::size_t i = 0; i < n; ++i) {
    const float h = hag[i];
    if (cell_of[i] >= 0 || !std::isfinite(h) || h > c.column_height || !in_range(p_level[i])) continue;
    for (int group = movable ? 1 : 0; group >= 0 && cell_of[i] < 0; --group) {
      if (h > c.max_height) {
        const std::uint32_t k = cells.find(grid_key(p_level[i], inv, group));
        if (k != FlatIndex::kNotFound) cell_of[i] = static_cast<std::int32_t>(k);
      } else if (h < c.min_height && h >= -c.foot_depth) {
        cell_of[i] = foot_of(p_level[i], group);
        // A movable-labelled low point (a wheel, a bumper, beside the fine cells of the body
        // above it) may join the movable cell it lies in: its label vouches for it.
        if (cell_of[i] < 0 && group == 1 && (*movable)[i]) {
          const std::uint32_t k = cells.find(grid_key(p_level[i], inv, 1));
          if (k != FlatIndex::kNotFound) cell_of[i] = static_cast<std::int32_t>(k);
        }
      }
    }
  }
  std::vector<std::int32_t> component = connect_cells(cells);
  std::int32_t n_components = 0;
  for (std::int32_t comp : component) n_components = std::max(n_components, comp + 1);
  join_fragments(cells, cell_of, c, &component, n_components);
  collect_clusters(p_level, cell_of, component, n_components, c, cluster_of, clusters);
}

}  // namespace steadymap
