// libFuzzer harness: read_radar_odometry_csv + chain_radar_odometry (gt/radar_odometry.csv).
#include "steadymap/converters/radar_odometry.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = steadymap::fuzz::write_input(data, size, "radar_odometry.csv");
  steadymap::fuzz::accept_input_error([&] { (void)steadymap::chain_radar_odometry(steadymap::read_radar_odometry_csv(path)); });
  return 0;
}
