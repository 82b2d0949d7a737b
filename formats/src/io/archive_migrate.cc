#include "steadymap/formats/io/archive_migrate.h"

#include "steadymap/formats/io/archive.h"

namespace steadymap {

MigrateResult migrate_archive(const std::string& in, const std::string& out) {
  const ArchiveReader reader(in);
  MigrateResult r;
  r.from_major = reader.version_major();
  r.from_minor = reader.version_minor();
  ArchiveMetadata metadata = reader.metadata();
  metadata.extra["migrated_from"] = std::string(kArchiveFormatName) + " " + std::to_string(r.from_major) + "." +
                                    std::to_string(r.from_minor) + ", written by " + metadata.writer_version;
  metadata.writer_version.clear();  // the writer fills in this program's version
  ArchiveWriter writer(out, metadata);
  for (const SubmapInfo& info : reader.index()) {
    writer.add_submap(reader.load_submap(info.key));
    ++r.submaps;
    r.cells += info.cell_count;
  }
  writer.commit();
  return r;
}

}  // namespace steadymap
