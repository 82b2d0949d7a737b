#pragma once
// Private to inspectors/: a closing wrapper for HDF5 ids (formats/ keeps its helpers private) and
// the extendible datasets the beluga export appends to, submap by submap.
#include <hdf5.h>

#include <string>
#include <vector>

namespace steadymap::h5io {

/// Owns an HDF5 id and closes it with the matching H5*close on destruction.
class Id {
 public:
  Id(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Id() {
    if (id_ >= 0) close_(id_);
  }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

/// A chunked dataset of rows × `row_shape` elements that grows by append(); no filters, so any HDF5
/// reader (beluga's H5Cpp, h5py) reads it. Errors throw InputError naming `file` and the dataset.
class AppendableDataset {
 public:
  AppendableDataset(const std::string& file, hid_t parent, const std::string& name, hid_t file_type, hid_t mem_type,
                    std::vector<hsize_t> row_shape);
  /// Appends data.size() / row_elements() rows.
  void append(const void* data, hsize_t rows);
  hsize_t rows() const { return rows_; }
  hsize_t row_elements() const;

 private:
  std::string file_, name_;
  hid_t mem_type_;
  std::vector<hsize_t> row_shape_;
  Id dataset_;
  hsize_t rows_ = 0;
};

}  // namespace steadymap::h5io
