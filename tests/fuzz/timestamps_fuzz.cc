// libFuzzer harness: read_timestamps, then a Traversal over the same file (every listed scan is missing).
#include "steadymap/converters/timestamps.h"
#include "steadymap/converters/traversal.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = steadymap::fuzz::write_input(data, size, "traversal/velodyne_left.timestamps");
  steadymap::fuzz::accept_input_error([&] { (void)steadymap::read_timestamps(path); });
  steadymap::fuzz::accept_input_error([&] { steadymap::Traversal t(steadymap::fuzz::scratch_dir() + "/traversal"); });
  return 0;
}
