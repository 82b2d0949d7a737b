// Comparability of two archives, sums of diff tallies, and the text / JSON reports.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "steadymap/formats/io/archive_compare.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/inspectors/diff.h"

namespace steadymap {
namespace {

using ull = unsigned long long;

/// The same traversals and time ranges; their content digests only where both maps know them (a
/// map written before format 2.1 has none).
bool same_sources(const std::vector<SourceTraversal>& a, const std::vector<SourceTraversal>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const bool digests_agree = a[i].content_digest == 0 || b[i].content_digest == 0 || a[i].content_digest == b[i].content_digest;
    if (a[i].name != b[i].name || a[i].first_stamp_us != b[i].first_stamp_us || a[i].last_stamp_us != b[i].last_stamp_us ||
        !digests_agree) {
      return false;
    }
  }
  return true;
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
  require_same_lattice_and_frame(a, b, config, path_a, path_b, "not comparable with");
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
