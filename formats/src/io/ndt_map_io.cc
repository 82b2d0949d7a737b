#include <string>

#include "steadymap/formats/io/archive.h"

namespace steadymap {

NdtMap read_map(const std::string& path) {
  const ArchiveReader reader(path);
  NdtMap map;
  map.metadata = reader.metadata();
  for (const SubmapInfo& info : reader.index()) map.submaps.push_back(reader.load_submap(info.key));
  return map;
}

void write_map(const std::string& path, const NdtMap& map) { write_archive(path, map.metadata, map.submaps); }

}  // namespace steadymap
