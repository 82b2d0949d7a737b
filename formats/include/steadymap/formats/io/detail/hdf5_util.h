#pragma once
// Internal, not part of steadymap's API: thin RAII and validation helpers over the HDF5 C API, the
// one HDF5 layer of the project (the archive in formats/, inspect and the beluga export in
// inspectors/). Installed with the formats headers but included only by steadymap's own sources;
// it needs the HDF5 C headers (<hdf5.h>), which the public headers never include.
#include <hdf5.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace steadymap::h5 {

/// Owns an hid_t and closes it with the right H5*close.
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id) : id_(id) {}
  ~Handle() { reset(); }
  Handle(Handle&& o) noexcept : id_(o.id_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) { reset(); id_ = o.id_; o.id_ = H5I_INVALID_HID; }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void reset();
  /// Closes now and returns HDF5's status (negative: the close failed, e.g. a write of cached data).
  herr_t close();

 private:
  hid_t id_ = H5I_INVALID_HID;
};

/// Turns off HDF5's automatic error printing (we report errors ourselves).
void silence_errors();

/// Context for messages: the file path.
struct Where {
  std::string file;
};

void write_attr_string(const Where& w, hid_t obj, const std::string& name, const std::string& value);
void write_attr_doubles(const Where& w, hid_t obj, const std::string& name, const std::vector<double>& values);
void write_attr_ints(const Where& w, hid_t obj, const std::string& name, const std::vector<std::int64_t>& values);
/// A rows × cols dataset (cols = 0 for 1-D), chunked, shuffled, deflated and Fletcher-32 checked.
void write_dataset(const Where& w, hid_t parent, const std::string& name, hid_t mem_type, hid_t file_type,
                   const void* data, std::uint64_t rows, std::uint64_t cols);

// Reading (throw InputError naming file, object, expected and found).
Handle open_group(const Where& w, hid_t parent, const std::string& name);
bool has_link(hid_t parent, const std::string& name);
bool has_attr(hid_t obj, const std::string& name);
std::string read_attr_string(const Where& w, hid_t obj, const std::string& obj_name, const std::string& name);
std::vector<double> read_attr_doubles(const Where& w, hid_t obj, const std::string& obj_name, const std::string& name,
                                      std::size_t expected_count);
std::vector<std::int64_t> read_attr_ints(const Where& w, hid_t obj, const std::string& obj_name,
                                         const std::string& name, std::size_t expected_count);
/// Reads a dataset after checking its class (integer/float), rank and shape. `expected_cols` = 0
/// for 1-D; `expected_rows` < 0 accepts any row count. Returns the row count.
std::uint64_t read_dataset(const Where& w, hid_t parent, const std::string& path, hid_t mem_type, H5T_class_t type_class,
                           std::int64_t expected_rows, std::uint64_t expected_cols, std::vector<unsigned char>* bytes,
                           std::size_t element_size);
std::vector<std::string> read_string_list(const Where& w, hid_t parent, const std::string& path);

/// Reads into a typed vector.
template <typename T>
std::uint64_t read_dataset_typed(const Where& w, hid_t parent, const std::string& path, hid_t mem_type,
                                 H5T_class_t type_class, std::int64_t expected_rows, std::uint64_t expected_cols,
                                 std::vector<T>* out) {
  std::vector<unsigned char> bytes;
  const std::uint64_t rows =
      read_dataset(w, parent, path, mem_type, type_class, expected_rows, expected_cols, &bytes, sizeof(T));
  out->resize(bytes.size() / sizeof(T));
  if (!bytes.empty()) std::memcpy(out->data(), bytes.data(), bytes.size());
  return rows;
}

}  // namespace steadymap::h5
