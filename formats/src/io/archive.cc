#include "steadymap/formats/io/archive.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <set>

#include "archive_metadata.h"
#include "archive_open.h"
#include "cell_arrays.h"
#include "hdf5_format2.h"
#include "steadymap/formats/util/atomic_file.h"
#include "steadymap/formats/io/detail/hdf5_util.h"
#include "steadymap/formats/io/digest.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/formats/util/interrupt.h"

namespace steadymap {
namespace {

using h5::Handle;
using h5::Where;

/// The six cell datasets of a submap group, in digest order, with what their attributes say.
constexpr h5::DatasetText kCellKeyText{"1", "cell keys (i, j, k): the voxel [i v, (i+1) v) x [j v, (j+1) v) x [k v, (k+1) v) in the world frame, v = /parameters@voxel_size; sorted"};
constexpr h5::DatasetText kCountText{"1", "points fused into the cell"};
constexpr h5::DatasetText kMeanText{"m", "mean of the cell's points minus the cell centre (key + 0.5) v, world axes"};
constexpr h5::DatasetText kScatterText{"m^2", "sum over the cell's points of (p - mean)(p - mean)^T, upper triangle xx xy xz yy yz zz"};
constexpr h5::DatasetText kLogOddsText{"1", "occupancy log-odds; > 0 is occupied"};
constexpr h5::DatasetText kClassText{"1", "points per dynamic class that hit the cell: S, E, D"};

void write_cell_arrays(const Where& w, hid_t g, const CellArrays& a) {
  const std::size_t n = a.rows();
  h5::write_dataset2(w, g, "cell_key", H5T_NATIVE_INT32, H5T_STD_I32LE, a.cell_key.data(), n, 3, kCellKeyText);
  h5::write_dataset2(w, g, "n", H5T_NATIVE_UINT32, H5T_STD_U32LE, a.n.data(), n, 0, kCountText);
  h5::write_dataset2(w, g, "mean_offset", H5T_NATIVE_FLOAT, H5T_IEEE_F32LE, a.mean_offset.data(), n, 3, kMeanText);
  h5::write_dataset2(w, g, "scatter", H5T_NATIVE_FLOAT, H5T_IEEE_F32LE, a.scatter.data(), n, 6, kScatterText);
  h5::write_dataset2(w, g, "log_odds", H5T_NATIVE_FLOAT, H5T_IEEE_F32LE, a.log_odds.data(), n, 0, kLogOddsText);
  h5::write_dataset2(w, g, "class_points", H5T_NATIVE_UINT32, H5T_STD_U32LE, a.class_points.data(), n, 3, kClassText);
}

CellArrays read_cell_arrays(const Where& w, hid_t file, const std::string& base, std::int64_t n) {
  CellArrays a;
  h5::read_dataset_typed(w, file, base + "cell_key", H5T_NATIVE_INT32, H5T_INTEGER, n, 3, &a.cell_key);
  h5::read_dataset_typed(w, file, base + "n", H5T_NATIVE_UINT32, H5T_INTEGER, n, 0, &a.n);
  h5::read_dataset_typed(w, file, base + "mean_offset", H5T_NATIVE_FLOAT, H5T_FLOAT, n, 3, &a.mean_offset);
  h5::read_dataset_typed(w, file, base + "scatter", H5T_NATIVE_FLOAT, H5T_FLOAT, n, 6, &a.scatter);
  h5::read_dataset_typed(w, file, base + "log_odds", H5T_NATIVE_FLOAT, H5T_FLOAT, n, 0, &a.log_odds);
  h5::read_dataset_typed(w, file, base + "class_points", H5T_NATIVE_UINT32, H5T_INTEGER, n, 3, &a.class_points);
  return a;
}

void write_index(const Where& w, hid_t file, const std::vector<SubmapInfo>& index) {
  const std::size_t m = index.size();
  std::vector<std::int32_t> keys;
  std::vector<double> lo, hi;
  std::vector<std::uint64_t> counts, digests;
  for (const SubmapInfo& s : index) {
    keys.insert(keys.end(), {s.key.x, s.key.y, s.key.z});
    lo.insert(lo.end(), {s.bounds_min.x(), s.bounds_min.y(), s.bounds_min.z()});
    hi.insert(hi.end(), {s.bounds_max.x(), s.bounds_max.y(), s.bounds_max.z()});
    counts.push_back(s.cell_count);
    digests.push_back(s.digest.value_or(0));
  }
  Handle g = h5::create_group2(w, file, "index");
  h5::write_dataset2(w, g.get(), "tile_key", H5T_NATIVE_INT32, H5T_STD_I32LE, keys.data(), m, 3, {"1", "the submaps (a, b, c), sorted"});
  h5::write_dataset2(w, g.get(), "bounds_min", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, lo.data(), m, 3, {"m", "tile bounds [min, max) in the world frame: min"});
  h5::write_dataset2(w, g.get(), "bounds_max", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, hi.data(), m, 3, {"m", "tile bounds [min, max) in the world frame: max"});
  h5::write_dataset2(w, g.get(), "cell_count", H5T_NATIVE_UINT64, H5T_STD_U64LE, counts.data(), m, 0, {"1", "cells in each submap"});
  h5::write_dataset2(w, g.get(), "digest", H5T_NATIVE_UINT64, H5T_STD_U64LE, digests.data(), m, 0,
                     {"1", "FNV-1a 64 over the little-endian bytes of the submap's cell datasets in the order cell_key, n, mean_offset, scatter, log_odds, class_points"});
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
  const Handle fcpl = h5::format2_file_creation();
  const Handle fapl = h5::format2_file_access();
  errno = 0;
  impl_->file = Handle(H5Fcreate(impl_->tmp_path.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()));
  if (!impl_->file.valid()) {
    const std::string why = system_reason("does the folder exist and is it writable?");
    std::remove(impl_->tmp_path.c_str());  // HDF5 may have created it before failing
    throw InputError(located(path, "", "cannot create the archive's temporary file " + impl_->tmp_path + " (" + why + ")"));
  }
  const Where w{path};
  try {
    write_metadata(w, impl_->file.get(), metadata);
    impl_->submaps_group = h5::create_group2(w, impl_->file.get(), "submaps");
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
  if (impl_->written.size() > h5::kMaxCompact) {  // /submaps would move to unchecked dense storage
    throw InputError(located(impl_->path, "submap " + name, "format 2 holds at most " + std::to_string(h5::kMaxCompact) + " submaps"));
  }
  const Tiling& tiling = impl_->metadata.tiling;
  const double voxel = impl_->metadata.voxel_size;
  // Sort by key so that identical maps give identical files.
  const std::vector<std::size_t> order = key_order(submap);
  for (std::size_t j = 0; j < order.size(); ++j) {
    const CellKey& k = submap.keys[order[j]];
    if (tiling.tile_of_cell(k, voxel) != submap.key) {
      throw InputError(located(impl_->path, "submap " + name, "cell (" + submap_group_name(k) + ") lies outside the tile"));
    }
    if (j > 0 && submap.keys[order[j - 1]] == k) {
      throw InputError(located(impl_->path, "submap " + name, "cell (" + submap_group_name(k) + ") appears twice"));
    }
  }
  const CellArrays arrays = to_cell_arrays(submap, order);
  Handle g = h5::create_group2(w, impl_->submaps_group.get(), name);
  write_cell_arrays(w, g.get(), arrays);
  impl_->index.push_back(
      {submap.key, tiling.tile_min(submap.key), tiling.tile_max(submap.key), arrays.rows(), cell_arrays_digest(arrays)});
}

void ArchiveWriter::commit() {
  const Where w{impl_->path};
  std::sort(impl_->index.begin(), impl_->index.end(), [](const SubmapInfo& a, const SubmapInfo& b) { return a.key < b.key; });
  write_index(w, impl_->file.get(), impl_->index);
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
  void read_index(const Where& w, hid_t file, bool with_digest);
};

ArchiveReader::ArchiveReader(const std::string& path) : impl_(new Impl) {
  impl_->path = path;
  const Where w{path};
  ArchiveIdentity id;
  impl_->file = open_archive_file(path, &id);
  if (id.kind != ArchiveKind::archive) throw InputError(id.message);
  impl_->major = id.version_major;
  impl_->minor = id.version_minor;
  impl_->metadata = read_metadata(w, impl_->file.get(), impl_->major);
  impl_->read_index(w, impl_->file.get(), impl_->major >= 2);
}

void ArchiveReader::Impl::read_index(const Where& w, hid_t f, bool with_digest) {
  std::vector<std::int32_t> keys;
  std::vector<double> lo, hi;
  std::vector<std::uint64_t> counts, digests;
  const auto m = static_cast<std::int64_t>(h5::read_dataset_typed(w, f, "index/tile_key", H5T_NATIVE_INT32, H5T_INTEGER, -1, 3, &keys));
  h5::read_dataset_typed(w, f, "index/bounds_min", H5T_NATIVE_DOUBLE, H5T_FLOAT, m, 3, &lo);
  h5::read_dataset_typed(w, f, "index/bounds_max", H5T_NATIVE_DOUBLE, H5T_FLOAT, m, 3, &hi);
  h5::read_dataset_typed(w, f, "index/cell_count", H5T_NATIVE_UINT64, H5T_INTEGER, m, 0, &counts);
  if (with_digest) h5::read_dataset_typed(w, f, "index/digest", H5T_NATIVE_UINT64, H5T_INTEGER, m, 0, &digests);
  for (std::int64_t i = 0; i < m; ++i) {
    SubmapInfo s;
    s.key = {keys[3 * i], keys[3 * i + 1], keys[3 * i + 2]};
    s.bounds_min = {lo[3 * i], lo[3 * i + 1], lo[3 * i + 2]};
    s.bounds_max = {hi[3 * i], hi[3 * i + 1], hi[3 * i + 2]};
    s.cell_count = counts[i];
    if (with_digest) s.digest = digests[i];
    // load_submap expects exactly cell_count rows per dataset (and shape checks refuse any
    // mismatch); a count beyond int64 would read as "any row count", so it is refused here.
    if (s.cell_count > static_cast<std::uint64_t>(INT64_MAX)) {
      throw InputError(located(path, "/index/cell_count row " + std::to_string(i),
                               "expected a cell count below 2^63, found " + std::to_string(s.cell_count)));
    }
    if (!by_key.emplace(s.key, index.size()).second) {
      throw InputError(located(path, "/index/tile_key row " + std::to_string(i), "tile listed twice"));
    }
    index.push_back(s);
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
  const CellArrays arrays = read_cell_arrays(w, impl_->file.get(), base, n);
  if (info->digest) {
    const std::uint64_t found = cell_arrays_digest(arrays);
    if (found != *info->digest) {
      throw InputError(located(impl_->path, "/submaps/" + name,
                               "expected the digest " + digest_hex(*info->digest) + " that /index/digest holds for it, found " +
                                   digest_hex(found) + " (the submap's cells were changed or corrupted)"));
    }
  }
  return from_cell_arrays(key, arrays);
}

}  // namespace steadymap
