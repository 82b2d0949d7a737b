// libFuzzer harness: read_velodyne_png (raw .png layout → scan) on arbitrary bytes.
#include "steadymap/converters/velodyne.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = steadymap::fuzz::write_input(data, size, "velodyne_left/1547120000000000.png");
  steadymap::fuzz::accept_input_error([&] { (void)steadymap::read_velodyne_png(path); });
  return 0;
}
