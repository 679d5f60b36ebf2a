// libFuzzer target: loadFingerprintModel on arbitrary bytes (see FuzzInputFile.h for
// what counts as a finding); a loaded model must answer a lookup.
#include <cmath>
#include <cstdlib>

#include "rfid_sensor_model/FingerprintModelFile.h"
#include "rfid_core/FuzzInputFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rfid_sensor_model;
  rfid_core::fuzzLoader(".yaml", data, size, [](const std::string& path) {
               std::vector<double> prior;
               const FingerprintModel model = loadFingerprintModel(path, &prior);
               const double p = model.likelihood(1, 0.3);
               if (!std::isfinite(p) || p <= 0.0) std::abort();
             });
  return 0;
}
