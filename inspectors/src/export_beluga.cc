// beluga's NDT HDF5 layout (see export.h): flat datasets, appended to one submap at a time.
#include <cerrno>
#include <cstdio>
#include <string>
#include <vector>

#include "steadymap/formats/util/atomic_file.h"
#include "steadymap/formats/io/detail/hdf5_util.h"
#include "steadymap/formats/core/error.h"
#include "steadymap/inspectors/export.h"

namespace steadymap {
namespace {

/// A chunked dataset of rows × `row_shape` elements that grows by append(); no filters, so any HDF5
/// reader (beluga's H5Cpp, h5py) reads it. Errors throw InputError naming `file` and the dataset.
class AppendableDataset {
 public:
  AppendableDataset(const std::string& file, hid_t parent, const std::string& name, hid_t file_type, hid_t mem_type,
                    std::vector<hsize_t> row_shape);
  /// Appends `rows` rows of row_elements() values each.
  void append(const void* data, hsize_t rows);

 private:
  std::string file_, name_;
  hid_t mem_type_;
  std::vector<hsize_t> row_shape_;
  h5::Handle dataset_;
  hsize_t rows_ = 0;
};

hid_t create_appendable(hid_t parent, const std::string& name, hid_t file_type, const std::vector<hsize_t>& row_shape) {
  std::vector<hsize_t> dims{0}, max_dims{H5S_UNLIMITED}, chunk{1024};
  for (hsize_t d : row_shape) dims.push_back(d), max_dims.push_back(d), chunk.push_back(d);
  const h5::Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), max_dims.data()));
  const h5::Handle props(H5Pcreate(H5P_DATASET_CREATE));
  H5Pset_chunk(props.get(), static_cast<int>(chunk.size()), chunk.data());
  return H5Dcreate2(parent, name.c_str(), file_type, space.get(), H5P_DEFAULT, props.get(), H5P_DEFAULT);
}

AppendableDataset::AppendableDataset(const std::string& file, hid_t parent, const std::string& name, hid_t file_type,
                                     hid_t mem_type, std::vector<hsize_t> row_shape)
    : file_(file),
      name_(name),
      mem_type_(mem_type),
      row_shape_(std::move(row_shape)),
      dataset_(create_appendable(parent, name, file_type, row_shape_)) {
  if (!dataset_.valid()) throw InputError(located(file_, "/" + name_, "cannot create dataset"));
}

void AppendableDataset::append(const void* data, hsize_t rows) {
  if (rows == 0) return;
  std::vector<hsize_t> dims{rows_ + rows}, start{rows_}, count{rows};
  for (hsize_t d : row_shape_) dims.push_back(d), start.push_back(0), count.push_back(d);
  if (H5Dset_extent(dataset_.get(), dims.data()) < 0) throw InputError(located(file_, "/" + name_, "cannot extend dataset"));
  const h5::Handle file_space(H5Dget_space(dataset_.get()));
  H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  const h5::Handle mem_space(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr));
  if (H5Dwrite(dataset_.get(), mem_type_, mem_space.get(), file_space.get(), H5P_DEFAULT, data) < 0) {
    throw InputError(located(file_, "/" + name_, "cannot write rows (disk full?)"));
  }
  rows_ += rows;
}

void write_scalar_double(const std::string& file, hid_t parent, const char* name, double value) {
  const h5::Handle space(H5Screate(H5S_SCALAR));
  const h5::Handle ds(H5Dcreate2(parent, name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  if (!ds.valid() || H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value) < 0) {
    throw InputError(located(file, std::string("/") + name, "cannot write"));
  }
}

void write_string_attr(const std::string& file, hid_t obj, const char* name, const std::string& value) {
  const h5::Handle type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), value.empty() ? 1 : value.size());
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  const h5::Handle space(H5Screate(H5S_SCALAR));
  const h5::Handle attr(H5Acreate2(obj, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT));
  const std::string padded = value.empty() ? std::string(1, '\0') : value;
  if (!attr.valid() || H5Awrite(attr.get(), type.get(), padded.data()) < 0) {
    throw InputError(located(file, std::string("attribute ") + name, "cannot write"));
  }
}

void write_provenance(const std::string& file, hid_t root, const std::string& map_path, const ArchiveMetadata& m, MapFrame frame) {
  const Georeference& g = m.georeference;
  char origin[256];
  std::snprintf(origin, sizeof origin, "N %.6f E %.6f D %.6f, roll pitch yaw %.9f %.9f %.9f rad", g.origin_ned.x(),
                g.origin_ned.y(), g.origin_ned.z(), g.origin_rpy.x(), g.origin_rpy.y(), g.origin_rpy.z());
  write_string_attr(file, root, "generator", "steadymap export --format beluga");
  write_string_attr(file, root, "source_map", map_path);
  write_string_attr(file, root, "map_classes", m.map_classes.to_string());
  write_string_attr(file, root, "frame", frame == MapFrame::kFlu ? "flu (x forward, y left, z up; REP-103) of: " + g.frame_definition
                                                               : g.frame_definition);
  write_string_attr(file, root, "utm_zone", g.utm_zone);
  write_string_attr(file, root, "origin", origin);
}

}  // namespace

ExportStats export_beluga(const std::string& map_path, const std::string& out_path, MapFrame frame) {
  const ArchiveReader reader(map_path);
  const ArchiveMetadata& m = reader.metadata();
  ExportStats stats;
  write_atomically(out_path, [&](const std::string& tmp) {
    h5::silence_errors();
    errno = 0;
    const h5::Handle file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
    if (!file.valid()) throw InputError(located(out_path, "", "cannot create HDF5 file: " + system_reason("HDF5 gave no reason")));
    write_scalar_double(out_path, file.get(), "resolution", m.voxel_size);
    AppendableDataset cells(out_path, file.get(), "cells", H5T_STD_I32LE, H5T_NATIVE_INT32, {3});
    AppendableDataset means(out_path, file.get(), "means", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {3});
    AppendableDataset covariances(out_path, file.get(), "covariances", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {3, 3});
    for (const SubmapInfo& info : reader.index()) {
      const Submap submap = to_frame(frame, reader.load_submap(info.key));
      std::vector<std::int32_t> k;
      std::vector<double> mu, cov;
      for (std::size_t i = 0; i < submap.cells.size(); ++i) {
        const NdtCell& c = submap.cells[i];
        Eigen::Vector3d mean_offset;
        Eigen::Matrix3d covariance;
        ++stats.cells_read;
        if (!(c.log_odds > 0) || !cell_gaussian(c, m.gaussian, &mean_offset, &covariance)) {
          ++stats.skipped;
          continue;
        }
        const CellKey& key = submap.keys[i];
        const Eigen::Vector3d mean_world = cell_center(key, m.voxel_size) + mean_offset;
        k.insert(k.end(), {key.x, key.y, key.z});
        mu.insert(mu.end(), {mean_world.x(), mean_world.y(), mean_world.z()});
        const Eigen::Matrix3d symmetric = 0.5 * (covariance + covariance.transpose());  // Exactly symmetric.
        for (int r = 0; r < 3; ++r)
          for (int col = 0; col < 3; ++col) cov.push_back(symmetric(r, col));
      }
      const hsize_t rows = k.size() / 3;
      cells.append(k.data(), rows);
      means.append(mu.data(), rows);
      covariances.append(cov.data(), rows);
      stats.written += rows;
      stats.occupied += rows;
    }
    write_provenance(out_path, file.get(), map_path, m, frame);
    errno = 0;
    if (H5Fflush(file.get(), H5F_SCOPE_GLOBAL) < 0) {
      throw InputError(located(out_path, "", "cannot write the HDF5 file: " + system_reason("disk full or I/O error?")));
    }
  });
  return stats;
}

}  // namespace steadymap
