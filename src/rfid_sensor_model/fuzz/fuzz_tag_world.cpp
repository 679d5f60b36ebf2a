// libFuzzer target: TagWorld::read on arbitrary bytes (see FuzzInputFile.h); every tag
// of a loaded world must be found by its EPC.
#include <cstdlib>

#include "rfid_core/FuzzInputFile.h"
#include "rfid_sensor_model/TagWorld.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rfid_sensor_model;
  rfid_core::fuzzLoader(".yaml", data, size, [](const std::string& path) {
               const TagWorld world = TagWorld::read(path);
               for (const auto& t : world.tags()) {
                 if (world.find(t.epc) != &t || !t.position.allFinite()) std::abort();
               }
             });
  return 0;
}
