// libFuzzer target: CsvReadLog::read on arbitrary bytes, then the rounds as import_csv cuts them (see
// FuzzInputFile.h). A loaded log must be in time order with finite stamps.
#include <cstdlib>

#include "rfid_sensor_model/CsvReadLog.h"
#include "rfid_core/FuzzInputFile.h"
#include "rfid_sensor_model/InventoryGrouper.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rfid_sensor_model;
  rfid_core::fuzzLoader(".csv", data, size, [](const std::string& path) {
               const CsvReadLog log = CsvReadLog::read(path);
               InventoryGrouperParams p;
               p.antennas = log.antennas();
               InventoryGrouper grouper(p);
               std::vector<InventoryRound> rounds;
               std::size_t reads = 0;
               double previous = 0.0;
               for (const CsvRead& r : log.reads()) {
                 if (!(r.stamp > 0.0) || r.stamp < previous || r.epc.empty() || r.antenna.empty()) std::abort();
                 previous = r.stamp;
                 TagReadData d;
                 d.epc = r.epc;
                 d.antenna = r.antenna;
                 d.rssi = r.rssi;
                 d.stamp = r.stamp;
                 grouper.add(d, rounds);
               }
               grouper.flush(rounds);
               for (const auto& round : rounds) reads += round.reads.size();
               if (reads != log.reads().size()) std::abort();
             });
  return 0;
}
