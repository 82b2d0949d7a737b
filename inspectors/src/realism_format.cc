// The realism report as a table and as JSON (the same numbers).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>

#include <nlohmann/json.hpp>

#include "steadymap/formats/util/atomic_file.h"
#include "steadymap/inspectors/realism_report.h"

namespace steadymap {
namespace {

/// "%.*f", or "-" for NaN (a statistic that does not exist for the set).
std::string num(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string padded(const std::string& s, std::size_t width) { return s.size() >= width ? s : s + std::string(width - s.size(), ' '); }
std::string right(const std::string& s, std::size_t width) { return s.size() >= width ? s : std::string(width - s.size(), ' ') + s; }

nlohmann::json information(const Eigen::Matrix2d& m) { return {m(0, 0), m(0, 1), m(1, 1)}; }

using ById = std::vector<std::pair<std::uint32_t, double>>;

double total_of(const ById& by_id) {
  double total = 0;
  for (const auto& [id, v] : by_id) total += v;
  return total;
}

/// {"id": value / total} with shares, else {"id": value}; values as they are when total is 0 (JSON
/// orders the keys as strings).
nlohmann::json by_id_json(const ById& by_id, bool shares) {
  const double total = total_of(by_id);
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [id, v] : by_id) j[std::to_string(id)] = shares && total > 0 ? v / total : v;
  return j;
}

/// "id share, id share, ..." of the `top` largest shares.
std::string top_ids(const ById& by_id, std::size_t top) {
  const double total = total_of(by_id);
  ById sorted = by_id;
  std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  std::string out;
  for (std::size_t k = 0; k < sorted.size() && k < top && total > 0; ++k) {
    out += (k ? ", " : "") + std::to_string(sorted[k].first) + " " + num(100.0 * sorted[k].second / total, 0) + "%";
  }
  return out.empty() ? "-" : out;
}

nlohmann::json kept_json(const KeptSummary& k) { return {{"median", k.median}, {"p10", k.p10}, {"p90", k.p90}, {"scans", k.scans}}; }

nlohmann::json set_json(const DataSetRealism& d, const RealismConfig& c) {
  nlohmann::json scans = nlohmann::json::array();
  for (std::size_t j = 0; j < d.scans.size(); ++j) {
    const ScanRealism& s = d.scans[j];
    scans.push_back({{"file", std::filesystem::path(d.input.scan_paths[d.scan_indices[j]]).filename().string()},
                     {"points", s.points},
                     {"points_in_range", s.points_in_range},
                     {"cells", s.cells},
                     {"planar_vertical_cells", s.planar_vertical_cells},
                     {"info_all_xx_xy_yy", information(s.info_all)},
                     {"info_static_xx_xy_yy", information(s.info_static)},
                     {"kept_share", s.kept_share()},
                     {"along_across", s.along_across()},
                     {"semi_static_share", s.semi_static_share()},
                     {"beside_points", s.has_ids ? nlohmann::json(s.beside_points) : nlohmann::json()},
                     {"building_beside", s.has_ids ? nlohmann::json(s.building_beside) : nlohmann::json()},
                     {"info_xx_by_id", s.has_ids ? by_id_json(s.info_xx_by_id, false) : nlohmann::json()}});
  }
  return {{"name", d.input.name},
          {"role", d.role},
          {"layout", d.input.layout},
          {"classes", d.input.class_source},
          {"scans_in_folder", d.input.scan_paths.size()},
          {"scans", d.scans.size()},
          {"median_points", d.median_points},
          {"kept_share", kept_json(d.kept)},
          {"along_across_median", d.along_across_median},
          {"semi_static_median", d.semi_static_median},
          {"along_track_by_id",
           {{"all", by_id_json(d.along_by_id, true)},
            {"low_kept", {{"below", c.low_kept_share}, {"scans", d.low_scans}, {"by_id", by_id_json(d.along_by_id_low, true)}}}}},
          {"kept_share_by_frontage",
           {{"building_beside", kept_json(d.kept_building_beside)}, {"no_building", kept_json(d.kept_no_building)}}},
          {"histograms",
           {{"range_from_m", c.min_range},
            {"range_bin_m", c.range_bin},
            {"range", d.pooled.range},
            {"linearity", d.pooled.linearity},
            {"planarity", d.pooled.planarity},
            {"scattering", d.pooled.scattering}}},
          {"per_scan", scans}};
}

}  // namespace

std::string realism_to_text(const RealismReport& r) {
  std::size_t w = 8;
  for (const DataSetRealism& d : r.sets) w = std::max(w, d.input.name.size() + 2);
  std::string out = "Realism (sensor frame, x = heading line; kept = I_xx(static) / I_xx(all); cells per shape histogram)\n";
  out += padded("data set", w) + "role  layout         classes  scans  points/scan  kept med    p10    p90  along/across  semi-static\n";
  for (const DataSetRealism& d : r.sets) {
    out += padded(d.input.name, w) + padded(d.role, 6) + padded(d.input.layout, 15) + padded(d.input.class_source, 7) +
           right(std::to_string(d.scans.size()), 7) + right(num(d.median_points, 0), 13) + right(num(d.kept.median, 3), 10) +
           right(num(d.kept.p10, 3), 7) + right(num(d.kept.p90, 3), 7) + right(num(d.along_across_median, 3), 14) +
           right(num(d.semi_static_median, 3), 13) + "\n";
  }
  if (std::any_of(r.sets.begin(), r.sets.end(), [](const DataSetRealism& d) { return d.has_ids(); })) {
    const RealismConfig& c = r.config;
    out += "\nKept share by frontage (building beside: >= " + std::to_string(c.beside_min_points) + " points of id " +
           std::to_string(c.beside_label) + " within " + num(c.beside_max_along, 0) + " m along, " + num(c.beside_min_lateral, 0) +
           "-" + num(c.beside_max_lateral, 0) + " m to one side)\n";
    out += padded("data set", w) + "   beside: scans  kept med    p10   no building: scans  kept med    p10\n";
    for (const DataSetRealism& d : r.sets) {
      const KeptSummary &b = d.kept_building_beside, &o = d.kept_no_building;
      if (!d.has_ids()) continue;
      out += padded(d.input.name, w) + right(std::to_string(b.scans), 16) + right(num(b.median, 3), 10) + right(num(b.p10, 3), 7) +
             right(std::to_string(o.scans), 21) + right(num(o.median, 3), 10) + right(num(o.p10, 3), 7) + "\n";
    }
    out += "\nAlong-track information (I_xx, all points) by the majority SemanticKITTI id of its cells, largest shares\n";
    out += padded("data set", w) + "all scans" + std::string(40, ' ') + "scans with kept < " + num(r.config.low_kept_share, 2) + "\n";
    for (const DataSetRealism& d : r.sets) {
      if (!d.has_ids()) continue;
      out += padded(d.input.name, w) + padded(top_ids(d.along_by_id, 5) + " ", 49) + std::to_string(d.low_scans) + ": " +
             top_ids(d.along_by_id_low, 5) + "\n";
    }
  }
  if (r.pairs.empty()) return out;
  out += "\nJensen-Shannon divergence [bits] of the pooled histograms\n";
  out += padded("sim", w) + padded("real", w) + "   range  linearity  planarity  scattering\n";
  for (const RealismPair& p : r.pairs) {
    out += padded(r.sets[p.sim].input.name, w) + padded(r.sets[p.real].input.name, w) + right(num(p.range, 4), 8) +
           right(num(p.linearity, 4), 11) + right(num(p.planarity, 4), 11) + right(num(p.scattering, 4), 12) + "\n";
  }
  return out;
}

std::string realism_to_json(const RealismReport& r) {
  const RealismConfig& c = r.config;
  nlohmann::json sets = nlohmann::json::array(), pairs = nlohmann::json::array();
  for (const DataSetRealism& d : r.sets) sets.push_back(set_json(d, c));
  for (const RealismPair& p : r.pairs) {
    pairs.push_back({{"sim", r.sets[p.sim].input.name},
                     {"real", r.sets[p.real].input.name},
                     {"js_bits", {{"range", p.range}, {"linearity", p.linearity}, {"planarity", p.planarity}, {"scattering", p.scattering}}}});
  }
  const nlohmann::json j = {{"config",
                             {{"min_range_m", c.min_range},
                              {"max_range_m", c.max_range},
                              {"cell_size_m", c.cell_size},
                              {"min_cell_points", c.min_cell_points},
                              {"shape_bins", c.shape_bins},
                              {"planar_ratio", c.planar_ratio},
                              {"max_normal_z", c.max_normal_z},
                              {"beside_label", c.beside_label},
                              {"beside_max_along_m", c.beside_max_along},
                              {"beside_lateral_m", {c.beside_min_lateral, c.beside_max_lateral}},
                              {"beside_min_points", c.beside_min_points},
                              {"low_kept_share", c.low_kept_share}}},
                            {"data_sets", sets},
                            {"pairs", pairs}};
  return j.dump(2);
}

void write_realism_json(const std::string& path, const RealismReport& report) {
  write_text_atomically(path, [&](std::ostream& out) { out << realism_to_json(report) << "\n"; });
}

}  // namespace steadymap
