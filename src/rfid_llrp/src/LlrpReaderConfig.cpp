#include "rfid_llrp/LlrpReaderConfig.h"

#include <cmath>
#include <stdexcept>

namespace rfid_llrp {

LlrpReaderConfig::LlrpReaderConfig() { client.host.clear(); }  // required: no default reader

rfid_core::ParameterTable LlrpReaderConfig::table() {
  rfid_core::ParameterTable t("llrp_reader");
  t.addText("host", client.host, true, "the reader's host name or IP address; required");
  t.add("port", port, 1, 65535, "LLRP TCP port (5084 is the standard's)");
  t.addIntegers("antenna_ports", antenna_ports, 1, 65535, "antenna ports queried in this order in every round");
  t.addTexts("antenna_frames", antenna_frames, "tf frame of each antenna port, in the order of antenna_ports");
  t.add("tx_power", tx_power, 0.0, 40.0, "dBm conducted at the port; 0 = the reader's highest");
  t.add("round_duration", client.round_duration_s, 0.01, 60.0, "s; one inventory round (AISpec duration trigger)");
  t.add("session", client.session, -1, 3, "Gen2 session; -1 = the reader's default");
  t.add("tag_population", client.tag_population, 1, 65535, "expected tags in the field (Q algorithm start)");
  t.addChoice("impinj_extensions", client.impinj_extensions, {"auto", "on", "off"},
              "Impinj custom parameters (phase, search mode): auto = if the reader says it is an Impinj");
  t.add("impinj_search_mode", client.impinj_search_mode, 0, 3,
        "ImpinjInventorySearchMode: 0 reader selected, 1 single target, 2 dual target, 3 single with suppression");
  t.add("reset_to_factory_default", client.reset_to_factory_default, "reset the reader's configuration on connect");
  t.add("keepalive", client.keepalive_s, 0.0, 3600.0, "s; reader KEEPALIVE period, 0 = off");
  t.add("connect_timeout", client.connect_timeout_s, 0.1, 600.0, "s; TCP connect");
  t.add("response_timeout", client.response_timeout_s, 0.1, 600.0, "s; a request's answer");
  t.add("reconnect_min", client.reconnect_min_s, 0.01, 600.0, "s; first reconnect delay (doubles up to reconnect_max)");
  t.add("reconnect_max", client.reconnect_max_s, 0.01, 3600.0, "s; longest reconnect delay, >= reconnect_min");
  t.add("round_grace", client.round_grace_s, 0.0, 60.0, "s; reads of a round may arrive this late");
  t.add("rospec_id", rospec_id, 1, 2147483647, "ROSpec id the node adds, enables and deletes");
  t.addChoice("clock", clock, {"offset", "reader"},
              "offset: reader timestamps mapped onto host time by a tracked offset; reader: used as they are");
  t.add("max_clock_skew", max_clock_skew, 0.001, 1e6, "s; a round further off the host clock is refused");
  t.add("clock_reanchor_rounds", clock_reanchor_rounds, 1, 1000000,
        "consecutive refused rounds after which the clock offset is re-anchored (reader clock reset)");
  t.addText("base_frame", base_frame, false, "frame of the published inventories (the antennas' parent)");
  t.addText("reader", reader, false, "reader id in the inventories and on /diagnostics");
  t.addText("output_topic", output_topic, false, "inventory topic (relative names resolve in the node's namespace)");
  t.add("diagnostics_period", diagnostics_period, 0.1, 60.0, "s; /diagnostics period");
  return t;
}

void LlrpReaderConfig::validate() const {
  LlrpReaderConfig copy = *this;
  copy.table().validate();
  auto fail = [](const std::string& name, const std::string& problem) {
    throw rfid_core::ParameterError("llrp_reader", name, problem);
  };
  if (client.host.empty()) fail("host", "is required: the reader's host name or IP address");
  if (antenna_ports.empty()) fail("antenna_ports", "must name at least one port");
  if (antenna_ports.size() != antenna_frames.size()) {
    fail("antenna_frames", "has " + std::to_string(antenna_frames.size()) + " entries, antenna_ports " +
                               std::to_string(antenna_ports.size()) + ": one frame per port");
  }
  for (std::size_t i = 0; i < antenna_ports.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (antenna_ports[j] == antenna_ports[i]) fail("antenna_ports", "names port " + std::to_string(antenna_ports[i]) + " twice");
      if (antenna_frames[j] == antenna_frames[i]) fail("antenna_frames", "names '" + antenna_frames[i] + "' twice");
    }
  }
  if (client.reconnect_max_s < client.reconnect_min_s) fail("reconnect_max", "must be >= reconnect_min");
}

LlrpClientConfig LlrpReaderConfig::clientConfig() const {
  LlrpClientConfig c = client;
  c.port = static_cast<std::uint16_t>(port);
  c.rospec_id = static_cast<std::uint32_t>(rospec_id);
  c.antennas.clear();
  for (const int p : antenna_ports) c.antennas.push_back(static_cast<std::uint16_t>(p));
  c.tx_power_dbm = tx_power == 0.0 ? std::nan("") : tx_power;
  return c;
}

}  // namespace rfid_llrp
