// libFuzzer target: loadTagMap on arbitrary bytes (see rfid_core/FuzzInputFile.h for what counts
// as a finding: anything but a runtime_error / invalid_argument refusal, a crash or a sanitizer report).
#include <rfid_core/FuzzInputFile.h>

#include "rfid_tag_mapper/TagMapFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rfid_core::fuzzLoader(".yaml", data, size, [](const std::string& path) {
    std::string frame;
    const std::vector<rfid_tag_mapper::TagEstimate> tags = rfid_tag_mapper::loadTagMap(path, &frame);
    (void)tags;
  });
  return 0;
}
