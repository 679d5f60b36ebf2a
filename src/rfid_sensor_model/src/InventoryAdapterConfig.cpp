#include "rfid_sensor_model/InventoryAdapterConfig.h"

#include <algorithm>
#include <stdexcept>

namespace rfid_sensor_model {

rfid_core::ParameterTable InventoryAdapterConfig::table() {
  rfid_core::ParameterTable t("inventory_adapter");
  t.addChoice("format", format, {"mercury"}, "input strings: ThingMagic Mercury API reads (epc, antenna, rssi, phase, frequency, time)");
  grouper.addParameters(t);
  t.add("min_rssi", min_rssi, -300.0, 100.0, "dBm; a read below is refused (bad_rssi)");
  t.add("max_rssi", max_rssi, -300.0, 100.0, "dBm; a read above is refused (bad_rssi); > min_rssi");
  t.add("check_reader_clock", check_reader_clock, "compare the reader's timestamps with the host clock");
  t.add("max_clock_skew", max_clock_skew, 0.001, 1e6, "s; a read further off the host clock is refused");
  t.add("clock_reanchor_reads", clock_reanchor_reads, 1, 1000000,
        "consecutive refused reads after which the clock offset is re-anchored (reader clock reset)");
  t.add("time_jump_tolerance", time_jump_tolerance, 0.0, 3600.0, "s; the clock going back by more restarts the grouping");
  t.add("max_reads_before_clock", max_reads_before_clock, 0, 1000000,
        "reads held while use_sim_time has no /clock yet (then dropped as no_clock)");
  t.add("diagnostics_period", diagnostics_period, 0.1, 60.0, "s; /diagnostics period");
  t.addText("input_topic", input_topic, false, "std_msgs/String Mercury reads (relative names resolve in the node's namespace)");
  t.addText("output_topic", output_topic, false, "rfid_msgs/Inventory rounds");
  return t;
}

void InventoryAdapterConfig::validate() const {
  InventoryAdapterConfig copy = *this;
  copy.table().validate();
  auto fail = [](const std::string& name, const std::string& problem) {
    throw rfid_core::ParameterError("inventory_adapter", name, problem);
  };
  if (!(max_rssi > min_rssi)) fail("max_rssi", "must be greater than min_rssi");
  const auto& a = grouper.antennas;
  if (a.empty()) fail("antenna_frames", "must name at least one antenna frame");
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::find(a.begin(), a.begin() + static_cast<long>(i), a[i]) != a.begin() + static_cast<long>(i)) {
      fail("antenna_frames", "names '" + a[i] + "' twice");
    }
  }
}

}  // namespace rfid_sensor_model
