// Comparability of two archives, sums of diff tallies, and the text / JSON reports.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "steadymap/formats/error.h"
#include "steadymap/inspectors/diff.h"

namespace steadymap {
namespace {

using ull = unsigned long long;

std::string fmt(const char* format, double a, double b) {
  char buf[128];
  std::snprintf(buf, sizeof buf, format, a, b);
  return buf;
}

std::string vec(const Eigen::Vector3d& v, const char* format = "(%.6g %.6g %.6g)") {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, v.x(), v.y(), v.z());
  return buf;
}
constexpr const char* kMetres = "(%.3f %.3f %.3f)";
constexpr const char* kRadians = "(%.6f %.6f %.6f)";

double angle_difference(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * M_PI)); }

bool same_sources(const std::vector<SourceTraversal>& a, const std::vector<SourceTraversal>& b) { return a == b; }

bool same_gaussian(const GaussianParams& a, const GaussianParams& b) {
  return a.min_points == b.min_points && a.min_eigen_ratio == b.min_eigen_ratio;
}

bool same_occupancy(const OccupancyParams& a, const OccupancyParams& b) {
  return a.hit_log_odds == b.hit_log_odds && a.miss_log_odds_empty == b.miss_log_odds_empty &&
         a.max_ray_length == b.max_ray_length && a.clamp == b.clamp && a.free_lik_min == b.free_lik_min &&
         a.free_lik_scale == b.free_lik_scale && a.sensor_noise == b.sensor_noise &&
         a.range_noise_divisor == b.range_noise_divisor && a.stop_before_hit_cells == b.stop_before_hit_cells;
}

}  // namespace

namespace {

using Fail = std::function<void(const std::string& object, const std::string& what)>;

void check_grid(const ArchiveMetadata& a, const ArchiveMetadata& b, const Fail& fail) {
  if (std::abs(a.voxel_size - b.voxel_size) > 1e-9) {
    fail("/parameters@voxel_size", fmt("voxel size %g m in A, %g m in B", a.voxel_size, b.voxel_size));
  }
  if ((a.tiling.size - b.tiling.size).cwiseAbs().maxCoeff() > 1e-9) {
    fail("/parameters@submap_size", "submap size " + vec(a.tiling.size) + " m in A, " + vec(b.tiling.size) + " m in B");
  }
  if ((a.tiling.origin - b.tiling.origin).cwiseAbs().maxCoeff() > 1e-9) {
    fail("/parameters@submap_origin", "submap origin " + vec(a.tiling.origin) + " in A, " + vec(b.tiling.origin) + " in B");
  }
}

void check_frame(const Georeference& ga, const Georeference& gb, const DiffConfig& config, const Fail& fail) {
  if (ga.utm_zone != gb.utm_zone) {
    fail("/frame@utm_zone", "UTM zone '" + ga.utm_zone + "' in A, '" + gb.utm_zone + "' in B (different world frames)");
  }
  if ((ga.origin_ned - gb.origin_ned).norm() > config.origin_tolerance_m) {
    fail("/frame@origin_northing_easting_down", "world origin N E D " + vec(ga.origin_ned, kMetres) + " in A, " +
                                                    vec(gb.origin_ned, kMetres) + " in B (different world frames)");
  }
  for (int i = 0; i < 3; ++i) {
    if (angle_difference(ga.origin_rpy[i], gb.origin_rpy[i]) > config.rotation_tolerance_rad) {
      fail("/frame@origin_roll_pitch_yaw", "world orientation " + vec(ga.origin_rpy, kRadians) + " rad in A, " +
                                               vec(gb.origin_rpy, kRadians) + " rad in B (different world frames)");
    }
  }
}

std::vector<std::string> lesser_differences(const ArchiveMetadata& a, const ArchiveMetadata& b) {
  std::vector<std::string> warnings;
  if (a.georeference.frame_definition != b.georeference.frame_definition) warnings.push_back("frame definitions are worded differently");
  if (a.map_classes != b.map_classes) {
    warnings.push_back("map classes differ: " + a.map_classes.to_string() + " in A, " + b.map_classes.to_string() + " in B");
  }
  if (!same_sources(a.sources, b.sources)) warnings.push_back("the maps were built from different traversals or time ranges");
  if (!same_gaussian(a.gaussian, b.gaussian)) warnings.push_back("Gaussian parameters differ: divergences use each map's own");
  if (!same_occupancy(a.occupancy, b.occupancy)) warnings.push_back("occupancy constants differ: log-odds are not on one scale");
  if (a.writer_version != b.writer_version) {
    warnings.push_back("written by different versions: " + a.writer_version + " / " + b.writer_version);
  }
  return warnings;
}

}  // namespace

std::vector<std::string> check_comparable(const ArchiveMetadata& a, const ArchiveMetadata& b, const DiffConfig& config,
                                          const std::string& path_a, const std::string& path_b) {
  const Fail fail = [&](const std::string& object, const std::string& what) {
    throw InputError(located(path_b, object, "not comparable with " + path_a + ": " + what));
  };
  check_grid(a, b, fail);
  check_frame(a.georeference, b.georeference, config, fail);
  return lesser_differences(a, b);
}

void DiffCounts::add(const DiffCounts& o) {
  cells_a += o.cells_a, cells_b += o.cells_b, only_a += o.only_a, only_b += o.only_b, common += o.common;
  common_changed += o.common_changed;
  mean_shift_count += o.mean_shift_count, mean_shift_sum += o.mean_shift_sum;
  mean_shift_max = std::max(mean_shift_max, o.mean_shift_max);
  gaussian_both += o.gaussian_both, gaussian_only_a += o.gaussian_only_a, gaussian_only_b += o.gaussian_only_b;
  bhattacharyya_sum += o.bhattacharyya_sum;
  bhattacharyya_max = std::max(bhattacharyya_max, o.bhattacharyya_max);
  log_odds_change_sum += o.log_odds_change_sum, log_odds_abs_change_sum += o.log_odds_abs_change_sum;
  became_occupied += o.became_occupied, became_free += o.became_free;
  for (int k = 0; k < 3; ++k) {
    points_a[k] += o.points_a[k], points_b[k] += o.points_b[k];
    missing_in_b[k] += o.missing_in_b[k], missing_in_a[k] += o.missing_in_a[k];
  }
}

double DiffCounts::share_missing_in_b(int k) const { return points_a[k] ? double(missing_in_b[k]) / double(points_a[k]) : 0.0; }
double DiffCounts::share_missing_in_a(int k) const { return points_b[k] ? double(missing_in_a[k]) / double(points_b[k]) : 0.0; }

namespace {

double mean_of(double sum, std::uint64_t n) { return n ? sum / double(n) : 0.0; }

std::string counts_line(const DiffCounts& d) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "only A %llu  only B %llu  common %llu (changed %llu)  shift mean %.3f max %.3f m", ull(d.only_a),
                ull(d.only_b), ull(d.common), ull(d.common_changed), mean_of(d.mean_shift_sum, d.mean_shift_count),
                d.mean_shift_max);
  return buf;
}

std::string class_line(const char* title, const std::array<std::uint64_t, 3>& missing, const std::array<std::uint64_t, 3>& of) {
  std::string s = title;
  const char* names[] = {"S", "E", "D"};
  for (int k = 0; k < 3; ++k) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "  %s %llu/%llu (%.1f%%)", names[k], ull(missing[k]), ull(of[k]),
                  of[k] ? 100.0 * double(missing[k]) / double(of[k]) : 0.0);
    s += buf;
  }
  return s + "\n";
}

}  // namespace

std::string diff_to_text(const DiffResult& r) {
  const DiffCounts& t = r.total;
  std::ostringstream out;
  char buf[512];
  out << "A " << r.path_a << " (map classes " << r.classes_a << ")\nB " << r.path_b << " (map classes " << r.classes_b << ")\n";
  for (const std::string& w : r.warnings) out << "warning: " << w << "\n";
  out << "submaps          " << r.submaps.size() << "\n";
  for (const SubmapDiff& s : r.submaps) {
    std::snprintf(buf, sizeof buf, "  %-14s %s  ", submap_group_name(s.key).c_str(), s.in_a && s.in_b ? "A B" : (s.in_a ? "A -" : "- B"));
    out << buf << counts_line(s.counts) << "\n";
  }
  std::snprintf(buf, sizeof buf, "cells            A %llu, B %llu\n", ull(t.cells_a), ull(t.cells_b));
  out << buf << "total            " << counts_line(t) << "\n";
  std::snprintf(buf, sizeof buf,
                "gaussians        both %llu, only A %llu, only B %llu; Bhattacharyya mean %.4f max %.4f\n"
                "occupancy        log-odds change B-A mean %+.4f, mean |change| %.4f; became occupied %llu, became free %llu\n",
                ull(t.gaussian_both), ull(t.gaussian_only_a), ull(t.gaussian_only_b), mean_of(t.bhattacharyya_sum, t.gaussian_both),
                t.bhattacharyya_max, mean_of(t.log_odds_change_sum, t.common), mean_of(t.log_odds_abs_change_sum, t.common),
                ull(t.became_occupied), ull(t.became_free));
  out << buf;
  out << class_line("A's points B lacks", t.missing_in_b, t.points_a);
  out << class_line("B's points A lacks", t.missing_in_a, t.points_b);
  if (r.points_written) out << "differing cells written: " << r.points_written << "\n";
  out << (r.identical() ? "maps are identical\n" : "maps differ\n");
  return out.str();
}

namespace {

nlohmann::json counts_json(const DiffCounts& d) {
  return {{"cells_a", d.cells_a},
          {"cells_b", d.cells_b},
          {"only_a", d.only_a},
          {"only_b", d.only_b},
          {"common", d.common},
          {"common_changed", d.common_changed},
          {"mean_shift", {{"count", d.mean_shift_count}, {"mean", mean_of(d.mean_shift_sum, d.mean_shift_count)}, {"max", d.mean_shift_max}}},
          {"bhattacharyya", {{"count", d.gaussian_both}, {"mean", mean_of(d.bhattacharyya_sum, d.gaussian_both)}, {"max", d.bhattacharyya_max}}},
          {"gaussian_only_a", d.gaussian_only_a},
          {"gaussian_only_b", d.gaussian_only_b},
          {"log_odds_change_mean", mean_of(d.log_odds_change_sum, d.common)},
          {"log_odds_abs_change_mean", mean_of(d.log_odds_abs_change_sum, d.common)},
          {"became_occupied", d.became_occupied},
          {"became_free", d.became_free},
          {"points_a", d.points_a},
          {"points_b", d.points_b},
          {"missing_in_b", d.missing_in_b},
          {"missing_in_a", d.missing_in_a},
          {"share_missing_in_b", {d.share_missing_in_b(0), d.share_missing_in_b(1), d.share_missing_in_b(2)}},
          {"share_missing_in_a", {d.share_missing_in_a(0), d.share_missing_in_a(1), d.share_missing_in_a(2)}},
          {"identical", d.identical()}};
}

}  // namespace

std::string diff_to_json(const DiffResult& r) {
  nlohmann::json j;
  j["a"] = {{"path", r.path_a}, {"map_classes", r.classes_a}};
  j["b"] = {{"path", r.path_b}, {"map_classes", r.classes_b}};
  j["warnings"] = r.warnings;
  j["class_order"] = {"S", "E", "D"};
  j["submaps"] = nlohmann::json::array();
  for (const SubmapDiff& s : r.submaps) {
    nlohmann::json e = counts_json(s.counts);
    e["key"] = {s.key.x, s.key.y, s.key.z};
    e["in_a"] = s.in_a;
    e["in_b"] = s.in_b;
    j["submaps"].push_back(e);
  }
  j["total"] = counts_json(r.total);
  j["points_written"] = r.points_written;
  j["identical"] = r.identical();
  return j.dump(2);
}

}  // namespace steadymap
