#include "archive_metadata.h"

#include "hdf5_format2.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/formats/core/version.h"

namespace steadymap {
namespace {

using h5::Handle;
using h5::Where;

// One table drives both writing and reading of the numeric creation parameters.
struct NumericParam {
  const char* name;
  double OccupancyParams::*field;
};
constexpr NumericParam kOccupancyParams[] = {
    {"occupancy_hit_log_odds", &OccupancyParams::hit_log_odds},
    {"occupancy_miss_log_odds_empty", &OccupancyParams::miss_log_odds_empty},
    {"occupancy_max_ray_length", &OccupancyParams::max_ray_length},
    {"occupancy_clamp", &OccupancyParams::clamp},
    {"occupancy_free_lik_min", &OccupancyParams::free_lik_min},
    {"occupancy_free_lik_scale", &OccupancyParams::free_lik_scale},
    {"occupancy_sensor_noise", &OccupancyParams::sensor_noise},
    {"occupancy_range_noise_divisor", &OccupancyParams::range_noise_divisor},
    {"occupancy_stop_before_hit_cells", &OccupancyParams::stop_before_hit_cells},
};

std::vector<double> vec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d vec3(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

void write_parameters(const Where& w, hid_t file, const ArchiveMetadata& m) {
  Handle params = h5::create_group2(w, file, "parameters");
  h5::write_attr_scalar(w, params.get(), "voxel_size", m.voxel_size);
  h5::write_attr_doubles(w, params.get(), "submap_size", vec3(m.tiling.size));
  h5::write_attr_doubles(w, params.get(), "submap_origin", vec3(m.tiling.origin));
  h5::write_attr_string(w, params.get(), "map_classes", m.map_classes.to_string());
  h5::write_attr_scalar(w, params.get(), "gaussian_min_points", std::int64_t{m.gaussian.min_points});
  h5::write_attr_scalar(w, params.get(), "gaussian_min_eigen_ratio", m.gaussian.min_eigen_ratio);
  for (const NumericParam& p : kOccupancyParams) h5::write_attr_scalar(w, params.get(), p.name, m.occupancy.*p.field);
}

void write_sources(const Where& w, hid_t file, const std::vector<SourceTraversal>& sources) {
  Handle group = h5::create_group2(w, file, "sources");
  std::vector<std::string> names;
  std::vector<std::int64_t> first, last;
  std::vector<std::uint64_t> digests;
  for (const SourceTraversal& s : sources) {
    names.push_back(s.name);
    first.push_back(s.first_stamp_us);
    last.push_back(s.last_stamp_us);
    digests.push_back(s.content_digest);
  }
  h5::write_fixed_string_list(w, group.get(), "name", names, {"text", "traversals that went into the map"});
  h5::write_dataset2(w, group.get(), "first_stamp_us", H5T_NATIVE_INT64, H5T_STD_I64LE, first.data(), first.size(), 0,
                     {"us", "first scan stamp used per traversal, UNIX time (UTC)"});
  h5::write_dataset2(w, group.get(), "last_stamp_us", H5T_NATIVE_INT64, H5T_STD_I64LE, last.data(), last.size(), 0,
                     {"us", "last scan stamp used per traversal, UNIX time (UTC)"});
  h5::write_dataset2(w, group.get(), "content_digest", H5T_NATIVE_UINT64, H5T_STD_U64LE, digests.data(), digests.size(), 0,
                     {"1", "FNV-1a 64 of the traversal's scan stamps and of its first, middle and last scans' points; 0: unknown"});
}

std::vector<SourceTraversal> read_sources(const Where& w, hid_t file, int major) {
  const auto names = major >= 2 ? h5::read_fixed_string_list(w, file, "sources/name") : h5::read_string_list(w, file, "sources/name");
  std::vector<std::int64_t> first, last;
  const auto n = static_cast<std::int64_t>(names.size());
  h5::read_dataset_typed(w, file, "sources/first_stamp_us", H5T_NATIVE_INT64, H5T_INTEGER, n, 0, &first);
  h5::read_dataset_typed(w, file, "sources/last_stamp_us", H5T_NATIVE_INT64, H5T_INTEGER, n, 0, &last);
  std::vector<std::uint64_t> digests(names.size(), 0);  // absent before format 2.1: unknown
  if (h5::has_link(file, "sources/content_digest")) {
    h5::read_dataset_typed(w, file, "sources/content_digest", H5T_NATIVE_UINT64, H5T_INTEGER, n, 0, &digests);
  }
  std::vector<SourceTraversal> sources;
  for (std::size_t i = 0; i < names.size(); ++i) sources.push_back({names[i], first[i], last[i], digests[i]});
  return sources;
}

void read_parameters(const Where& w, hid_t file, ArchiveMetadata* m) {
  Handle params = h5::open_group(w, file, "parameters");
  const hid_t p = params.get();
  m->voxel_size = h5::read_attr_doubles(w, p, "/parameters", "voxel_size", 1)[0];
  m->tiling.size = vec3(h5::read_attr_doubles(w, p, "/parameters", "submap_size", 3));
  m->tiling.origin = vec3(h5::read_attr_doubles(w, p, "/parameters", "submap_origin", 3));
  if (!(m->voxel_size > 0) || !(m->tiling.size.minCoeff() >= m->voxel_size)) {
    throw InputError(located(w.file, "/parameters", "expected voxel_size > 0 and submap_size >= voxel_size"));
  }
  m->map_classes = ClassSet::parse(h5::read_attr_string(w, p, "/parameters", "map_classes"));
  m->gaussian.min_points = static_cast<std::uint32_t>(h5::read_attr_ints(w, p, "/parameters", "gaussian_min_points", 1)[0]);
  m->gaussian.min_eigen_ratio = h5::read_attr_doubles(w, p, "/parameters", "gaussian_min_eigen_ratio", 1)[0];
  for (const NumericParam& q : kOccupancyParams) m->occupancy.*q.field = h5::read_attr_doubles(w, p, "/parameters", q.name, 1)[0];
}

void read_frame(const Where& w, hid_t file, Georeference* g) {
  Handle frame = h5::open_group(w, file, "frame");
  g->frame_definition = h5::read_attr_string(w, frame.get(), "/frame", "definition");
  g->utm_zone = h5::read_attr_string(w, frame.get(), "/frame", "utm_zone");
  g->origin_ned = vec3(h5::read_attr_doubles(w, frame.get(), "/frame", "origin_northing_easting_down", 3));
  g->origin_rpy = vec3(h5::read_attr_doubles(w, frame.get(), "/frame", "origin_roll_pitch_yaw", 3));
}

void read_provenance(const Where& w, hid_t file, std::map<std::string, std::string>* extra) {
  if (!h5::has_link(file, "provenance")) return;
  Handle provenance = h5::open_group(w, file, "provenance");
  H5O_info_t info;
  if (H5Oget_info2(provenance.get(), &info, H5O_INFO_NUM_ATTRS) < 0) {
    throw InputError(located(w.file, "/provenance", "cannot read the group's object header (corrupt)"));
  }
  for (hsize_t i = 0; i < info.num_attrs; ++i) {
    char name[256] = {0};
    H5Aget_name_by_idx(provenance.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name, sizeof name, H5P_DEFAULT);
    (*extra)[name] = h5::read_attr_string(w, provenance.get(), "/provenance", name);
  }
}

}  // namespace

bool is_scalar_parameter(const std::string& name) {
  if (name == "voxel_size" || name == "gaussian_min_points" || name == "gaussian_min_eigen_ratio") return true;
  for (const NumericParam& p : kOccupancyParams) {
    if (name == p.name) return true;
  }
  return false;
}

void write_metadata(const Where& w, hid_t file, const ArchiveMetadata& m) {
  h5::write_attr_string(w, file, "format", kArchiveFormatName);
  h5::write_attr_ints(w, file, "format_version", {kArchiveVersionMajor, kArchiveVersionMinor});
  h5::write_attr_string(w, file, "writer_version", m.writer_version.empty() ? writer_version_string() : m.writer_version);
  write_parameters(w, file, m);

  Handle frame = h5::create_group2(w, file, "frame");
  h5::write_attr_string(w, frame.get(), "definition", m.georeference.frame_definition);
  h5::write_attr_string(w, frame.get(), "utm_zone", m.georeference.utm_zone);
  h5::write_attr_doubles(w, frame.get(), "origin_northing_easting_down", vec3(m.georeference.origin_ned));
  h5::write_attr_doubles(w, frame.get(), "origin_roll_pitch_yaw", vec3(m.georeference.origin_rpy));

  write_sources(w, file, m.sources);
  if (m.extra.size() > h5::kMaxCompact) {
    throw InputError(located(w.file, "/provenance", "format 2 holds at most " + std::to_string(h5::kMaxCompact) + " entries"));
  }
  Handle provenance = h5::create_group2(w, file, "provenance");
  for (const auto& [key, value] : m.extra) h5::write_attr_string(w, provenance.get(), key, value);
}

ArchiveMetadata read_metadata(const Where& w, hid_t file, int major) {
  ArchiveMetadata m;
  m.writer_version = h5::read_attr_string(w, file, "/", "writer_version");
  read_parameters(w, file, &m);
  read_frame(w, file, &m.georeference);
  m.sources = read_sources(w, file, major);
  read_provenance(w, file, &m.extra);
  return m;
}

}  // namespace steadymap
