#pragma once
// Internal: what a build writes at the archive's root, and the fingerprint that ties a checkpoint
// to the inputs and options of its build.
#include <string>

#include "steadymap/formats/io/archive.h"
#include "steadymap/partition/label_table.h"
#include "steadymap/pipeline/build_plan.h"

namespace steadymap::build {

/// Inputs and options that decide the map (not the thread count): a resume must match it.
std::string fingerprint(const BuildOptions& options);
/// Parameters, georeference, sources and provenance of the archive.
ArchiveMetadata make_metadata(const BuildOptions& options, const Plan& plan, const NdtOmConfig& map_config,
                              const LabelTable& table);

}  // namespace steadymap::build
