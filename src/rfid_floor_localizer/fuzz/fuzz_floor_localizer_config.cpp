// libFuzzer target: loadFloorLocalizerConfig on arbitrary bytes (see rfid_core/FuzzInputFile.h for
// what counts as a finding).
#include "rfid_floor_localizer/FloorLocalizerConfig.h"
#include "rfid_core/FuzzInputFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rfid_core::fuzzLoader(".yaml", data, size, [](const std::string& path) {
    const rfid_floor_localizer::FloorLocalizerConfig config = rfid_floor_localizer::loadFloorLocalizerConfig(path);
    (void)config;
  });
  return 0;
}
