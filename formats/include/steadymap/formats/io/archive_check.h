#pragma once
// Checks of an archive that run before, or beside, reading its map: the HDF5 superblock
// validated without libhdf5, what a file is (archive, other HDF5, damaged, not HDF5), and a walk
// over every object that makes libhdf5 verify every checksum. `steadymap verify` builds on these;
// ArchiveReader runs check_superblock and identify_archive at open.
#include <cstdint>
#include <string>
#include <vector>

namespace steadymap {

/// What the superblock of a file says. Never throws; `problem` is empty when it is valid.
struct SuperblockCheck {
  bool readable = false;          ///< The file exists and could be read.
  bool signature_found = false;   ///< An HDF5 signature at offset 0, 512, 1024, 2048, ...
  std::string problem;            ///< Empty: the superblock is valid (see check_superblock).
  int version = -1;               ///< Superblock version (0, 1: format 1 files; 2, 3: checksummed).
  std::uint64_t offset = 0;       ///< Where the signature is [B].
  std::uint64_t eof_address = 0;  ///< End-of-file address the superblock records (absolute) [B].
  std::uint64_t file_size = 0;    ///< The file's real size [B].
};

/// Reads the superblock of `path` with plain file I/O, before libhdf5 parses anything: signature,
/// version, field versions and sizes (8-byte offsets and lengths, as steadymap writes), the
/// Jenkins lookup3 checksum of versions 2 and 3 (the one HDF5 uses), the base address, and the
/// end-of-file address and the root object address against the real file size.
SuperblockCheck check_superblock(const std::string& path);

/// Jenkins' lookup3 hashlittle(), as HDF5 checksums its metadata (H5_checksum_lookup3).
std::uint32_t lookup3_checksum(const void* data, std::size_t size, std::uint32_t initval = 0);

/// What a file is, as far as opening it as an archive tells (ArchiveReader's first steps).
enum class ArchiveKind {
  archive,          ///< A steadymap archive of a known major version with a valid superblock.
  missing,          ///< No such file, or not readable.
  not_hdf5,         ///< No HDF5 signature: not an HDF5 file (or empty).
  damaged,          ///< An HDF5 signature, but the superblock, the file or its root is corrupt.
  not_an_archive,   ///< A readable HDF5 file without format = "steadymap-ndtom".
  unknown_version,  ///< A steadymap archive of a major version this reader does not know.
};

struct ArchiveIdentity {
  ArchiveKind kind = ArchiveKind::missing;
  std::string message;        ///< Empty for kind archive; else the InputError text (file: where: what).
  int superblock_version = -1;
  int version_major = 0, version_minor = 0;
};

/// Opens `path` as ArchiveReader does (superblock, HDF5 open, root attributes `format` and
/// `format_version`, the superblock version format 2 requires) and says what it found. Never throws.
ArchiveIdentity identify_archive(const std::string& path);

/// One problem the object walk found.
struct ArchiveIssue {
  std::string where;  ///< HDF5 object (and attribute), e.g. "/submaps/0_0_0/scatter".
  std::string what;
};

struct ArchiveWalk {
  std::vector<std::string> objects;   ///< Every object reached from the root, e.g. "/submaps/0_0_0" (sorted).
  std::vector<ArchiveIssue> issues;   ///< Empty: every object, attribute and dataset read cleanly.
  std::uint64_t datasets_read = 0;    ///< Datasets read in full (so their Fletcher-32 checksums verified).
  std::uint64_t attributes_read = 0;
};

/// Opens an archive and visits every object reachable from the root: opens every attribute and
/// reads its value, reads every dataset in full. libhdf5 verifies each metadata checksum it loads
/// (format 2) and each chunk's Fletcher-32, so a walk without issues has seen every checksum pass.
/// For format 2 it also checks the layout rules of formats/SCHEMA.md: every dataset chunked with
/// Fletcher-32 and carrying `units` and `description`, strings fixed-length, no variable-length
/// data. Throws InputError only when the file cannot be opened at all (see identify_archive).
ArchiveWalk walk_archive(const std::string& path);

}  // namespace steadymap
