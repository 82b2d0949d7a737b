#pragma once
// The root of an archive (format, version, /parameters, /frame, /sources, /provenance): written
// in format 2, read in formats 1 and 2 (private to formats/; formats/SCHEMA.md).
#include "steadymap/formats/io/detail/hdf5_util.h"
#include "steadymap/formats/io/archive.h"

namespace steadymap {

/// Writes everything but /submaps and /index in format 2.
void write_metadata(const h5::Where& w, hid_t file, const ArchiveMetadata& metadata);

/// Reads /parameters, /frame, /sources and /provenance of an archive whose `format` and
/// `format_version` were already checked (identify_archive); `major` selects the string layout.
ArchiveMetadata read_metadata(const h5::Where& w, hid_t file, int major);

/// The names of the root attributes that format 2 writes as true scalars (H5S_SCALAR).
bool is_scalar_parameter(const std::string& attribute_name);

}  // namespace steadymap
