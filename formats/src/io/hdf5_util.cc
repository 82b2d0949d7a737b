#include "steadymap/formats/io/detail/hdf5_util.h"

#include <algorithm>
#include <cerrno>

#include "steadymap/formats/core/error.h"

namespace steadymap::h5 {
namespace {

[[noreturn]] void fail(const Where& w, const std::string& object, const std::string& what) {
  throw InputError(located(w.file, object, what));
}

std::string class_name(H5T_class_t c) {
  switch (c) {
    case H5T_INTEGER: return "integer";
    case H5T_FLOAT: return "float";
    case H5T_STRING: return "string";
    case H5T_COMPOUND: return "compound";
    default: return "class " + std::to_string(static_cast<int>(c));
  }
}

std::string shape_string(const std::vector<hsize_t>& dims) {
  std::string s = "(";
  for (std::size_t i = 0; i < dims.size(); ++i) s += (i ? ", " : "") + std::to_string(dims[i]);
  return s + ")";
}

// Keeps the memory of one chunk of rows around 64 KiB.
hsize_t chunk_rows(std::uint64_t rows, std::uint64_t cols, std::size_t element_size) {
  const std::uint64_t row_bytes = std::max<std::uint64_t>(1, cols) * element_size;
  return static_cast<hsize_t>(std::clamp<std::uint64_t>(65536 / row_bytes, 1, std::max<std::uint64_t>(rows, 1)));
}

}  // namespace

void Handle::reset() { (void)close(); }

herr_t Handle::close() {
  if (id_ < 0) return 0;
  herr_t status = 0;
  switch (H5Iget_type(id_)) {
    case H5I_FILE: status = H5Fclose(id_); break;
    case H5I_GROUP: status = H5Gclose(id_); break;
    case H5I_DATASET: status = H5Dclose(id_); break;
    case H5I_DATASPACE: status = H5Sclose(id_); break;
    case H5I_DATATYPE: status = H5Tclose(id_); break;
    case H5I_ATTR: status = H5Aclose(id_); break;
    case H5I_GENPROP_LST: status = H5Pclose(id_); break;
    default: break;
  }
  id_ = H5I_INVALID_HID;
  return status;
}

void silence_errors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

static void write_attr(const Where& w, hid_t obj, const std::string& name, hid_t file_type, hid_t mem_type,
                       const void* data, hsize_t count) {
  Handle space(count == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &count, nullptr));
  Handle attr(H5Acreate2(obj, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT));
  if (!attr.valid() || H5Awrite(attr.get(), mem_type, data) < 0) fail(w, "attribute " + name, "cannot write");
}

void write_attr_string(const Where& w, hid_t obj, const std::string& name, const std::string& value) {
  Handle type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), std::max<std::size_t>(1, value.size()));
  H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  std::string padded = value.empty() ? std::string(1, '\0') : value;
  write_attr(w, obj, name, type.get(), type.get(), padded.data(), 0);
}

void write_attr_doubles(const Where& w, hid_t obj, const std::string& name, const std::vector<double>& values) {
  write_attr(w, obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values.data(), values.size());
}

void write_attr_ints(const Where& w, hid_t obj, const std::string& name, const std::vector<std::int64_t>& values) {
  write_attr(w, obj, name, H5T_STD_I64LE, H5T_NATIVE_INT64, values.data(), values.size());
}

void write_dataset(const Where& w, hid_t parent, const std::string& name, hid_t mem_type, hid_t file_type,
                   const void* data, std::uint64_t rows, std::uint64_t cols) {
  const int rank = cols == 0 ? 1 : 2;
  const hsize_t dims[2] = {rows, cols};
  Handle space(H5Screate_simple(rank, dims, nullptr));
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE));
  H5Pset_obj_track_times(dcpl.get(), false);  // byte-identical output for identical input
  if (rows > 0) {
    const hsize_t chunk[2] = {chunk_rows(rows, cols, H5Tget_size(file_type)), cols};
    H5Pset_chunk(dcpl.get(), rank, chunk);
    H5Pset_fletcher32(dcpl.get());
    H5Pset_shuffle(dcpl.get());
    H5Pset_deflate(dcpl.get(), 6);
  }
  Handle ds(H5Dcreate2(parent, name.c_str(), file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT));
  if (!ds.valid()) fail(w, name, "cannot create dataset");
  errno = 0;
  // H5Dclose writes the chunks still in the cache: its failure loses data as surely as H5Dwrite's.
  if ((rows > 0 && H5Dwrite(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) || ds.close() < 0) {
    fail(w, name, "cannot write dataset (" + system_reason("disk full or I/O error?") + ")");
  }
}

bool has_link(hid_t parent, const std::string& name) { return H5Lexists(parent, name.c_str(), H5P_DEFAULT) > 0; }
bool has_attr(hid_t obj, const std::string& name) { return H5Aexists(obj, name.c_str()) > 0; }

Handle open_group(const Where& w, hid_t parent, const std::string& name) {
  if (!has_link(parent, name)) fail(w, name, "expected a group, found nothing (missing object)");
  Handle g(H5Gopen2(parent, name.c_str(), H5P_DEFAULT));
  if (!g.valid()) fail(w, name, "expected a group, found another kind of object");
  return g;
}

static Handle open_attr(const Where& w, hid_t obj, const std::string& obj_name, const std::string& name,
                        H5T_class_t expected_class) {
  const std::string where = obj_name + " attribute '" + name + "'";
  if (!has_attr(obj, name)) fail(w, where, "expected an attribute, found none (missing)");
  Handle attr(H5Aopen(obj, name.c_str(), H5P_DEFAULT));
  Handle type(H5Aget_type(attr.get()));
  const H5T_class_t found = H5Tget_class(type.get());
  if (found != expected_class) fail(w, where, "expected " + class_name(expected_class) + ", found " + class_name(found));
  return attr;
}

std::string read_attr_string(const Where& w, hid_t obj, const std::string& obj_name, const std::string& name) {
  Handle attr = open_attr(w, obj, obj_name, name, H5T_STRING);
  Handle type(H5Aget_type(attr.get()));
  if (H5Tis_variable_str(type.get()) > 0) {
    char* value = nullptr;
    Handle mem(H5Tcopy(H5T_C_S1));
    H5Tset_size(mem.get(), H5T_VARIABLE);
    H5Tset_cset(mem.get(), H5T_CSET_UTF8);
    if (H5Aread(attr.get(), mem.get(), &value) < 0) fail(w, obj_name + " attribute '" + name + "'", "unreadable");
    std::string out = value ? value : "";
    H5free_memory(value);
    return out;
  }
  const std::size_t size = H5Tget_size(type.get());
  std::string out(size, '\0');
  if (H5Aread(attr.get(), type.get(), out.data()) < 0) fail(w, obj_name + " attribute '" + name + "'", "unreadable");
  out.resize(std::strlen(out.c_str()));
  return out;
}

template <typename T>
static std::vector<T> read_attr_numbers(const Where& w, hid_t obj, const std::string& obj_name, const std::string& name,
                                        std::size_t expected_count, H5T_class_t cls, hid_t mem_type) {
  Handle attr = open_attr(w, obj, obj_name, name, cls);
  Handle space(H5Aget_space(attr.get()));
  const hssize_t count = H5Sget_simple_extent_npoints(space.get());
  if (count < 0 || static_cast<std::size_t>(count) != expected_count) {
    fail(w, obj_name + " attribute '" + name + "'",
         "expected " + std::to_string(expected_count) + " values, found " + std::to_string(count));
  }
  std::vector<T> out(expected_count);
  if (H5Aread(attr.get(), mem_type, out.data()) < 0) fail(w, obj_name + " attribute '" + name + "'", "unreadable");
  return out;
}

std::vector<double> read_attr_doubles(const Where& w, hid_t obj, const std::string& obj_name, const std::string& name,
                                      std::size_t expected_count) {
  return read_attr_numbers<double>(w, obj, obj_name, name, expected_count, H5T_FLOAT, H5T_NATIVE_DOUBLE);
}

std::vector<std::int64_t> read_attr_ints(const Where& w, hid_t obj, const std::string& obj_name,
                                         const std::string& name, std::size_t expected_count) {
  return read_attr_numbers<std::int64_t>(w, obj, obj_name, name, expected_count, H5T_INTEGER, H5T_NATIVE_INT64);
}

std::uint64_t read_dataset(const Where& w, hid_t parent, const std::string& path, hid_t mem_type, H5T_class_t type_class,
                           std::int64_t expected_rows, std::uint64_t expected_cols, std::vector<unsigned char>* bytes,
                           std::size_t element_size) {
  if (!has_link(parent, path)) fail(w, path, "expected a dataset, found nothing (missing dataset)");
  Handle ds(H5Dopen2(parent, path.c_str(), H5P_DEFAULT));
  if (!ds.valid()) fail(w, path, "expected a dataset, found another kind of object");
  Handle type(H5Dget_type(ds.get()));
  const H5T_class_t found_class = H5Tget_class(type.get());
  if (found_class != type_class) fail(w, path, "expected " + class_name(type_class) + " data, found " + class_name(found_class));
  Handle space(H5Dget_space(ds.get()));
  const int rank = H5Sget_simple_extent_ndims(space.get());
  std::vector<hsize_t> dims(std::max(rank, 0));
  if (rank > 0) H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  const int expected_rank = expected_cols == 0 ? 1 : 2;
  const std::string expected_shape =
      "(" + (expected_rows < 0 ? std::string("N") : std::to_string(expected_rows)) +
      (expected_cols ? ", " + std::to_string(expected_cols) : std::string()) + ")";
  if (rank != expected_rank || (expected_cols && dims[1] != expected_cols) ||
      (expected_rows >= 0 && dims[0] != static_cast<hsize_t>(expected_rows))) {
    fail(w, path, "expected shape " + expected_shape + ", found " + shape_string(dims));
  }
  const std::uint64_t rows = dims[0];
  const std::uint64_t elements = rows * std::max<std::uint64_t>(1, expected_cols);
  // Refuse absurd sizes before allocating (a corrupt header may claim 2^40 cells).
  constexpr std::uint64_t kMaxBytes = 8ull << 30;
  if (elements > kMaxBytes / element_size) fail(w, path, "dataset claims " + std::to_string(rows) + " rows, more than this reader accepts");
  bytes->resize(elements * element_size);
  if (elements > 0 && H5Dread(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes->data()) < 0) {
    fail(w, path, "cannot read dataset: checksum (Fletcher-32) or decompression failed, the file is corrupt");
  }
  return rows;
}

std::vector<std::string> read_string_list(const Where& w, hid_t parent, const std::string& path) {
  if (!has_link(parent, path)) fail(w, path, "expected a dataset of strings, found nothing (missing dataset)");
  Handle ds(H5Dopen2(parent, path.c_str(), H5P_DEFAULT));
  Handle type(H5Dget_type(ds.get()));
  if (!ds.valid() || H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) <= 0) {
    fail(w, path, "expected a 1-D dataset of variable-length strings");
  }
  Handle space(H5Dget_space(ds.get()));
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  constexpr hssize_t kMaxStrings = 1 << 20;  // names of traversals and the like: a few per archive
  if (n < 0 || n > kMaxStrings) {
    fail(w, path, "expected at most " + std::to_string(kMaxStrings) + " strings, found a dataset claiming " + std::to_string(n));
  }
  std::vector<char*> ptrs(static_cast<std::size_t>(n), nullptr);
  Handle mem(H5Tcopy(H5T_C_S1));
  H5Tset_size(mem.get(), H5T_VARIABLE);
  H5Tset_cset(mem.get(), H5T_CSET_UTF8);
  if (n > 0 && H5Dread(ds.get(), mem.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()) < 0) fail(w, path, "unreadable");
  std::vector<std::string> out;
  for (char* p : ptrs) {
    out.emplace_back(p ? p : "");
    H5free_memory(p);
  }
  return out;
}

}  // namespace steadymap::h5
