// diff_archives: a merge join of the two maps' sorted cell keys, one tile at a time.
#include "steadymap/inspectors/diff.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <Eigen/Dense>

#include "steadymap/inspectors/render_palette.h"

namespace steadymap {
namespace {

enum Kind { kOnlyA = 1, kOnlyB = 2, kChanged = 3 };

// Everything the join needs besides the cells: both archives' parameters and the optional output.
struct JoinContext {
  const ArchiveMetadata& a;
  const ArchiveMetadata& b;
  PointSink* out;
};

void write_point(const JoinContext& ctx, Kind kind, const CellKey& key, const NdtCell* ca, const NdtCell* cb,
                 double mean_shift, double bhattacharyya) {
  if (!ctx.out) return;
  const NdtCell& ref = ca ? *ca : *cb;
  const Eigen::Vector3d p = ref.mean_world(key, ctx.a.voxel_size);
  const int dominant = dominant_class(ref.class_points);
  const Rgb color = kind == kOnlyA ? kOnlyInFirstColor : (kind == kOnlyB ? kOnlyInOtherColor : kChangedColor);
  const double row[] = {p.x(), p.y(), p.z(), double(color.r), double(color.g), double(color.b), double(kind),
                        dominant < 0 ? 255.0 : double(dominant), ca ? double(ca->n) : 0.0, cb ? double(cb->n) : 0.0,
                        ca ? double(ca->log_odds) : 0.0, cb ? double(cb->log_odds) : 0.0, mean_shift, bhattacharyya};
  ctx.out->add(row);
}

void count_only(const JoinContext& ctx, Kind kind, const CellKey& key, const NdtCell& c, DiffCounts* d) {
  if (kind == kOnlyA) {
    ++d->only_a;
    for (int k = 0; k < 3; ++k) d->missing_in_b[k] += c.class_points[k];
    write_point(ctx, kind, key, &c, nullptr, 0.0, -1.0);
  } else {
    ++d->only_b;
    for (int k = 0; k < 3; ++k) d->missing_in_a[k] += c.class_points[k];
    write_point(ctx, kind, key, nullptr, &c, 0.0, -1.0);
  }
}

void count_common(const JoinContext& ctx, const CellKey& key, const NdtCell& ca, const NdtCell& cb, DiffCounts* d) {
  ++d->common;
  for (int k = 0; k < 3; ++k) {
    if (ca.class_points[k] > cb.class_points[k]) d->missing_in_b[k] += ca.class_points[k] - cb.class_points[k];
    if (cb.class_points[k] > ca.class_points[k]) d->missing_in_a[k] += cb.class_points[k] - ca.class_points[k];
  }
  const double dl = double(cb.log_odds) - double(ca.log_odds);
  d->log_odds_change_sum += dl;
  d->log_odds_abs_change_sum += std::abs(dl);
  d->became_occupied += (ca.log_odds <= 0 && cb.log_odds > 0);
  d->became_free += (ca.log_odds > 0 && cb.log_odds <= 0);
  double shift = 0.0, bhatt = -1.0;
  if (ca.n > 0 && cb.n > 0) {
    shift = (cb.mean_vector() - ca.mean_vector()).norm();  // Same key: offsets share the cell centre.
    ++d->mean_shift_count;
    d->mean_shift_sum += shift;
    d->mean_shift_max = std::max(d->mean_shift_max, shift);
  }
  Eigen::Vector3d ma, mb;
  Eigen::Matrix3d sa, sb;
  const bool ga = cell_gaussian(ca, ctx.a.gaussian, &ma, &sa);
  const bool gb = cell_gaussian(cb, ctx.b.gaussian, &mb, &sb);
  if (ga && gb) {
    bhatt = bhattacharyya_distance(ma, sa, mb, sb);
    ++d->gaussian_both;
    d->bhattacharyya_sum += bhatt;
    d->bhattacharyya_max = std::max(d->bhattacharyya_max, bhatt);
  } else {
    d->gaussian_only_a += ga;
    d->gaussian_only_b += gb;
  }
  if (ca != cb) {
    ++d->common_changed;
    write_point(ctx, kChanged, key, &ca, &cb, shift, bhatt);
  }
}

// a or b is an empty Submap where that map has no such tile.
DiffCounts join_submaps(const JoinContext& ctx, const Submap& a, const Submap& b) {
  DiffCounts d;
  d.cells_a = a.cells.size();
  d.cells_b = b.cells.size();
  for (const NdtCell& c : a.cells)
    for (int k = 0; k < 3; ++k) d.points_a[k] += c.class_points[k];
  for (const NdtCell& c : b.cells)
    for (int k = 0; k < 3; ++k) d.points_b[k] += c.class_points[k];
  std::size_t i = 0, j = 0;
  while (i < a.keys.size() || j < b.keys.size()) {
    if (j == b.keys.size() || (i < a.keys.size() && a.keys[i] < b.keys[j])) {
      count_only(ctx, kOnlyA, a.keys[i], a.cells[i], &d), ++i;
    } else if (i == a.keys.size() || b.keys[j] < a.keys[i]) {
      count_only(ctx, kOnlyB, b.keys[j], b.cells[j], &d), ++j;
    } else {
      count_common(ctx, a.keys[i], a.cells[i], b.cells[j], &d), ++i, ++j;
    }
  }
  return d;
}

std::vector<TileKey> union_of_tiles(const ArchiveReader& a, const ArchiveReader& b) {
  std::set<TileKey> keys;
  for (const SubmapInfo& info : a.index()) keys.insert(info.key);
  for (const SubmapInfo& info : b.index()) keys.insert(info.key);
  return {keys.begin(), keys.end()};
}

}  // namespace

double bhattacharyya_distance(const Eigen::Vector3d& mean_a, const Eigen::Matrix3d& cov_a, const Eigen::Vector3d& mean_b,
                              const Eigen::Matrix3d& cov_b) {
  const Eigen::Matrix3d cov = 0.5 * (cov_a + cov_b);
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(cov);
  const Eigen::Vector3d delta = mean_b - mean_a;
  const double mahalanobis = delta.dot(ldlt.solve(delta));
  const double log_det = std::log(cov.determinant());
  const double log_det_a = std::log(cov_a.determinant()), log_det_b = std::log(cov_b.determinant());
  return std::max(0.0, mahalanobis / 8.0 + 0.5 * (log_det - 0.5 * (log_det_a + log_det_b)));
}

std::vector<PointField> diff_point_fields() {
  using T = PointFieldType;
  return {{"x", T::kFloat32},        {"y", T::kFloat32},          {"z", T::kFloat32},      {"red", T::kUint8},
          {"green", T::kUint8},      {"blue", T::kUint8},         {"kind", T::kUint8},     {"dynamic_class", T::kUint8},
          {"n_a", T::kUint32},       {"n_b", T::kUint32},         {"log_odds_a", T::kFloat32}, {"log_odds_b", T::kFloat32},
          {"mean_shift", T::kFloat32}, {"bhattacharyya", T::kFloat32}};
}

DiffResult diff_archives(const std::string& path_a, const std::string& path_b, const DiffConfig& config,
                         PointSink* differing) {
  const ArchiveReader a(path_a);
  const ArchiveReader b(path_b);
  DiffResult r;
  r.path_a = path_a;
  r.path_b = path_b;
  r.classes_a = a.metadata().map_classes.to_string();
  r.classes_b = b.metadata().map_classes.to_string();
  r.warnings = check_comparable(a.metadata(), b.metadata(), config, path_a, path_b);
  if (differing && differing->fields().size() != diff_point_fields().size()) throw std::logic_error("diff: sink fields");
  const JoinContext ctx{a.metadata(), b.metadata(), differing};
  for (const TileKey& key : union_of_tiles(a, b)) {
    SubmapDiff s;
    s.key = key;
    s.in_a = a.find(key) != nullptr;
    s.in_b = b.find(key) != nullptr;
    const Submap sa = s.in_a ? a.load_submap(key) : Submap{};
    const Submap sb = s.in_b ? b.load_submap(key) : Submap{};
    s.counts = join_submaps(ctx, sa, sb);
    r.total.add(s.counts);
    r.submaps.push_back(s);
  }
  if (differing) {
    r.points_written = differing->count();
    differing->finish();
  }
  return r;
}

}  // namespace steadymap
