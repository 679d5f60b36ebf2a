// The messages an LLRP client sends, as plain structs: encoders (used by the client) and decoders (used by
// the simulated reader in rfid_sim_reader to understand them). ROS-free.
#pragma once

#include "rfid_llrp/Message.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace rfid_llrp {

// TagReportContentSelector (238) flags, most significant bit first as in the standard.
namespace content {
constexpr std::uint16_t kRoSpecId = 0x8000;
constexpr std::uint16_t kSpecIndex = 0x4000;
constexpr std::uint16_t kInventoryParameterSpecId = 0x2000;
constexpr std::uint16_t kAntennaId = 0x1000;
constexpr std::uint16_t kChannelIndex = 0x0800;
constexpr std::uint16_t kPeakRssi = 0x0400;
constexpr std::uint16_t kFirstSeenTimestamp = 0x0200;
constexpr std::uint16_t kLastSeenTimestamp = 0x0100;
constexpr std::uint16_t kTagSeenCount = 0x0080;
constexpr std::uint16_t kAccessSpecId = 0x0040;
}  // namespace content

// ROReportSpec (237) with its TagReportContentSelector and, optionally, ImpinjTagReportContentSelector
// (custom 50 holding ImpinjEnableRFPhaseAngle 52 and ImpinjEnablePeakRSSI 53).
struct ReportSpec {
  std::uint8_t trigger = 2;  // 0 none, 1 upon N or end of AISpec, 2 upon N or end of ROSpec
  std::uint16_t n = 0;       // 0: no tag-count trigger
  std::uint16_t content = content::kRoSpecId | content::kAntennaId | content::kChannelIndex | content::kPeakRssi |
                          content::kFirstSeenTimestamp;
  bool impinj_selector = false;
  bool impinj_phase = false;
  bool impinj_peak_rssi = false;
};

// SET_READER_CONFIG (3).
struct ReaderConfig {
  bool reset_to_factory_default = false;
  std::vector<std::pair<std::uint16_t, bool>> events;  // EventNotificationState: event type, on/off
  bool has_report = false;
  ReportSpec report;
  bool has_keepalive = false;
  std::uint32_t keepalive_ms = 0;  // 0 with has_keepalive: keepalives off (trigger type Null)
  bool has_events_and_reports = false;
  bool hold_events_and_reports = false;
};

// One AntennaConfiguration (222) of an InventoryParameterSpec: RFTransmitter and the C1G2 singulation.
struct AntennaSetting {
  std::uint16_t antenna = 0;  // 0 = every antenna of the AISpec
  bool has_transmitter = false;
  std::uint16_t hop_table_id = 1;
  std::uint16_t channel_index = 1;
  std::uint16_t tx_power_index = 0;  // index into the reader's TransmitPowerLevelTable
  int session = -1;                  // 0..3, -1: no C1G2SingulationControl
  std::uint16_t tag_population = 32;
  std::uint32_t tag_transit_ms = 0;
  int impinj_search_mode = -1;       // ImpinjInventorySearchMode (custom 23), -1: none
};

struct AiSpec {
  std::vector<std::uint16_t> antennas;
  std::uint8_t stop_trigger = 1;  // 0 null (until the ROSpec ends), 1 duration
  std::uint32_t duration_ms = 0;
  std::uint16_t inventory_spec_id = 1;
  std::uint8_t protocol = 1;  // EPCGlobal Class 1 Gen 2
  std::vector<AntennaSetting> settings;
};

// ROSpec (177) of ADD_ROSPEC.
struct RoSpecDefinition {
  std::uint32_t id = 1;
  std::uint8_t priority = 0;
  std::uint8_t current_state = 0;  // 0 disabled (the only state a client may add)
  std::uint8_t start_trigger = 1;  // 0 null, 1 immediate, 2 periodic, 3 GPI
  std::uint32_t period_offset_ms = 0;
  std::uint32_t period_ms = 0;
  std::uint8_t stop_trigger = 0;   // 0 null, 1 duration
  std::uint32_t stop_duration_ms = 0;
  std::vector<AiSpec> aispecs;
  bool has_report = false;
  ReportSpec report;
};

std::vector<std::uint8_t> encodeGetReaderCapabilities(std::uint32_t id, std::uint8_t requested = 0);
std::vector<std::uint8_t> encodeSetReaderConfig(std::uint32_t id, const ReaderConfig& c);
std::vector<std::uint8_t> encodeAddRoSpec(std::uint32_t id, const RoSpecDefinition& s);
// DELETE / START / STOP / ENABLE / DISABLE_ROSPEC: the body is the ROSpecID (0 = all, where allowed).
std::vector<std::uint8_t> encodeRoSpecCommand(std::uint16_t type, std::uint32_t id, std::uint32_t rospec_id);
// ENABLE_EVENTS_AND_REPORTS, CLOSE_CONNECTION, KEEPALIVE_ACK (which echoes the KEEPALIVE's ID).
std::vector<std::uint8_t> encodeEmpty(std::uint16_t type, std::uint32_t id);
// IMPINJ_ENABLE_EXTENSIONS: CUSTOM_MESSAGE, vendor 25882, subtype 21, 32 reserved bits.
std::vector<std::uint8_t> encodeImpinjEnableExtensions(std::uint32_t id);

// Decoders (the simulated reader). Throw DecodeError.
ReaderConfig decodeSetReaderConfig(const Message& m);
RoSpecDefinition decodeAddRoSpec(const Message& m);
std::uint32_t decodeRoSpecCommand(const Message& m);
// A CUSTOM_MESSAGE's vendor and subtype; false if the body is too short.
bool customMessageKind(const Message& m, std::uint32_t& vendor, std::uint8_t& subtype);

}  // namespace rfid_llrp
