#include "hdf5_format2.h"

#include <algorithm>

#include "steadymap/formats/core/error.h"

namespace steadymap::h5 {
namespace {

[[noreturn]] void fail(const Where& w, const std::string& object, const std::string& what) {
  throw InputError(located(w.file, object, what));
}

/// Object creation properties shared by the file's root and every group.
void set_group_properties(hid_t plist) {
  const bool ok = H5Pset_obj_track_times(plist, false) >= 0 && H5Pset_attr_phase_change(plist, kMaxCompact, kMaxCompact) >= 0 &&
                  H5Pset_link_phase_change(plist, kMaxCompact, kMaxCompact) >= 0;
  if (!ok) throw InputError("HDF5 refused the creation properties of archive format 2 (compact storage, no time stamps)");
}

Handle fixed_string_type(std::size_t size) {
  Handle type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), std::max<std::size_t>(1, size));
  H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  return type;
}

void write_text_attributes(const Where& w, hid_t parent, const std::string& name, const DatasetText& text) {
  Handle ds(H5Dopen2(parent, name.c_str(), H5P_DEFAULT));
  if (!ds.valid()) fail(w, name, "cannot reopen dataset to describe it");
  write_attr_string(w, ds.get(), "units", text.units);
  write_attr_string(w, ds.get(), "description", text.description);
}

/// An empty (0-row) dataset, chunked so that it has Fletcher-32 like every other.
void write_empty_dataset(const Where& w, hid_t parent, const std::string& name, hid_t file_type, std::uint64_t cols) {
  const int rank = cols == 0 ? 1 : 2;
  const hsize_t dims[2] = {0, cols}, maxdims[2] = {H5S_UNLIMITED, cols}, chunk[2] = {1, std::max<hsize_t>(cols, 1)};
  Handle space(H5Screate_simple(rank, dims, maxdims));
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE));
  H5Pset_obj_track_times(dcpl.get(), false);
  H5Pset_chunk(dcpl.get(), rank, chunk);
  H5Pset_fletcher32(dcpl.get());
  Handle ds(H5Dcreate2(parent, name.c_str(), file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT));
  if (!ds.valid() || ds.close() < 0) fail(w, name, "cannot create dataset (" + system_reason("disk full or I/O error?") + ")");
}

}  // namespace

Handle format2_file_access() {
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS));
  H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V110, H5F_LIBVER_V110);
  return fapl;
}

Handle format2_file_creation() {
  Handle fcpl(H5Pcreate(H5P_FILE_CREATE));
  H5Pset_link_creation_order(fcpl.get(), 0);
  set_group_properties(fcpl.get());
  return fcpl;
}

Handle create_group2(const Where& w, hid_t parent, const std::string& name) {
  Handle gcpl(H5Pcreate(H5P_GROUP_CREATE));
  set_group_properties(gcpl.get());
  Handle g(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT));
  if (!g.valid()) fail(w, name, "cannot create group");
  return g;
}

template <typename T>
static void write_scalar(const Where& w, hid_t obj, const std::string& name, hid_t file_type, hid_t mem_type, T value) {
  Handle space(H5Screate(H5S_SCALAR));
  Handle attr(H5Acreate2(obj, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT));
  if (!attr.valid() || H5Awrite(attr.get(), mem_type, &value) < 0) fail(w, "attribute " + name, "cannot write");
}

void write_attr_scalar(const Where& w, hid_t obj, const std::string& name, double value) {
  write_scalar(w, obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, value);
}

void write_attr_scalar(const Where& w, hid_t obj, const std::string& name, std::int64_t value) {
  write_scalar(w, obj, name, H5T_STD_I64LE, H5T_NATIVE_INT64, value);
}

void write_dataset2(const Where& w, hid_t parent, const std::string& name, hid_t mem_type, hid_t file_type,
                    const void* data, std::uint64_t rows, std::uint64_t cols, const DatasetText& text) {
  if (rows > 0) {
    write_dataset(w, parent, name, mem_type, file_type, data, rows, cols);
  } else {
    write_empty_dataset(w, parent, name, file_type, cols);
  }
  write_text_attributes(w, parent, name, text);
}

void write_fixed_string_list(const Where& w, hid_t parent, const std::string& name,
                             const std::vector<std::string>& values, const DatasetText& text) {
  std::size_t width = 1;
  for (const std::string& v : values) width = std::max(width, v.size());
  std::vector<char> packed(values.size() * width, '\0');
  for (std::size_t i = 0; i < values.size(); ++i) std::copy(values[i].begin(), values[i].end(), packed.begin() + i * width);
  Handle type = fixed_string_type(width);
  write_dataset2(w, parent, name, type.get(), type.get(), packed.data(), values.size(), 0, text);
}

std::vector<std::string> read_fixed_string_list(const Where& w, hid_t parent, const std::string& path) {
  if (!has_link(parent, path)) fail(w, path, "expected a dataset of strings, found nothing (missing dataset)");
  Handle ds(H5Dopen2(parent, path.c_str(), H5P_DEFAULT));
  Handle type(ds.valid() ? H5Dget_type(ds.get()) : H5I_INVALID_HID);
  if (!type.valid() || H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) != 0) {
    fail(w, path, "expected a 1-D dataset of fixed-length strings (format 2 has no variable-length strings)");
  }
  const std::size_t width = H5Tget_size(type.get());
  constexpr std::size_t kMaxWidth = 1 << 16;  // traversal names: tens of bytes
  if (width == 0 || width > kMaxWidth) fail(w, path, "expected strings of 1 to 65536 bytes, found " + std::to_string(width));
  std::vector<unsigned char> bytes;
  const std::uint64_t n = read_dataset(w, parent, path, type.get(), H5T_STRING, -1, 0, &bytes, width);
  std::vector<std::string> out;
  for (std::uint64_t i = 0; i < n; ++i) {
    const char* s = reinterpret_cast<const char*>(bytes.data() + i * width);
    out.emplace_back(s, std::find(s, s + width, '\0'));
  }
  return out;
}

}  // namespace steadymap::h5
