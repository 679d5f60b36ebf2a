// libFuzzer target: FloorMap::loadYaml on arbitrary bytes (see rfid_core/FuzzInputFile.h for what
// counts as a finding). A loaded map is also queried, so that an index built from odd input is exercised.
#include "rfid_floor_localizer/FloorMap.h"
#include "rfid_core/FuzzInputFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rfid_core::fuzzLoader(".yaml", data, size, [](const std::string& path) {
    const rfid_floor_localizer::FloorMap map = rfid_floor_localizer::FloorMap::loadYaml(path);
    std::size_t near = 0;
    for (const auto& t : map.tags()) {
      if (map.find(t.uid) != &t) __builtin_trap();  // every tag must be found by its own UID
      if (near < 1000) map.forEachTagNear(t.position, 0.3, [&](const rfid_floor_localizer::FloorTag&) { ++near; });
    }
  });
  return 0;
}
