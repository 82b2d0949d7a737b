// libFuzzer harness: read_extrinsics (one SDK extrinsics file).
#include "steadymap/converters/extrinsics.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = steadymap::fuzz::write_input(data, size, "velodyne_left.txt");
  steadymap::fuzz::accept_input_error([&] { (void)steadymap::read_extrinsics(path); });
  return 0;
}
