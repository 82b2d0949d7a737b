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

nlohmann::json semi_static_json(const DataSetRealism& d, const RealismConfig& c) {
  nlohmann::json bins = nlohmann::json::array();
  for (std::size_t i = 0; i < d.kept_by_semi_static.size(); ++i) {
    nlohmann::json b = kept_json(d.kept_by_semi_static[i]);
    b["from"] = i == 0 ? 0.0 : c.semi_static_edges[i - 1];
    b["below"] = i < c.semi_static_edges.size() ? nlohmann::json(c.semi_static_edges[i]) : nlohmann::json();
    bins.push_back(b);
  }
  return bins;
}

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
          {"kept_share_by_semi_static", semi_static_json(d, c)},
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

/// "< 3%", "3-8%", ..., ">= 15%" for the bins of `edges`.
std::string bin_label(const std::vector<double>& edges, std::size_t i) {
  if (edges.empty()) return "all";
  if (i == 0) return "< " + num(100 * edges[0], 0) + "%";
  if (i == edges.size()) return ">= " + num(100 * edges.back(), 0) + "%";
  return num(100 * edges[i - 1], 0) + "-" + num(100 * edges[i], 0) + "%";
}

std::string semi_static_text(const RealismReport& r, std::size_t w) {
  const std::vector<double>& edges = r.config.semi_static_edges;
  std::string out = "\nKept share by the scan's semi-static share (scans: median kept [p10, p90])\n" + padded("data set", w);
  for (std::size_t i = 0; i <= edges.size(); ++i) out += padded(bin_label(edges, i), 26);
  out += "\n";
  for (const DataSetRealism& d : r.sets) {
    if (d.kept.scans == 0) continue;
    out += padded(d.input.name, w);
    for (const KeptSummary& k : d.kept_by_semi_static) {
      out += padded(k.scans ? std::to_string(k.scans) + ": " + num(k.median, 3) + " [" + num(k.p10, 2) + ", " + num(k.p90, 2) + "]" : "-", 26);
    }
    out += "\n";
  }
  return out;
}

std::string vec_text(const Eigen::Vector3d& v, double scale_xy, double scale_yaw, int digits, std::size_t width) {
  return right(num(v.x() * scale_xy, digits), width) + right(num(v.y() * scale_xy, digits), width) + right(num(v.z() * scale_yaw, digits), width);
}

std::string ground_truth_text(const RealismReport& r) {
  std::size_t w = 8;
  for (const GroundTruthSet& g : r.ground_truths) w = std::max(w, g.name.size() + 2);
  std::string out =
      "\nGround truth (gt/radar_odometry.csv chained; jitter = robust sigma of the rows about their " +
      std::to_string(r.gt_config.window) + "-row moving mean, ac1 its lag-1 autocorrelation, hf = robust sigma of the second difference / sqrt 6 of moving rows (x >= " + num(r.gt_config.moving_row, 2) + " m);\n"
      "closure where the route closes, drift of the chained rows started at the truth's first pose, rmse/max after the best rigid fit)\n";
  out += padded("data set", w) +
         "role   rows     km  closure m   m/km  drift m   m/km  rmse m  max m   jitter x mm  y mm  yaw mrad    ac1 x     y   yaw     hf x mm  y mm  yaw mrad\n";
  for (const GroundTruthSet& g : r.ground_truths) {
    const GroundTruthRealism& s = g.stats;
    out += padded(g.name, w) + padded(g.role, 5) + right(std::to_string(s.rows), 6) + right(num(s.length_m / 1000, 3), 7) +
           right(num(s.closure_m, 3), 11) + right(num(s.closure_per_km, 3), 7) + right(num(s.drift_m, 3), 9) +
           right(num(s.drift_per_km, 3), 7) + right(num(s.aligned_rmse_m, 3), 8) + right(num(s.aligned_max_m, 3), 7) +
           right(num(s.jitter.x() * 1e3, 1), 14) + right(num(s.jitter.y() * 1e3, 1), 6) + right(num(s.jitter.z() * 1e3, 2), 10) +
           vec_text(s.jitter_ac1, 1, 1, 2, 6) + "   " + right(num(s.jitter_hf.x() * 1e3, 1), 9) + right(num(s.jitter_hf.y() * 1e3, 1), 6) +
           right(num(s.jitter_hf.z() * 1e3, 2), 10) + "\n";
  }
  bool header = false;
  for (const GroundTruthSet& sim : r.ground_truths) {
    if (sim.role != "sim") continue;
    for (const GroundTruthSet& real : r.ground_truths) {
      if (real.role != "real") continue;
      if (!header) {
        out += "\nsim / real: jitter x, y, yaw (target 0.5-1.5), drift per km / real closure per km (target <= 2)\n";
        header = true;
      }
      const GroundTruthRealism &a = sim.stats, &b = real.stats;
      out += padded(sim.name, w) + padded(real.name, w) + right(num(a.jitter.x() / b.jitter.x(), 2), 7) +
             right(num(a.jitter.y() / b.jitter.y(), 2), 7) + right(num(a.jitter.z() / b.jitter.z(), 2), 7) +
             right(num(a.drift_per_km / b.closure_per_km, 2), 9) + "\n";
    }
  }
  return out;
}

nlohmann::json ground_truth_json(const GroundTruthSet& g) {
  const GroundTruthRealism& s = g.stats;
  auto v3 = [](const Eigen::Vector3d& v) { return nlohmann::json{{"x", v.x()}, {"y", v.y()}, {"yaw", v.z()}}; };
  return {{"name", g.name},
          {"role", g.role},
          {"rows", s.rows},
          {"length_m", s.length_m},
          {"end_to_start_m", s.end_to_start_m},
          {"closes", s.closes},
          {"closure_m", s.closure_m},
          {"closure_per_km", s.closure_per_km},
          {"has_truth", s.has_truth},
          {"truth_poses", s.truth_poses},
          {"drift_m", s.drift_m},
          {"drift_per_km", s.drift_per_km},
          {"aligned_rmse_m", s.aligned_rmse_m},
          {"aligned_max_m", s.aligned_max_m},
          {"jitter", v3(s.jitter)},
          {"jitter_ac1", v3(s.jitter_ac1)},
          {"jitter_hf", v3(s.jitter_hf)}};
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
  if (std::any_of(r.sets.begin(), r.sets.end(), [](const DataSetRealism& d) { return d.kept.scans > 0; })) out += semi_static_text(r, w);
  if (!r.ground_truths.empty()) out += ground_truth_text(r);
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
  nlohmann::json gts = nlohmann::json::array();
  for (const GroundTruthSet& g : r.ground_truths) gts.push_back(ground_truth_json(g));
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
                              {"low_kept_share", c.low_kept_share},
                              {"semi_static_edges", c.semi_static_edges},
                              {"gt_window_rows", r.gt_config.window}}},
                            {"data_sets", sets},
                            {"ground_truths", gts},
                            {"pairs", pairs}};
  return j.dump(2);
}

void write_realism_json(const std::string& path, const RealismReport& report) {
  write_text_atomically(path, [&](std::ostream& out) { out << realism_to_json(report) << "\n"; });
}

}  // namespace steadymap
