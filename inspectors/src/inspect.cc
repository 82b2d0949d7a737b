#include "steadymap/inspectors/inspect.h"

#include <sys/stat.h>

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "steadymap/formats/io/detail/hdf5_util.h"
#include "steadymap/formats/core/error.h"

namespace steadymap {
namespace {

using ull = unsigned long long;

CellTotals scan_submap(const Submap& submap, const GaussianParams& gaussian) {
  CellTotals t;
  t.cells = submap.cells.size();
  for (const NdtCell& c : submap.cells) {
    Eigen::Vector3d mean;
    Eigen::Matrix3d cov;
    if (c.n > 0) ++t.cells_with_points;
    if (cell_gaussian(c, gaussian, &mean, &cov)) ++t.cells_with_gaussian;
    if (c.log_odds > 0) ++t.occupied_cells;
    ++t.occupancy_histogram[occupancy_bin(c.log_odds)];
    for (int k = 0; k < 3; ++k) t.class_points[k] += c.class_points[k];
  }
  return t;
}

std::string line(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string line(const char* format, ...) {
  char buf[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  return buf;
}

}  // namespace

int occupancy_bin(float log_odds) {
  const double p = 1.0 / (1.0 + std::exp(-static_cast<double>(log_odds)));
  const int b = static_cast<int>(std::floor(p * kOccupancyBins));
  return b < 0 ? 0 : (b >= kOccupancyBins ? kOccupancyBins - 1 : b);
}

void CellTotals::add(const CellTotals& o) {
  cells += o.cells;
  cells_with_points += o.cells_with_points;
  cells_with_gaussian += o.cells_with_gaussian;
  occupied_cells += o.occupied_cells;
  for (int b = 0; b < kOccupancyBins; ++b) occupancy_histogram[b] += o.occupancy_histogram[b];
  for (int k = 0; k < 3; ++k) class_points[k] += o.class_points[k];
  storage_bytes += o.storage_bytes;
}

std::vector<std::uint64_t> submap_storage_bytes(const std::string& path, const std::vector<SubmapInfo>& index) {
  h5::silence_errors();
  const h5::Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!file.valid()) throw InputError(located(path, "", "cannot open as HDF5 to measure dataset sizes"));
  std::vector<std::uint64_t> bytes;
  for (const SubmapInfo& info : index) {
    const std::string group = "/submaps/" + submap_group_name(info.key);
    std::uint64_t total = 0;
    for (const char* name : {"cell_key", "n", "mean_offset", "scatter", "log_odds", "class_points"}) {
      const std::string object = group + "/" + name;
      const h5::Handle dataset(H5Dopen2(file.get(), object.c_str(), H5P_DEFAULT));
      if (!dataset.valid()) throw InputError(located(path, object, "expected a dataset, found none"));
      total += H5Dget_storage_size(dataset.get());
    }
    bytes.push_back(total);
  }
  return bytes;
}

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
  const std::vector<std::uint64_t> storage = submap_storage_bytes(path, reader.index());
  for (std::size_t i = 0; i < reader.index().size(); ++i) {
    SubmapSummary sub;
    sub.info = reader.index()[i];
    if (scan_cells) sub.totals = scan_submap(reader.load_submap(sub.info.key), s.metadata.gaussian);
    sub.totals.cells = sub.info.cell_count;
    sub.totals.storage_bytes = storage[i];
    sub.cells_with_gaussian = sub.totals.cells_with_gaussian;
    sub.occupied_cells = sub.totals.occupied_cells;
    sub.class_points = sub.totals.class_points;
    s.totals.add(sub.totals);
    s.submaps.push_back(sub);
  }
  return s;
}

std::string summary_to_text(const ArchiveSummary& s) {
  const ArchiveMetadata& m = s.metadata;
  const Georeference& g = m.georeference;
  std::ostringstream out;
  out << s.path << "\n";
  out << "  format           " << kArchiveFormatName << " " << s.version_major << "." << s.version_minor
      << " (written by " << m.writer_version << ")\n";
  out << line("  voxel size       %.3f m\n  submap size      %.1f x %.1f x %.1f m (origin %.1f %.1f %.1f)\n", m.voxel_size,
              m.tiling.size.x(), m.tiling.size.y(), m.tiling.size.z(), m.tiling.origin.x(), m.tiling.origin.y(),
              m.tiling.origin.z());
  out << "  map classes      " << m.map_classes.to_string() << "\n";
  out << "  frame            " << g.frame_definition << "\n";
  out << line("  georeference     UTM %s, origin N %.3f E %.3f D %.3f, rpy %.5f %.5f %.5f\n",
              g.utm_zone.empty() ? "(none)" : g.utm_zone.c_str(), g.origin_ned.x(), g.origin_ned.y(), g.origin_ned.z(),
              g.origin_rpy.x(), g.origin_rpy.y(), g.origin_rpy.z());
  for (const SourceTraversal& t : m.sources) {
    out << "  source           " << t.name << " [" << t.first_stamp_us << ", " << t.last_stamp_us << "] us\n";
  }
  for (const auto& [k, v] : m.extra) out << "  " << k << std::string(k.size() < 17 ? 17 - k.size() : 1, ' ') << v << "\n";
  out << "  submaps          " << s.submaps.size() << "\n";
  for (const SubmapSummary& sub : s.submaps) {
    const SubmapInfo& i = sub.info;
    const CellTotals& t = sub.totals;
    out << line("    %-14s [%8.1f %8.1f %6.1f] - [%8.1f %8.1f %6.1f)  cells %10llu  %10llu B",
                submap_group_name(i.key).c_str(), i.bounds_min.x(), i.bounds_min.y(), i.bounds_min.z(), i.bounds_max.x(),
                i.bounds_max.y(), i.bounds_max.z(), static_cast<ull>(i.cell_count), static_cast<ull>(t.storage_bytes));
    if (s.cells_scanned) {
      out << line("  gaussian %9llu  occupied %9llu  points S/E/D %llu/%llu/%llu", static_cast<ull>(t.cells_with_gaussian),
                  static_cast<ull>(t.occupied_cells), static_cast<ull>(t.class_points[0]), static_cast<ull>(t.class_points[1]),
                  static_cast<ull>(t.class_points[2]));
    }
    out << "\n";
  }
  const CellTotals& t = s.totals;
  out << line("  total cells      %llu (%.1f B/cell on disk, file %llu B, cell datasets %llu B)\n",
              static_cast<ull>(s.total_cells), s.total_cells ? double(s.file_bytes) / double(s.total_cells) : 0.0,
              static_cast<ull>(s.file_bytes), static_cast<ull>(t.storage_bytes));
  if (s.cells_scanned) {
    out << line("  with points      %llu\n  with gaussian    %llu\n  occupied         %llu\n  points S/E/D     %llu / %llu / %llu\n",
                static_cast<ull>(t.cells_with_points), static_cast<ull>(t.cells_with_gaussian), static_cast<ull>(t.occupied_cells),
                static_cast<ull>(t.class_points[0]), static_cast<ull>(t.class_points[1]), static_cast<ull>(t.class_points[2]));
    out << "  occupancy p      ";
    for (int b = 0; b < kOccupancyBins; ++b) out << line("%s%.1f:%llu", b ? " " : "", b / 10.0, static_cast<ull>(t.occupancy_histogram[b]));
    out << "  (bin start: cells)\n";
  }
  return out.str();
}

namespace {

nlohmann::json totals_to_json(const CellTotals& t, bool scanned) {
  nlohmann::json e = {{"cells", t.cells}, {"storage_bytes", t.storage_bytes}};
  if (scanned) {
    e["cells_with_points"] = t.cells_with_points;
    e["cells_with_gaussian"] = t.cells_with_gaussian;
    e["occupied_cells"] = t.occupied_cells;
    e["occupancy_histogram"] = t.occupancy_histogram;
    e["class_points"] = t.class_points;
  }
  return e;
}

nlohmann::json vec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

std::string summary_to_json(const ArchiveSummary& s) {
  const ArchiveMetadata& m = s.metadata;
  const Georeference& g = m.georeference;
  nlohmann::json j;
  j["path"] = s.path;
  j["format"] = kArchiveFormatName;
  j["format_version"] = {s.version_major, s.version_minor};
  j["writer_version"] = m.writer_version;
  j["voxel_size"] = m.voxel_size;
  j["submap_size"] = vec3(m.tiling.size);
  j["submap_origin"] = vec3(m.tiling.origin);
  j["map_classes"] = m.map_classes.to_string();
  j["frame"] = {{"definition", g.frame_definition},
                {"utm_zone", g.utm_zone},
                {"origin_northing_easting_down", vec3(g.origin_ned)},
                {"origin_roll_pitch_yaw", vec3(g.origin_rpy)}};
  j["sources"] = nlohmann::json::array();
  for (const SourceTraversal& t : m.sources) j["sources"].push_back({{"name", t.name}, {"first_stamp_us", t.first_stamp_us}, {"last_stamp_us", t.last_stamp_us}});
  j["provenance"] = m.extra;
  j["cells_scanned"] = s.cells_scanned;
  j["occupancy_histogram_bins"] = "probability tenths: bin b holds b/10 <= p < (b+1)/10";
  j["submaps"] = nlohmann::json::array();
  for (const SubmapSummary& sub : s.submaps) {
    nlohmann::json e = totals_to_json(sub.totals, s.cells_scanned);
    e["key"] = {sub.info.key.x, sub.info.key.y, sub.info.key.z};
    e["bounds_min"] = vec3(sub.info.bounds_min);
    e["bounds_max"] = vec3(sub.info.bounds_max);
    j["submaps"].push_back(e);
  }
  j["total"] = totals_to_json(s.totals, s.cells_scanned);
  j["total_cells"] = s.total_cells;
  j["file_bytes"] = s.file_bytes;
  return j.dump(2);
}

}  // namespace steadymap
