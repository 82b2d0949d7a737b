#include "steadymap/formats/archive.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <set>

#include "steadymap/formats/atomic_file.h"
#include "steadymap/formats/detail/hdf5_util.h"
#include "steadymap/formats/error.h"
#include "steadymap/formats/interrupt.h"
#include "steadymap/formats/version.h"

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

void write_metadata(const Where& w, hid_t file, const ArchiveMetadata& m) {
  h5::write_attr_string(w, file, "format", kArchiveFormatName);
  h5::write_attr_ints(w, file, "format_version", {kArchiveVersionMajor, kArchiveVersionMinor});
  h5::write_attr_string(w, file, "writer_version", m.writer_version.empty() ? writer_version_string() : m.writer_version);

  Handle params = h5::create_group(w, file, "parameters");
  h5::write_attr_doubles(w, params.get(), "voxel_size", {m.voxel_size});
  h5::write_attr_doubles(w, params.get(), "submap_size", vec3(m.tiling.size));
  h5::write_attr_doubles(w, params.get(), "submap_origin", vec3(m.tiling.origin));
  h5::write_attr_string(w, params.get(), "map_classes", m.map_classes.to_string());
  h5::write_attr_ints(w, params.get(), "gaussian_min_points", {m.gaussian.min_points});
  h5::write_attr_doubles(w, params.get(), "gaussian_min_eigen_ratio", {m.gaussian.min_eigen_ratio});
  for (const NumericParam& p : kOccupancyParams) h5::write_attr_doubles(w, params.get(), p.name, {m.occupancy.*p.field});

  Handle frame = h5::create_group(w, file, "frame");
  h5::write_attr_string(w, frame.get(), "definition", m.georeference.frame_definition);
  h5::write_attr_string(w, frame.get(), "utm_zone", m.georeference.utm_zone);
  h5::write_attr_doubles(w, frame.get(), "origin_northing_easting_down", vec3(m.georeference.origin_ned));
  h5::write_attr_doubles(w, frame.get(), "origin_roll_pitch_yaw", vec3(m.georeference.origin_rpy));

  Handle sources = h5::create_group(w, file, "sources");
  std::vector<std::string> names;
  std::vector<std::int64_t> first, last;
  for (const SourceTraversal& s : m.sources) {
    names.push_back(s.name);
    first.push_back(s.first_stamp_us);
    last.push_back(s.last_stamp_us);
  }
  h5::write_string_list(w, sources.get(), "name", names);
  h5::write_dataset(w, sources.get(), "first_stamp_us", H5T_NATIVE_INT64, H5T_STD_I64LE, first.data(), first.size(), 0);
  h5::write_dataset(w, sources.get(), "last_stamp_us", H5T_NATIVE_INT64, H5T_STD_I64LE, last.data(), last.size(), 0);

  Handle provenance = h5::create_group(w, file, "provenance");
  for (const auto& [key, value] : m.extra) h5::write_attr_string(w, provenance.get(), key, value);
}

ArchiveMetadata read_metadata(const Where& w, hid_t file, int* major, int* minor) {
  const std::string format = h5::read_attr_string(w, file, "/", "format");
  if (format != kArchiveFormatName) {
    throw InputError(located(w.file, "/ attribute 'format'", std::string("expected '") + kArchiveFormatName + "', found " + quote_input(format)));
  }
  const auto version = h5::read_attr_ints(w, file, "/", "format_version", 2);
  *major = static_cast<int>(version[0]);
  *minor = static_cast<int>(version[1]);
  if (*major != kArchiveVersionMajor) {
    throw InputError(located(w.file, "/ attribute 'format_version'",
                             "expected major version " + std::to_string(kArchiveVersionMajor) + ", found " +
                                 std::to_string(*major) + "." + std::to_string(*minor) +
                                 " (this reader cannot read it; use a matching steadymap version)"));
  }
  ArchiveMetadata m;
  m.writer_version = h5::read_attr_string(w, file, "/", "writer_version");

  Handle params = h5::open_group(w, file, "parameters");
  m.voxel_size = h5::read_attr_doubles(w, params.get(), "/parameters", "voxel_size", 1)[0];
  m.tiling.size = vec3(h5::read_attr_doubles(w, params.get(), "/parameters", "submap_size", 3));
  m.tiling.origin = vec3(h5::read_attr_doubles(w, params.get(), "/parameters", "submap_origin", 3));
  if (!(m.voxel_size > 0) || !(m.tiling.size.minCoeff() >= m.voxel_size)) {
    throw InputError(located(w.file, "/parameters", "expected voxel_size > 0 and submap_size >= voxel_size"));
  }
  m.map_classes = ClassSet::parse(h5::read_attr_string(w, params.get(), "/parameters", "map_classes"));
  m.gaussian.min_points = static_cast<std::uint32_t>(h5::read_attr_ints(w, params.get(), "/parameters", "gaussian_min_points", 1)[0]);
  m.gaussian.min_eigen_ratio = h5::read_attr_doubles(w, params.get(), "/parameters", "gaussian_min_eigen_ratio", 1)[0];
  for (const NumericParam& p : kOccupancyParams) {
    m.occupancy.*p.field = h5::read_attr_doubles(w, params.get(), "/parameters", p.name, 1)[0];
  }

  Handle frame = h5::open_group(w, file, "frame");
  m.georeference.frame_definition = h5::read_attr_string(w, frame.get(), "/frame", "definition");
  m.georeference.utm_zone = h5::read_attr_string(w, frame.get(), "/frame", "utm_zone");
  m.georeference.origin_ned = vec3(h5::read_attr_doubles(w, frame.get(), "/frame", "origin_northing_easting_down", 3));
  m.georeference.origin_rpy = vec3(h5::read_attr_doubles(w, frame.get(), "/frame", "origin_roll_pitch_yaw", 3));

  const auto names = h5::read_string_list(w, file, "sources/name");
  std::vector<std::int64_t> first, last;
  const auto n = static_cast<std::int64_t>(names.size());
  h5::read_dataset_typed(w, file, "sources/first_stamp_us", H5T_NATIVE_INT64, H5T_INTEGER, n, 0, &first);
  h5::read_dataset_typed(w, file, "sources/last_stamp_us", H5T_NATIVE_INT64, H5T_INTEGER, n, 0, &last);
  for (std::size_t i = 0; i < names.size(); ++i) m.sources.push_back({names[i], first[i], last[i]});

  if (h5::has_link(file, "provenance")) {
    Handle provenance = h5::open_group(w, file, "provenance");
    H5O_info_t info;
    H5Oget_info2(provenance.get(), &info, H5O_INFO_NUM_ATTRS);
    for (hsize_t i = 0; i < info.num_attrs; ++i) {
      char name[256] = {0};
      H5Aget_name_by_idx(provenance.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name, sizeof name, H5P_DEFAULT);
      m.extra[name] = h5::read_attr_string(w, provenance.get(), "/provenance", name);
    }
  }
  return m;
}

}  // namespace

std::string submap_group_name(const TileKey& key) {
  return std::to_string(key.x) + "_" + std::to_string(key.y) + "_" + std::to_string(key.z);
}

// ---------------------------------------------------------------------------------------------
struct ArchiveWriter::Impl {
  std::string path, tmp_path;
  ArchiveMetadata metadata;
  Handle file, submaps_group;
  std::vector<SubmapInfo> index;
  std::set<TileKey> written;
  bool committed = false;

  /// Closes and deletes the temporary file of an archive that will not be committed.
  void discard() {
    submaps_group.reset();
    file.reset();
    std::remove(tmp_path.c_str());
    forget_temporary(tmp_path);
  }
};

ArchiveWriter::ArchiveWriter(const std::string& path, const ArchiveMetadata& metadata) : impl_(new Impl) {
  h5::silence_errors();
  impl_->path = path;
  impl_->tmp_path = temporary_path_for(path);
  impl_->metadata = metadata;
  Handle fcpl(H5Pcreate(H5P_FILE_CREATE));
  H5Pset_link_creation_order(fcpl.get(), 0);
  errno = 0;
  impl_->file = Handle(H5Fcreate(impl_->tmp_path.c_str(), H5F_ACC_TRUNC, fcpl.get(), H5P_DEFAULT));
  if (!impl_->file.valid()) {
    const std::string why = system_reason("does the folder exist and is it writable?");
    std::remove(impl_->tmp_path.c_str());  // HDF5 may have created it before failing
    throw InputError(located(path, "", "cannot create the archive's temporary file " + impl_->tmp_path + " (" + why + ")"));
  }
  const Where w{path};
  try {
    write_metadata(w, impl_->file.get(), metadata);
    impl_->submaps_group = h5::create_group(w, impl_->file.get(), "submaps");
  } catch (...) {  // a throwing constructor runs no destructor: discard the temporary here
    impl_->discard();
    throw;
  }
}

ArchiveWriter::~ArchiveWriter() {
  if (impl_ && !impl_->committed) impl_->discard();
}

void ArchiveWriter::add_submap(Submap submap) {
  const Where w{impl_->path};
  const std::string name = submap_group_name(submap.key);
  if (submap.keys.size() != submap.cells.size()) {
    throw InputError(located(impl_->path, "submap " + name, "keys and cells differ in count"));
  }
  if (!impl_->written.insert(submap.key).second) {
    throw InputError(located(impl_->path, "submap " + name, "written twice"));
  }
  const Tiling& tiling = impl_->metadata.tiling;
  const double voxel = impl_->metadata.voxel_size;
  // Sort by key so that identical maps give identical files.
  std::vector<std::size_t> order(submap.keys.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return submap.keys[a] < submap.keys[b]; });

  const std::size_t n = order.size();
  std::vector<std::int32_t> keys(3 * n);
  std::vector<std::uint32_t> counts(n), class_points(3 * n);
  std::vector<float> mean(3 * n), scatter(6 * n), log_odds(n);
  for (std::size_t j = 0; j < n; ++j) {
    const CellKey& k = submap.keys[order[j]];
    const NdtCell& c = submap.cells[order[j]];
    if (tiling.tile_of_cell(k, voxel) != submap.key) {
      throw InputError(located(impl_->path, "submap " + name, "cell (" + submap_group_name(k) + ") lies outside the tile"));
    }
    if (j > 0 && submap.keys[order[j - 1]] == k) {
      throw InputError(located(impl_->path, "submap " + name, "cell (" + submap_group_name(k) + ") appears twice"));
    }
    keys[3 * j] = k.x, keys[3 * j + 1] = k.y, keys[3 * j + 2] = k.z;
    counts[j] = c.n;
    log_odds[j] = c.log_odds;
    for (int i = 0; i < 3; ++i) mean[3 * j + i] = c.mean[i], class_points[3 * j + i] = c.class_points[i];
    for (int i = 0; i < 6; ++i) scatter[6 * j + i] = c.scatter[i];
  }
  Handle g = h5::create_group(w, impl_->submaps_group.get(), name);
  h5::write_dataset(w, g.get(), "cell_key", H5T_NATIVE_INT32, H5T_STD_I32LE, keys.data(), n, 3);
  h5::write_dataset(w, g.get(), "n", H5T_NATIVE_UINT32, H5T_STD_U32LE, counts.data(), n, 0);
  h5::write_dataset(w, g.get(), "mean_offset", H5T_NATIVE_FLOAT, H5T_IEEE_F32LE, mean.data(), n, 3);
  h5::write_dataset(w, g.get(), "scatter", H5T_NATIVE_FLOAT, H5T_IEEE_F32LE, scatter.data(), n, 6);
  h5::write_dataset(w, g.get(), "log_odds", H5T_NATIVE_FLOAT, H5T_IEEE_F32LE, log_odds.data(), n, 0);
  h5::write_dataset(w, g.get(), "class_points", H5T_NATIVE_UINT32, H5T_STD_U32LE, class_points.data(), n, 3);
  impl_->index.push_back({submap.key, tiling.tile_min(submap.key), tiling.tile_max(submap.key), n});
}

void ArchiveWriter::commit() {
  const Where w{impl_->path};
  std::sort(impl_->index.begin(), impl_->index.end(), [](const SubmapInfo& a, const SubmapInfo& b) { return a.key < b.key; });
  const std::size_t m = impl_->index.size();
  std::vector<std::int32_t> keys;
  std::vector<double> lo, hi;
  std::vector<std::uint64_t> counts;
  for (const SubmapInfo& s : impl_->index) {
    keys.insert(keys.end(), {s.key.x, s.key.y, s.key.z});
    lo.insert(lo.end(), {s.bounds_min.x(), s.bounds_min.y(), s.bounds_min.z()});
    hi.insert(hi.end(), {s.bounds_max.x(), s.bounds_max.y(), s.bounds_max.z()});
    counts.push_back(s.cell_count);
  }
  {
    Handle index = h5::create_group(w, impl_->file.get(), "index");
    h5::write_dataset(w, index.get(), "tile_key", H5T_NATIVE_INT32, H5T_STD_I32LE, keys.data(), m, 3);
    h5::write_dataset(w, index.get(), "bounds_min", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, lo.data(), m, 3);
    h5::write_dataset(w, index.get(), "bounds_max", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, hi.data(), m, 3);
    h5::write_dataset(w, index.get(), "cell_count", H5T_NATIVE_UINT64, H5T_STD_U64LE, counts.data(), m, 0);
  }
  impl_->submaps_group.reset();
  errno = 0;
  if (H5Fflush(impl_->file.get(), H5F_SCOPE_GLOBAL) < 0) {
    const std::string why = system_reason("disk full or I/O error?");
    throw InputError(located(impl_->path, "", "cannot write the archive's temporary file " + impl_->tmp_path + " (" + why + ")"));
  }
  errno = 0;
  if (impl_->file.close() < 0) {
    throw InputError(located(impl_->path, "", "cannot close the archive's temporary file " + impl_->tmp_path + " (" +
                                                  system_reason("disk full or I/O error?") + ")"));
  }
  // The file is complete and closed: rename it into place.
  write_atomically(impl_->path, [&](const std::string& tmp) {
    if (std::rename(impl_->tmp_path.c_str(), tmp.c_str()) != 0) {
      throw InputError(located(impl_->path, "", "cannot stage the archive's temporary file " + impl_->tmp_path + ": " +
                                                    std::strerror(errno)));
    }
    forget_temporary(impl_->tmp_path);
    impl_->tmp_path = tmp;
  });
  impl_->committed = true;
}

void write_archive(const std::string& path, const ArchiveMetadata& metadata, std::vector<Submap> submaps) {
  // Key order, so that the same map gives the same bytes whatever order it was assembled in.
  std::sort(submaps.begin(), submaps.end(), [](const Submap& a, const Submap& b) { return a.key < b.key; });
  ArchiveWriter writer(path, metadata);
  for (Submap& s : submaps) writer.add_submap(std::move(s));
  writer.commit();
}

void skip_hdf5_exit_cleanup() { H5dont_atexit(); }

// ---------------------------------------------------------------------------------------------
struct ArchiveReader::Impl {
  std::string path;
  Handle file;
  ArchiveMetadata metadata;
  int major = 0, minor = 0;
  std::vector<SubmapInfo> index;
  std::map<TileKey, std::size_t> by_key;
};

ArchiveReader::ArchiveReader(const std::string& path) : impl_(new Impl) {
  h5::silence_errors();
  impl_->path = path;
  const Where w{path};
  if (FILE* f = std::fopen(path.c_str(), "rb")) {
    std::fclose(f);
  } else {
    throw InputError(located(path, "", "cannot open map archive (no such file or not readable)"));
  }
  if (H5Fis_hdf5(path.c_str()) <= 0) {
    throw InputError(located(path, "", "expected an HDF5 map archive, found a file HDF5 cannot open (truncated or not HDF5)"));
  }
  impl_->file = Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!impl_->file.valid()) throw InputError(located(path, "", "cannot open as HDF5 (truncated or corrupt)"));
  impl_->metadata = read_metadata(w, impl_->file.get(), &impl_->major, &impl_->minor);

  std::vector<std::int32_t> keys;
  std::vector<double> lo, hi;
  std::vector<std::uint64_t> counts;
  const auto m = static_cast<std::int64_t>(
      h5::read_dataset_typed(w, impl_->file.get(), "index/tile_key", H5T_NATIVE_INT32, H5T_INTEGER, -1, 3, &keys));
  h5::read_dataset_typed(w, impl_->file.get(), "index/bounds_min", H5T_NATIVE_DOUBLE, H5T_FLOAT, m, 3, &lo);
  h5::read_dataset_typed(w, impl_->file.get(), "index/bounds_max", H5T_NATIVE_DOUBLE, H5T_FLOAT, m, 3, &hi);
  h5::read_dataset_typed(w, impl_->file.get(), "index/cell_count", H5T_NATIVE_UINT64, H5T_INTEGER, m, 0, &counts);
  for (std::int64_t i = 0; i < m; ++i) {
    SubmapInfo s;
    s.key = {keys[3 * i], keys[3 * i + 1], keys[3 * i + 2]};
    s.bounds_min = {lo[3 * i], lo[3 * i + 1], lo[3 * i + 2]};
    s.bounds_max = {hi[3 * i], hi[3 * i + 1], hi[3 * i + 2]};
    s.cell_count = counts[i];
    // load_submap expects exactly cell_count rows per dataset (and shape checks refuse any
    // mismatch); a count beyond int64 would read as "any row count", so it is refused here.
    if (s.cell_count > static_cast<std::uint64_t>(INT64_MAX)) {
      throw InputError(located(path, "/index/cell_count row " + std::to_string(i),
                               "expected a cell count below 2^63, found " + std::to_string(s.cell_count)));
    }
    if (!impl_->by_key.emplace(s.key, impl_->index.size()).second) {
      throw InputError(located(path, "/index/tile_key row " + std::to_string(i), "tile listed twice"));
    }
    impl_->index.push_back(s);
  }
}

ArchiveReader::~ArchiveReader() = default;
ArchiveReader::ArchiveReader(ArchiveReader&&) noexcept = default;
ArchiveReader& ArchiveReader::operator=(ArchiveReader&&) noexcept = default;

const std::string& ArchiveReader::path() const { return impl_->path; }
const ArchiveMetadata& ArchiveReader::metadata() const { return impl_->metadata; }
int ArchiveReader::version_major() const { return impl_->major; }
int ArchiveReader::version_minor() const { return impl_->minor; }
const std::vector<SubmapInfo>& ArchiveReader::index() const { return impl_->index; }

const SubmapInfo* ArchiveReader::find(const TileKey& key) const {
  auto it = impl_->by_key.find(key);
  return it == impl_->by_key.end() ? nullptr : &impl_->index[it->second];
}

TileKey ArchiveReader::tile_at(const Eigen::Vector3d& p_world) const { return impl_->metadata.tiling.tile_of(p_world); }

std::uint64_t ArchiveReader::total_cells() const {
  std::uint64_t total = 0;
  for (const SubmapInfo& s : impl_->index) total += s.cell_count;
  return total;
}

Submap ArchiveReader::load_submap(const TileKey& key) const {
  const SubmapInfo* info = find(key);
  const std::string name = submap_group_name(key);
  if (!info) throw InputError(located(impl_->path, "/submaps/" + name, "no such submap in the index"));
  const Where w{impl_->path};
  const std::string base = "submaps/" + name + "/";
  const auto n = static_cast<std::int64_t>(info->cell_count);
  std::vector<std::int32_t> keys;
  std::vector<std::uint32_t> counts, class_points;
  std::vector<float> mean, scatter, log_odds;
  h5::read_dataset_typed(w, impl_->file.get(), base + "cell_key", H5T_NATIVE_INT32, H5T_INTEGER, n, 3, &keys);
  h5::read_dataset_typed(w, impl_->file.get(), base + "n", H5T_NATIVE_UINT32, H5T_INTEGER, n, 0, &counts);
  h5::read_dataset_typed(w, impl_->file.get(), base + "mean_offset", H5T_NATIVE_FLOAT, H5T_FLOAT, n, 3, &mean);
  h5::read_dataset_typed(w, impl_->file.get(), base + "scatter", H5T_NATIVE_FLOAT, H5T_FLOAT, n, 6, &scatter);
  h5::read_dataset_typed(w, impl_->file.get(), base + "log_odds", H5T_NATIVE_FLOAT, H5T_FLOAT, n, 0, &log_odds);
  h5::read_dataset_typed(w, impl_->file.get(), base + "class_points", H5T_NATIVE_UINT32, H5T_INTEGER, n, 3, &class_points);
  Submap s;
  s.key = key;
  s.keys.resize(n);
  s.cells.resize(n);
  for (std::int64_t j = 0; j < n; ++j) {
    s.keys[j] = {keys[3 * j], keys[3 * j + 1], keys[3 * j + 2]};
    NdtCell& c = s.cells[j];
    c.n = counts[j];
    c.log_odds = log_odds[j];
    for (int i = 0; i < 3; ++i) c.mean[i] = mean[3 * j + i], c.class_points[i] = class_points[3 * j + i];
    for (int i = 0; i < 6; ++i) c.scatter[i] = scatter[6 * j + i];
  }
  return s;
}

}  // namespace steadymap
