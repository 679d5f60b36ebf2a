// libFuzzer target: loadWorld on arbitrary bytes (rfid_core/FuzzInputFile.h says what counts as a finding).
#include "rfid_core/FuzzInputFile.h"
#include "rfid_sim_reader/World.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rfid_core::fuzzLoader(".yaml", data, size, [](const std::string& path) {
    const rfid_sim_reader::World world = rfid_sim_reader::loadWorld(path);
    (void)world;
  });
  return 0;
}
