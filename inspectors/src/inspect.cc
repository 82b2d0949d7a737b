#include "steadymap/inspectors/inspect.h"

#include <sys/stat.h>

#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

namespace steadymap {

ArchiveSummary summarize_archive(const std::string& path, bool scan_cells) {
  ArchiveReader reader(path);
  ArchiveSummary s;
  s.path = path;
  s.version_major = reader.version_major();
  s.version_minor = reader.version_minor();
  s.metadata = reader.metadata();
  s.total_cells = reader.total_cells();
  s.cells_scanned = scan_cells;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) s.file_bytes = static_cast<std::uint64_t>(st.st_size);
  for (const SubmapInfo& info : reader.index()) {
    SubmapSummary sub;
    sub.info = info;
    if (scan_cells) {
      const Submap submap = reader.load_submap(info.key);
      for (const NdtCell& c : submap.cells) {
        Eigen::Vector3d mean;
        Eigen::Matrix3d cov;
        if (cell_gaussian(c, s.metadata.gaussian, &mean, &cov)) ++sub.cells_with_gaussian;
        if (c.log_odds > 0) ++sub.occupied_cells;
        for (int k = 0; k < 3; ++k) sub.class_points[k] += c.class_points[k];
      }
    }
    s.submaps.push_back(sub);
  }
  return s;
}

std::string summary_to_text(const ArchiveSummary& s) {
  const ArchiveMetadata& m = s.metadata;
  std::ostringstream out;
  char buf[512];
  out << s.path << "\n";
  out << "  format           " << kArchiveFormatName << " " << s.version_major << "." << s.version_minor
      << " (written by " << m.writer_version << ")\n";
  std::snprintf(buf, sizeof buf, "  voxel size       %.3f m\n  submap size      %.1f x %.1f x %.1f m (origin %.1f %.1f %.1f)\n",
                m.voxel_size, m.tiling.size.x(), m.tiling.size.y(), m.tiling.size.z(), m.tiling.origin.x(),
                m.tiling.origin.y(), m.tiling.origin.z());
  out << buf;
  out << "  map classes      " << m.map_classes.to_string() << "\n";
  out << "  frame            " << m.georeference.frame_definition << "\n";
  std::snprintf(buf, sizeof buf, "  georeference     UTM %s, origin N %.3f E %.3f D %.3f, rpy %.5f %.5f %.5f\n",
                m.georeference.utm_zone.empty() ? "(none)" : m.georeference.utm_zone.c_str(), m.georeference.origin_ned.x(),
                m.georeference.origin_ned.y(), m.georeference.origin_ned.z(), m.georeference.origin_rpy.x(),
                m.georeference.origin_rpy.y(), m.georeference.origin_rpy.z());
  out << buf;
  for (const SourceTraversal& t : m.sources) {
    out << "  source           " << t.name << " [" << t.first_stamp_us << ", " << t.last_stamp_us << "] us\n";
  }
  for (const auto& [k, v] : m.extra) out << "  " << k << std::string(k.size() < 17 ? 17 - k.size() : 1, ' ') << v << "\n";
  out << "  submaps          " << s.submaps.size() << "\n";
  std::uint64_t gauss = 0, occ = 0;
  std::array<std::uint64_t, 3> cls{};
  for (const SubmapSummary& sub : s.submaps) {
    std::snprintf(buf, sizeof buf, "    %-14s [%8.1f %8.1f %6.1f] - [%8.1f %8.1f %6.1f)  cells %10llu",
                  submap_group_name(sub.info.key).c_str(), sub.info.bounds_min.x(), sub.info.bounds_min.y(),
                  sub.info.bounds_min.z(), sub.info.bounds_max.x(), sub.info.bounds_max.y(), sub.info.bounds_max.z(),
                  static_cast<unsigned long long>(sub.info.cell_count));
    out << buf;
    if (s.cells_scanned) {
      std::snprintf(buf, sizeof buf, "  gaussian %9llu  occupied %9llu  points S/E/D %llu/%llu/%llu",
                    static_cast<unsigned long long>(sub.cells_with_gaussian), static_cast<unsigned long long>(sub.occupied_cells),
                    static_cast<unsigned long long>(sub.class_points[0]), static_cast<unsigned long long>(sub.class_points[1]),
                    static_cast<unsigned long long>(sub.class_points[2]));
      out << buf;
    }
    out << "\n";
    gauss += sub.cells_with_gaussian;
    occ += sub.occupied_cells;
    for (int k = 0; k < 3; ++k) cls[k] += sub.class_points[k];
  }
  std::snprintf(buf, sizeof buf, "  total cells      %llu (%.1f B/cell on disk, file %llu B)\n",
                static_cast<unsigned long long>(s.total_cells), s.total_cells ? double(s.file_bytes) / double(s.total_cells) : 0.0,
                static_cast<unsigned long long>(s.file_bytes));
  out << buf;
  if (s.cells_scanned) {
    std::snprintf(buf, sizeof buf, "  with gaussian    %llu\n  occupied         %llu\n  points S/E/D     %llu / %llu / %llu\n",
                  static_cast<unsigned long long>(gauss), static_cast<unsigned long long>(occ), static_cast<unsigned long long>(cls[0]),
                  static_cast<unsigned long long>(cls[1]), static_cast<unsigned long long>(cls[2]));
    out << buf;
  }
  return out.str();
}

std::string summary_to_json(const ArchiveSummary& s) {
  const ArchiveMetadata& m = s.metadata;
  nlohmann::json j;
  j["path"] = s.path;
  j["format"] = kArchiveFormatName;
  j["format_version"] = {s.version_major, s.version_minor};
  j["writer_version"] = m.writer_version;
  j["voxel_size"] = m.voxel_size;
  j["submap_size"] = {m.tiling.size.x(), m.tiling.size.y(), m.tiling.size.z()};
  j["submap_origin"] = {m.tiling.origin.x(), m.tiling.origin.y(), m.tiling.origin.z()};
  j["map_classes"] = m.map_classes.to_string();
  j["frame"] = {{"definition", m.georeference.frame_definition},
                {"utm_zone", m.georeference.utm_zone},
                {"origin_northing_easting_down", {m.georeference.origin_ned.x(), m.georeference.origin_ned.y(), m.georeference.origin_ned.z()}},
                {"origin_roll_pitch_yaw", {m.georeference.origin_rpy.x(), m.georeference.origin_rpy.y(), m.georeference.origin_rpy.z()}}};
  j["sources"] = nlohmann::json::array();
  for (const SourceTraversal& t : m.sources) j["sources"].push_back({{"name", t.name}, {"first_stamp_us", t.first_stamp_us}, {"last_stamp_us", t.last_stamp_us}});
  j["provenance"] = m.extra;
  j["submaps"] = nlohmann::json::array();
  for (const SubmapSummary& sub : s.submaps) {
    nlohmann::json e = {{"key", {sub.info.key.x, sub.info.key.y, sub.info.key.z}},
                        {"bounds_min", {sub.info.bounds_min.x(), sub.info.bounds_min.y(), sub.info.bounds_min.z()}},
                        {"bounds_max", {sub.info.bounds_max.x(), sub.info.bounds_max.y(), sub.info.bounds_max.z()}},
                        {"cells", sub.info.cell_count}};
    if (s.cells_scanned) {
      e["cells_with_gaussian"] = sub.cells_with_gaussian;
      e["occupied_cells"] = sub.occupied_cells;
      e["class_points"] = sub.class_points;
    }
    j["submaps"].push_back(e);
  }
  j["total_cells"] = s.total_cells;
  j["file_bytes"] = s.file_bytes;
  return j.dump(2);
}

}  // namespace steadymap
