// libFuzzer target: loadTrajectoryConfig (the offline twin's --config) on arbitrary bytes (see
// rfid_core/FuzzInputFile.h for what counts as a finding).
#include "rfid_core/FuzzInputFile.h"
#include "rfid_trajectory_pf/TrajectoryConfigFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rfid_core::fuzzLoader(".yaml", data, size, [](const std::string& path) {
    const auto config = rfid_trajectory_pf::loadTrajectoryConfig(path);
    (void)config;
  });
  return 0;
}
