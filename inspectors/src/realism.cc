#include "steadymap/inspectors/realism.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

#include <Eigen/Eigenvalues>

namespace steadymap {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using CellKey = std::array<std::int64_t, 3>;

/// Bin of v in [0, 1] among `bins`; v = 1 (and rounding past it) goes into the last bin.
std::size_t unit_bin(double v, int bins) {
  const double b = std::floor(std::clamp(v, 0.0, 1.0) * bins);
  return static_cast<std::size_t>(std::min(b, bins - 1.0));
}

/// Calls visit(shape, n_points, indices) for every cell of `points` with ≥ min_cell_points and a
/// valid shape (indices: the cell's n_points point indices), cells in key order (so sums over them
/// do not depend on the point order's hash).
template <typename Visit>
void for_each_cell(const std::vector<Eigen::Vector3f>& points, const RealismConfig& c, Visit visit) {
  std::vector<std::pair<CellKey, std::size_t>> keyed(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d p = points[i].cast<double>() / c.cell_size;
    keyed[i] = {{static_cast<std::int64_t>(std::floor(p.x())), static_cast<std::int64_t>(std::floor(p.y())),
                 static_cast<std::int64_t>(std::floor(p.z()))},
                i};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<Eigen::Vector3d> cell;
  std::vector<std::size_t> indices;
  for (std::size_t begin = 0, end = 0; begin < keyed.size(); begin = end) {
    while (end < keyed.size() && keyed[end].first == keyed[begin].first) ++end;
    if (end - begin < c.min_cell_points) continue;
    cell.clear();
    indices.clear();
    for (std::size_t k = begin; k < end; ++k) {
      cell.push_back(points[keyed[k].second].cast<double>());
      indices.push_back(keyed[k].second);
    }
    const CellShape shape = cell_shape(cell);
    if (shape.valid) visit(shape, end - begin, indices);
  }
}

/// Adds the cell's n_points · n_h n_hᵀ when it is planar and near-vertical; returns what it added
/// to the along-track entry (−1 when the cell does not count).
double add_information(const CellShape& s, std::size_t n, const RealismConfig& c, Eigen::Matrix2d* info) {
  if (!(s.lambda2 - s.lambda3 > c.planar_ratio * s.lambda1) || !(std::abs(s.normal.z()) < c.max_normal_z)) return -1.0;
  const Eigen::Vector2d n_h = s.normal.head<2>().normalized();  // |n_z| < 0.7: the horizontal part is ≥ 0.71
  const Eigen::Matrix2d added = static_cast<double>(n) * n_h * n_h.transpose();
  *info += added;
  return added(0, 0);
}

/// The most frequent id among the cell's points (ties: the smaller id).
std::uint32_t majority_id(const std::vector<std::uint32_t>& ids, const std::vector<std::size_t>& indices, std::vector<std::uint32_t>* scratch) {
  scratch->clear();
  for (std::size_t i : indices) scratch->push_back(ids[i] & 0xFFFFu);
  std::sort(scratch->begin(), scratch->end());
  std::uint32_t best = scratch->front();
  std::size_t best_count = 0;
  for (std::size_t b = 0, e = 0; b < scratch->size(); b = e) {
    while (e < scratch->size() && (*scratch)[e] == (*scratch)[b]) ++e;
    if (e - b > best_count) best = (*scratch)[b], best_count = e - b;
  }
  return best;
}

double ratio_or_nan(double a, double b) { return b > 0 ? a / b : kNaN; }

}  // namespace

RealismClass realism_class_of_label(std::uint32_t label) {
  const std::uint32_t id = label & 0xFFFFu;
  if (id >= 40 && id <= 99) return RealismClass::kStatic;
  if (id >= 10 && id <= 32) return RealismClass::kSemiStatic;
  if (id >= 252 && id <= 259) return RealismClass::kDynamic;
  return RealismClass::kUnlabelled;
}

std::string RealismConfig::validate() const {
  if (!(min_range >= 0) || !std::isfinite(min_range)) return "min_range: expected a finite value ≥ 0 m";
  if (!(max_range > min_range) || !std::isfinite(max_range)) return "max_range: expected a finite value > min_range";
  if (!(range_bin > 0) || !std::isfinite(range_bin)) return "range_bin: expected a finite value > 0 m";
  if ((max_range - min_range) / range_bin > 1e6) return "range_bin: more than 1e6 range bins";
  if (!(cell_size > 0) || !std::isfinite(cell_size)) return "cell_size: expected a finite value > 0 m";
  if (min_cell_points < 3) return "min_cell_points: expected at least 3";
  if (shape_bins < 1 || shape_bins > 10000) return "shape_bins: expected 1…10000";
  if (!(planar_ratio >= 0 && planar_ratio < 1)) return "planar_ratio: expected a value in [0, 1)";
  if (!(max_normal_z > 0 && max_normal_z <= 1)) return "max_normal_z: expected a value in (0, 1]";
  if (!(beside_max_along > 0) || !std::isfinite(beside_max_along)) return "beside_max_along: expected a finite value > 0 m";
  if (!(beside_min_lateral >= 0) || !(beside_max_lateral > beside_min_lateral) || !std::isfinite(beside_max_lateral)) {
    return "beside_min_lateral, beside_max_lateral: expected finite values 0 ≤ min < max m";
  }
  if (beside_min_points < 1) return "beside_min_points: expected at least 1";
  if (!std::isfinite(low_kept_share)) return "low_kept_share: expected a finite value";
  for (std::size_t i = 0; i < semi_static_edges.size(); ++i) {
    const double e = semi_static_edges[i];
    if (!(e > 0 && e < 1) || (i > 0 && !(e > semi_static_edges[i - 1]))) return "semi_static_edges: expected increasing values in (0, 1)";
  }
  return "";
}

int RealismConfig::range_bins() const { return static_cast<int>(std::ceil((max_range - min_range) / range_bin - 1e-9)); }

CellShape cell_shape(const std::vector<Eigen::Vector3d>& points) {
  CellShape s;
  if (points.size() < 2) return s;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points) cov += (p - mean) * (p - mean).transpose();
  cov /= static_cast<double>(points.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);  // eigenvalues ascending
  s.lambda1 = std::max(eig.eigenvalues()(2), 0.0);
  s.lambda2 = std::max(eig.eigenvalues()(1), 0.0);
  s.lambda3 = std::max(eig.eigenvalues()(0), 0.0);
  s.normal = eig.eigenvectors().col(0).normalized();
  s.valid = s.lambda1 > 0;
  if (!s.valid) return s;
  s.linearity = (s.lambda1 - s.lambda2) / s.lambda1;
  s.planarity = (s.lambda2 - s.lambda3) / s.lambda1;
  s.scattering = s.lambda3 / s.lambda1;
  return s;
}

Eigen::Matrix2d along_track_information(const std::vector<Eigen::Vector3f>& points_sensor, const RealismConfig& config) {
  Eigen::Matrix2d info = Eigen::Matrix2d::Zero();
  for_each_cell(points_sensor, config, [&](const CellShape& s, std::size_t n, const std::vector<std::size_t>&) {
    add_information(s, n, config, &info);
  });
  return info;
}

ScanRealism scan_realism(const std::vector<Eigen::Vector3f>& points_sensor, const std::vector<RealismClass>& classes,
                         const RealismConfig& c, const std::vector<std::uint32_t>& ids) {
  if (!classes.empty() && classes.size() != points_sensor.size()) {
    throw std::invalid_argument("scan_realism: " + std::to_string(classes.size()) + " classes for " +
                                std::to_string(points_sensor.size()) + " points");
  }
  if (!ids.empty() && ids.size() != points_sensor.size()) {
    throw std::invalid_argument("scan_realism: " + std::to_string(ids.size()) + " ids for " +
                                std::to_string(points_sensor.size()) + " points");
  }
  ScanRealism r;
  r.points = points_sensor.size();
  r.has_classes = !classes.empty();
  r.has_ids = !ids.empty();
  std::size_t beside_pos_y = 0, beside_neg_y = 0;  // the two sides of the sensor's x axis
  r.range_counts.assign(static_cast<std::size_t>(c.range_bins()), 0.0);
  for (auto* h : {&r.linearity_counts, &r.planarity_counts, &r.scattering_counts}) h->assign(static_cast<std::size_t>(c.shape_bins), 0.0);
  std::vector<Eigen::Vector3f> in_range, static_points;
  std::vector<std::uint32_t> in_range_ids;
  in_range.reserve(points_sensor.size());
  for (std::size_t i = 0; i < points_sensor.size(); ++i) {
    const double range = points_sensor[i].cast<double>().norm();
    if (!(range >= c.min_range && range <= c.max_range)) continue;
    in_range.push_back(points_sensor[i]);
    if (r.has_ids) in_range_ids.push_back(ids[i]);
    const double bin = std::floor((range - c.min_range) / c.range_bin);
    r.range_counts[static_cast<std::size_t>(std::min(bin, r.range_counts.size() - 1.0))] += 1;
    if (r.has_ids && (ids[i] & 0xFFFFu) == c.beside_label) {
      const Eigen::Vector3d p = points_sensor[i].cast<double>();
      const double lateral = std::abs(p.y());
      if (std::abs(p.x()) < c.beside_max_along && lateral >= c.beside_min_lateral && lateral <= c.beside_max_lateral) {
        ++(p.y() > 0 ? beside_pos_y : beside_neg_y);
      }
    }
    if (!r.has_classes) continue;
    if (classes[i] == RealismClass::kStatic) static_points.push_back(points_sensor[i]);
    r.semi_static_points += classes[i] == RealismClass::kSemiStatic;
  }
  r.points_in_range = in_range.size();
  r.beside_points = std::max(beside_pos_y, beside_neg_y);
  r.building_beside = r.has_ids && r.beside_points >= c.beside_min_points;
  std::vector<std::uint32_t> scratch;
  std::map<std::uint32_t, double> by_id;
  for_each_cell(in_range, c, [&](const CellShape& s, std::size_t n, const std::vector<std::size_t>& indices) {
    ++r.cells;
    r.linearity_counts[unit_bin(s.linearity, c.shape_bins)] += 1;
    r.planarity_counts[unit_bin(s.planarity, c.shape_bins)] += 1;
    r.scattering_counts[unit_bin(s.scattering, c.shape_bins)] += 1;
    const double along = add_information(s, n, c, &r.info_all);
    if (along < 0) return;
    ++r.planar_vertical_cells;
    if (r.has_ids) by_id[majority_id(in_range_ids, indices, &scratch)] += along;
  });
  r.info_xx_by_id.assign(by_id.begin(), by_id.end());
  if (r.has_classes) r.info_static = along_track_information(static_points, c);
  return r;
}

int semi_static_bin(double share, const std::vector<double>& edges) {
  if (!std::isfinite(share)) return -1;
  return static_cast<int>(std::upper_bound(edges.begin(), edges.end(), share) - edges.begin());
}

double ScanRealism::kept_share() const { return has_classes ? ratio_or_nan(info_static(0, 0), info_all(0, 0)) : kNaN; }
double ScanRealism::along_across() const { return ratio_or_nan(info_all(0, 0), info_all(1, 1)); }
double ScanRealism::semi_static_share() const {
  return has_classes ? ratio_or_nan(static_cast<double>(semi_static_points), static_cast<double>(points_in_range)) : kNaN;
}

double js_divergence_bits(const std::vector<double>& p, const std::vector<double>& q) {
  if (p.size() != q.size()) throw std::invalid_argument("js_divergence_bits: histograms of different sizes");
  double sp = 0, sq = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!(p[i] >= 0) || !(q[i] >= 0) || !std::isfinite(p[i]) || !std::isfinite(q[i])) {
      throw std::invalid_argument("js_divergence_bits: a negative or non-finite count");
    }
    sp += p[i];
    sq += q[i];
  }
  if (!(sp > 0) || !(sq > 0)) throw std::invalid_argument("js_divergence_bits: an empty histogram");
  double js = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double a = p[i] / sp, b = q[i] / sq, m = 0.5 * (a + b);
    if (a > 0) js += 0.5 * a * std::log2(a / m);
    if (b > 0) js += 0.5 * b * std::log2(b / m);
  }
  return std::max(js, 0.0);
}

}  // namespace steadymap
