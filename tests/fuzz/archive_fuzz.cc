// libFuzzer harness: ArchiveReader on mutated archives: open, read the metadata and index, load every submap.
#include "steadymap/formats/archive.h"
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
  return 0;
}
