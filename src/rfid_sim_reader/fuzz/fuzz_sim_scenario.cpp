// libFuzzer target: loadScenario on arbitrary bytes (rfid_core/FuzzInputFile.h says what counts as a finding).
#include "rfid_core/FuzzInputFile.h"
#include "rfid_sim_reader/Scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rfid_core::fuzzLoader(".yaml", data, size, [](const std::string& path) {
    const rfid_sim_reader::Scenario scenario = rfid_sim_reader::loadScenario(path);
    (void)scenario;
  });
  return 0;
}
