// libFuzzer target: loadAntennaModel on arbitrary bytes (see FuzzInputFile.h for what counts as a finding).
#include "rfid_sensor_model/AntennaModelFile.h"
#include "rfid_core/FuzzInputFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rfid_core::fuzzLoader(".yaml", data, size, [](const std::string& path) {
    const rfid_sensor_model::AntennaModel model = rfid_sensor_model::loadAntennaModel(path);
    (void)model;
  });
  return 0;
}
