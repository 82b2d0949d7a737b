#include "archive_open.h"

#include "steadymap/formats/io/archive.h"
#include "steadymap/formats/core/error.h"

namespace steadymap {
namespace {

/// The HDF5 part: the root's `format` and `format_version` (the superblock is already valid).
void identify_root(const std::string& path, hid_t file, ArchiveIdentity* id) {
  const h5::Where w{path};
  const htri_t has_format = H5Aexists(file, "format");
  if (has_format < 0) {
    id->kind = ArchiveKind::damaged;
    id->message = located(path, "/", "cannot read the root group's attributes (corrupt object header)");
    return;
  }
  if (has_format == 0) {
    id->kind = ArchiveKind::not_an_archive;
    id->message = located(path, "/ attribute 'format'", "expected an attribute, found none (missing): not a steadymap map archive");
    return;
  }
  try {
    const std::string format = h5::read_attr_string(w, file, "/", "format");
    if (format != kArchiveFormatName) {
      id->kind = ArchiveKind::not_an_archive;
      id->message = located(path, "/ attribute 'format'", std::string("expected '") + kArchiveFormatName + "', found " + quote_input(format));
      return;
    }
    const auto version = h5::read_attr_ints(w, file, "/", "format_version", 2);
    id->version_major = static_cast<int>(version[0]);
    id->version_minor = static_cast<int>(version[1]);
  } catch (const InputError& e) {
    id->kind = ArchiveKind::damaged;
    id->message = e.what();
    return;
  }
  id->kind = ArchiveKind::archive;
}

void check_version(const std::string& path, ArchiveIdentity* id) {
  const std::string found = std::to_string(id->version_major) + "." + std::to_string(id->version_minor);
  if (id->version_major < kArchiveOldestReadableMajor || id->version_major > kArchiveVersionMajor) {
    id->kind = ArchiveKind::unknown_version;
    id->message = located(path, "/ attribute 'format_version'",
                          "expected major version " + std::to_string(kArchiveOldestReadableMajor) + " to " +
                              std::to_string(kArchiveVersionMajor) + ", found " + found +
                              " (this reader cannot read it; use a matching steadymap version)");
  } else if (id->version_major >= 2 && id->superblock_version < 2) {
    id->kind = ArchiveKind::damaged;
    id->message = located(path, "superblock", "format " + found + " archives have a checksummed superblock (version 2 or 3), found version " +
                                                  std::to_string(id->superblock_version));
  }
}

}  // namespace

h5::Handle open_archive_file(const std::string& path, ArchiveIdentity* id) {
  h5::silence_errors();
  *id = ArchiveIdentity{};
  const SuperblockCheck sb = check_superblock(path);
  id->superblock_version = sb.version;
  if (!sb.problem.empty()) {
    id->kind = !sb.readable ? ArchiveKind::missing : !sb.signature_found ? ArchiveKind::not_hdf5 : ArchiveKind::damaged;
    id->message = located(path, "", sb.problem);
    return {};
  }
  h5::Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!file.valid()) {
    id->kind = ArchiveKind::damaged;
    id->message = located(path, "", "cannot open as HDF5 (truncated or corrupt)");
    return {};
  }
  identify_root(path, file.get(), id);
  if (id->kind == ArchiveKind::archive) check_version(path, id);
  if (id->kind != ArchiveKind::archive) return {};
  return file;
}

ArchiveIdentity identify_archive(const std::string& path) {
  ArchiveIdentity id;
  (void)open_archive_file(path, &id);
  return id;
}

}  // namespace steadymap
