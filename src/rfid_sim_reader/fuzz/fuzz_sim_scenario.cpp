// libFuzzer target: loadScenario on arbitrary bytes (SimFuzzInput.h says what counts as a finding).
#include "SimFuzzInput.h"
#include "rfid_sim_reader/Scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rfid_sim_reader::fuzzSimLoader(data, size, [](const std::string& path) {
    const rfid_sim_reader::Scenario scenario = rfid_sim_reader::loadScenario(path);
    (void)scenario;
  });
  return 0;
}
