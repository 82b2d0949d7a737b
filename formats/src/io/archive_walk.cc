// walk_archive: every object, attribute and dataset of an archive read once, so that libhdf5
// verifies every checksum, plus the layout rules of format 2 (formats/SCHEMA.md).
#include <algorithm>
#include <vector>

#include "archive_metadata.h"
#include "archive_open.h"
#include "steadymap/formats/core/error.h"

namespace steadymap {
namespace {

using h5::Handle;

constexpr std::uint64_t kMaxReadBytes = 8ull << 30;  // as hdf5_util's read_dataset

struct Walker {
  hid_t file;
  bool format2;
  ArchiveWalk out;

  void issue(const std::string& where, const std::string& what) { out.issues.push_back({where, what}); }
  void visit(const std::string& path, H5O_type_t type);
  void check_attributes(const std::string& path, hid_t obj);
  void check_attribute(const std::string& where, const std::string& object, hid_t attr, const std::string& name);
  void check_dataset(const std::string& path, hid_t ds);
};

/// Reads `count` elements of `type` with `read`; false if libhdf5 fails (a checksum, say).
template <typename Read>
bool read_all(hid_t type, hssize_t count, Read read, std::string* why) {
  if (H5Tis_variable_str(type) > 0 || H5Tdetect_class(type, H5T_VLEN) > 0) {
    *why = "variable-length data";
    return true;  // reported by the caller in format 2; not read (it lives in the global heap)
  }
  const std::size_t size = H5Tget_size(type);
  if (count < 0 || size == 0 || static_cast<std::uint64_t>(count) > kMaxReadBytes / size) {
    *why = "claims " + std::to_string(count) + " elements of " + std::to_string(size) + " bytes, more than a reader accepts";
    return false;
  }
  std::vector<unsigned char> buffer(static_cast<std::size_t>(count) * size);
  Handle native(H5Tget_class(type) == H5T_STRING ? H5Tcopy(type) : H5Tget_native_type(type, H5T_DIR_ASCEND));
  if (count > 0 && read(native.get(), buffer.data()) < 0) {
    *why = "cannot read: checksum (Fletcher-32) or decompression failed, the file is corrupt";
    return false;
  }
  return true;
}

void Walker::check_attribute(const std::string& where, const std::string& object, hid_t attr, const std::string& name) {
  Handle type(H5Aget_type(attr)), space(H5Aget_space(attr));
  if (!type.valid() || !space.valid()) return issue(where, "cannot read the attribute's type or shape (corrupt)");
  std::string why;
  const bool ok = read_all(type.get(), H5Sget_simple_extent_npoints(space.get()),
                           [&](hid_t mem, void* buf) { return H5Aread(attr, mem, buf); }, &why);
  ++out.attributes_read;
  if (!ok) return issue(where, why);
  if (format2 && !why.empty()) issue(where, "format 2 stores no " + why + " (fixed-length strings only)");
  if (format2 && object == "/parameters" && is_scalar_parameter(name) && H5Sget_simple_extent_type(space.get()) != H5S_SCALAR) {
    issue(where, "format 2 stores this parameter as a true scalar (H5S_SCALAR)");
  }
}

herr_t attribute_callback(hid_t obj, const char* name, const H5A_info_t*, void* data) {
  auto* ctx = static_cast<std::pair<Walker*, const std::string*>*>(data);
  const std::string where = *ctx->second + " attribute '" + name + "'";
  Handle attr(H5Aopen(obj, name, H5P_DEFAULT));
  if (!attr.valid()) {
    ctx->first->issue(where, "cannot open (corrupt attribute message)");
  } else {
    ctx->first->check_attribute(where, *ctx->second, attr.get(), name);
  }
  return 0;
}

void Walker::check_attributes(const std::string& path, hid_t obj) {
  std::pair<Walker*, const std::string*> ctx{this, &path};
  hsize_t next = 0;
  if (H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_INC, &next, attribute_callback, &ctx) < 0) {
    issue(path, "cannot list the attributes (corrupt object header)");
  }
}

void Walker::check_dataset(const std::string& path, hid_t ds) {
  Handle type(H5Dget_type(ds)), space(H5Dget_space(ds)), dcpl(H5Dget_create_plist(ds));
  if (!type.valid() || !space.valid() || !dcpl.valid()) return issue(path, "cannot read the dataset's type, shape or layout (corrupt)");
  std::string why;
  const bool ok = read_all(type.get(), H5Sget_simple_extent_npoints(space.get()),
                           [&](hid_t mem, void* buf) { return H5Dread(ds, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf); }, &why);
  ++out.datasets_read;
  if (!ok) return issue(path, why);
  if (!format2) return;
  if (!why.empty()) issue(path, "format 2 stores no " + why + " (fixed-length strings only)");
  unsigned flags = 0;
  std::size_t n_values = 0;
  if (H5Pget_layout(dcpl.get()) != H5D_CHUNKED ||
      H5Pget_filter_by_id2(dcpl.get(), H5Z_FILTER_FLETCHER32, &flags, &n_values, nullptr, 0, nullptr, nullptr) < 0) {
    issue(path, "format 2 datasets are chunked with the Fletcher-32 checksum; this one is not");
  }
  for (const char* attr : {"units", "description"}) {
    if (H5Aexists(ds, attr) <= 0) issue(path, std::string("format 2 datasets carry a '") + attr + "' attribute; this one has none");
  }
}

void Walker::visit(const std::string& path, H5O_type_t type) {
  out.objects.push_back(path);
  Handle obj(H5Oopen(file, path.c_str(), H5P_DEFAULT));
  if (!obj.valid()) return issue(path, "cannot open (corrupt object header)");
  check_attributes(path, obj.get());
  if (type == H5O_TYPE_DATASET) check_dataset(path, obj.get());
  if (type == H5O_TYPE_NAMED_DATATYPE && format2) issue(path, "format 2 has no named datatypes");
}

herr_t visit_callback(hid_t, const char* name, const H5O_info_t* info, void* data) {
  const std::string n = name;
  static_cast<Walker*>(data)->visit(n == "." ? "/" : "/" + n, info->type);
  return 0;
}

}  // namespace

ArchiveWalk walk_archive(const std::string& path) {
  ArchiveIdentity id;
  const Handle file = open_archive_file(path, &id);
  if (id.kind != ArchiveKind::archive) throw InputError(id.message);
  Walker walker{file.get(), id.version_major >= 2, {}};
  if (H5Ovisit2(file.get(), H5_INDEX_NAME, H5_ITER_INC, visit_callback, &walker, H5O_INFO_BASIC) < 0) {
    walker.issue("/", "cannot visit every object: a group's links or an object header are corrupt");
  }
  std::sort(walker.out.objects.begin(), walker.out.objects.end());
  return walker.out;
}

}  // namespace steadymap
