#pragma once
// HDF5 helpers that archive format 2 adds to hdf5_util.h (private to formats/): the file's
// library-version bounds (every metadata structure checksummed), objects without time stamps in
// compact storage, true scalars, fixed-length strings, and datasets that are always chunked with
// Fletcher-32 and carry `units` and `description` attributes.
#include <string>
#include <vector>

#include "steadymap/formats/io/detail/hdf5_util.h"

namespace steadymap::h5 {

/// File access list for writing: library-version bounds [1.10, 1.10], so the superblock (v3), the
/// object headers (v2), the chunk indexes (single chunk, fixed / extensible array) and the B-trees
/// and heaps of groups all carry checksums.
Handle format2_file_access();
/// File creation list: link creation order untracked, no time stamps (byte-identical files),
/// attributes and links kept in the (checksummed) object header up to kMaxCompact of them. Beyond
/// that HDF5 would move them to "dense" storage (a fractal heap and a v2 B-tree), whose corruption
/// crashes libhdf5 1.10.8 (measured with h5py: 78 of 156 flipped heap bytes gave SIGSEGV or
/// SIGABRT), so the writer refuses more (kMaxCompact is HDF5's largest compact limit).
Handle format2_file_creation();
inline constexpr unsigned kMaxCompact = 65535;

/// A group with the creation properties of format2_file_creation.
Handle create_group2(const Where& w, hid_t parent, const std::string& name);

/// Scalar (H5S_SCALAR) attributes.
void write_attr_scalar(const Where& w, hid_t obj, const std::string& name, double value);
void write_attr_scalar(const Where& w, hid_t obj, const std::string& name, std::int64_t value);

/// What a dataset's `units` and `description` attributes say.
struct DatasetText {
  const char* units;        ///< e.g. "m", "m^2", "1" (a count or an index), "us" (UNIX microseconds).
  const char* description;  ///< One sentence.
};

/// write_dataset (chunked, shuffled, deflated, Fletcher-32) also for zero rows (then the row
/// dimension is extensible so that a chunk shape exists), plus `units` and `description`.
void write_dataset2(const Where& w, hid_t parent, const std::string& name, hid_t mem_type, hid_t file_type,
                    const void* data, std::uint64_t rows, std::uint64_t cols, const DatasetText& text);

/// A 1-D dataset of fixed-length UTF-8 strings (null-padded to the longest, at least 1 byte).
void write_fixed_string_list(const Where& w, hid_t parent, const std::string& name,
                             const std::vector<std::string>& values, const DatasetText& text);
/// Reads write_fixed_string_list's dataset; refuses variable-length strings (they live in the
/// global heap, which format 2 does not use).
std::vector<std::string> read_fixed_string_list(const Where& w, hid_t parent, const std::string& path);

}  // namespace steadymap::h5
