// libFuzzer target: loadWorld on arbitrary bytes (SimFuzzInput.h says what counts as a finding).
#include "SimFuzzInput.h"
#include "rfid_sim_reader/World.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rfid_sim_reader::fuzzSimLoader(data, size, [](const std::string& path) {
    const rfid_sim_reader::World world = rfid_sim_reader::loadWorld(path);
    (void)world;
  });
  return 0;
}
