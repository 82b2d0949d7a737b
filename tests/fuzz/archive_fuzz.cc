// libFuzzer harness: ArchiveReader on mutated archives (format 1 and 2 seeds): open, read the
// metadata and index, load every submap (digests checked in format 2); then the object walk of
// `steadymap verify` (every object, attribute and dataset read).
#include "steadymap/formats/io/archive.h"
#include "steadymap/formats/io/archive_check.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = steadymap::fuzz::write_input(data, size, "map.h5");
  steadymap::fuzz::accept_input_error([&] {
    const steadymap::ArchiveReader reader(path);
    (void)reader.total_cells();
    for (const steadymap::SubmapInfo& info : reader.index()) {
      steadymap::fuzz::accept_input_error([&] { (void)reader.load_submap(info.key); });
    }
  });
  steadymap::fuzz::accept_input_error([&] { (void)steadymap::walk_archive(path); });
  return 0;
}
