// libFuzzer harness: read_semantickitti_bin (KITTI float32 N×4).
#include "steadymap/converters/semantickitti.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = steadymap::fuzz::write_input(data, size, "000000.bin");
  steadymap::fuzz::accept_input_error([&] { (void)steadymap::read_semantickitti_bin(path); });
  return 0;
}
