// convert_mercury_bag: offline twin of inventory_adapter. Rewrites a bag with Mercury API read strings into
// one with rfid_msgs/Inventory rounds (other topics copied), e.g. to feed a real recording to map_tags.
#include <iostream>

#include "rfid_core/CommandLine.h"
#include "rfid_sensor_model/ros/MercuryBagConversion.h"

using namespace rfid_sensor_model;

int main(int argc, char** argv) {
  rfid_core::CommandLine cl("convert_mercury_bag",
                 "Groups single Mercury API reads (std_msgs/String) into rfid_msgs/Inventory rounds by a time\n"
                 "window, exactly as the inventory_adapter node does live, and writes a new bag.");
  cl.option("in", "input bag", "", true);
  cl.option("out", "output bag", "", true);
  cl.option("input-topic", "std_msgs/String topic with one read per message", "/rfid/rfid_detect");
  cl.option("output-topic", "rfid_msgs/Inventory topic to write", "/rfid/inventory");
  cl.option("window", "round length (s)", "0.5");
  cl.option("base-frame", "header.frame_id of the rounds", "base_link");
  cl.option("reader", "Inventory.reader", "thingmagic_mercury");
  cl.option("antenna-frames", "comma-separated; one: every read is its, several: indexed by the first field",
            "rfid_antenna");
  cl.flag("emit-empty-rounds", "also write rounds without reads");
  cl.option("min-rssi", "dBm: reads below are dropped (bad_rssi)", "-150");
  cl.option("max-rssi", "dBm: reads above are dropped (bad_rssi)", "30");
  cl.flag("no-clock-check", "do not compare the reads' reader clock with their bag time");
  cl.option("max-clock-skew", "s: allowed change of (bag time - reader clock) from the usual offset", "5");
  cl.option("clock-reanchor-reads", "reads agreeing on a new clock offset that re-anchor it", "20");
  cl.flag("no-copy", "write only the inventories");
  try {
    if (!cl.parse(argc, argv)) {
      std::cout << cl.help();
      return 0;
    }
    MercuryBagConversionOptions o;
    o.in = cl.get("in");
    o.out = cl.get("out");
    o.input_topic = cl.get("input-topic");
    o.output_topic = cl.get("output-topic");
    o.copy_other_topics = !cl.given("no-copy");
    o.grouper.window = cl.getDouble("window", 0.001, 3600.0);
    o.grouper.base_frame = cl.get("base-frame");
    o.grouper.reader = cl.get("reader");
    o.grouper.antennas = cl.getList("antenna-frames");
    o.grouper.emit_empty_rounds = cl.given("emit-empty-rounds");
    o.min_rssi = cl.getDouble("min-rssi", -300.0, 100.0);
    o.max_rssi = cl.getDouble("max-rssi", -300.0, 100.0);
    if (!(o.max_rssi > o.min_rssi)) throw rfid_core::CommandLineError("convert_mercury_bag: --max-rssi must exceed --min-rssi");
    o.check_reader_clock = !cl.given("no-clock-check");
    o.max_clock_skew = cl.getDouble("max-clock-skew", 0.001, 1e6);
    o.clock_reanchor_reads = static_cast<int>(cl.getInt("clock-reanchor-reads", 1, 1000000));
    const MercuryBagConversionReport r = convertMercuryBag(o);
    std::cout << "convert_mercury_bag: " << o.out << ": " << r.strings << " reads (" << r.bad_strings
              << " dropped: " << r.drops.summary() << "; " << r.late_reads << " late) -> " << r.rounds
              << " rounds; " << r.copied << " other messages copied\n";
  } catch (const rfid_core::CommandLineError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "convert_mercury_bag: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
