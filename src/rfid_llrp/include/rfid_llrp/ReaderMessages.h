// The messages an LLRP reader sends, as plain structs: decoders (used by the client) and encoders (used by
// the simulated reader in rfid_sim_reader). Only the fields this driver uses are kept; every other
// parameter is skipped by its length. Decoders throw DecodeError naming the parameter and field. ROS-free.
#pragma once

#include "rfid_llrp/LlrpTypes.h"
#include "rfid_llrp/Message.h"
#include "rfid_llrp/Parameter.h"

#include <cstdint>
#include <string>
#include <vector>

namespace rfid_llrp {

// LLRPStatus (287): code 0 = success; the reader's ErrorDescription and, if present, the FieldError /
// ParameterError it points at.
struct LlrpStatus {
  std::uint16_t code = 0;
  std::string description;
  std::string where;  // "parameter 183 field 2 error 301" (empty if the reader names none)
  bool ok() const { return code == 0; }
  std::string text() const;  // "A_OutOfRange (301): antenna 5 ... [parameter 183 ...]"
};

// READER_EVENT_NOTIFICATION (63) / ReaderEventNotificationData (246).
struct ReaderEvent {
  std::uint64_t timestamp_us = 0;  // UTCTimestamp or Uptime, microseconds
  bool utc = true;                 // false: the reader gave its uptime
  int connection_attempt = -1;     // ConnectionAttemptEvent status (0 = success), -1 if absent
  bool connection_close = false;   // ConnectionCloseEvent
  int rospec_event = -1;           // ROSpecEvent type: 0 start, 1 end, 2 preempted; -1 if absent
  std::uint32_t rospec_id = 0;
  int aispec_event = -1;           // AISpecEvent type (0 = end of AISpec), -1 if absent
  std::uint16_t aispec_index = 0;
  int antenna_event = -1;          // AntennaEvent: 0 disconnected, 1 connected
  std::uint16_t antenna_id = 0;
  std::string reader_exception;    // ReaderExceptionEvent message ("" if absent)
};

// FrequencyInformation (146): hop tables (hopping readers, e.g. FCC) or the fixed table (e.g. ETSI).
struct HopTable {
  std::uint8_t id = 0;
  std::vector<std::uint32_t> frequencies_khz;
};
struct FrequencyInformation {
  bool hopping = false;
  std::vector<HopTable> hop_tables;
  std::vector<std::uint32_t> fixed_khz;
  // Carrier of a report's ChannelIndex (1-based, LLRP's convention) in Hz; 0 if unknown. A hopping reader
  // reports the index into the hop table of its ROSpec (hop_table_id), a fixed one into the fixed table.
  double frequencyHz(std::uint16_t channel_index, std::uint8_t hop_table_id) const;
};

struct TransmitPowerEntry {
  std::uint16_t index = 0;
  std::int16_t dbm100 = 0;  // dBm x 100
};

// GET_READER_CAPABILITIES_RESPONSE (11).
struct ReaderCapabilities {
  LlrpStatus status;
  std::uint16_t max_antennas = 0;
  bool has_utc_clock = false;
  std::uint32_t manufacturer = 0;  // IANA private enterprise number (Impinj 25882)
  std::uint32_t model = 0;
  std::string firmware;
  std::vector<std::uint16_t> antennas;  // antenna IDs that PerAntennaAirProtocol lists
  std::uint16_t country_code = 0;
  std::uint16_t communications_standard = 0;
  std::vector<TransmitPowerEntry> transmit_power;
  FrequencyInformation frequency;
};

// TagReportData (240).
struct TagReport {
  std::vector<std::uint8_t> epc;  // EPC-96 (13) or EPCData (241), whole bytes
  std::uint16_t epc_bits = 0;
  std::uint16_t antenna_id = 0;     // 0 = not reported
  bool has_peak_rssi = false;
  std::int8_t peak_rssi_dbm = 0;
  std::uint16_t channel_index = 0;  // 0 = not reported
  bool has_first_seen_utc = false;
  std::uint64_t first_seen_utc_us = 0;
  bool has_first_seen_uptime = false;
  std::uint64_t first_seen_uptime_us = 0;
  bool has_last_seen_utc = false;
  std::uint64_t last_seen_utc_us = 0;
  std::uint32_t rospec_id = 0;
  std::uint16_t spec_index = 0;
  std::uint16_t seen_count = 0;
  bool has_impinj_phase = false;
  std::uint16_t impinj_phase = 0;   // 0..4095 = [0, 2 pi)
  bool has_impinj_rssi = false;
  std::int16_t impinj_rssi_dbm100 = 0;
};

// RO_ACCESS_REPORT (61).
struct RoAccessReport {
  std::vector<TagReport> tags;
};

LlrpStatus decodeLlrpStatus(const Parameter& p);
// The LLRPStatus of a *_RESPONSE body (its first parameter) or of an ERROR_MESSAGE.
LlrpStatus decodeStatusResponse(const Message& m);
ReaderEvent decodeReaderEvent(const Message& m);
ReaderCapabilities decodeCapabilities(const Message& m);
RoAccessReport decodeRoAccessReport(const Message& m);
void decodeRoAccessReport(const Message& m, RoAccessReport& out);  // reuses out's storage
TagReport decodeTagReport(const Parameter& p);
// IMPINJ_ENABLE_EXTENSIONS_RESPONSE: a CUSTOM_MESSAGE (1023) of vendor 25882 subtype 22 with LLRPStatus.
// Returns false if `m` is not one.
bool decodeImpinjEnableExtensionsResponse(const Message& m, LlrpStatus& status);

// EPC bytes as upper-case hex.
std::string epcHex(const std::vector<std::uint8_t>& epc);
// Upper- or lower-case hex (even length) to bytes; false on any other character or an odd length.
bool parseEpcHex(const std::string& hex, std::vector<std::uint8_t>& out);
// Impinj RFPhaseAngle 0..4095 -> rad in [0, 2 pi), and back (rounded, modulo 4096).
double impinjPhaseToRad(std::uint16_t phase);
std::uint16_t radToImpinjPhase(double rad);

// Encoders (the simulated reader).
void encodeLlrpStatus(ByteWriter& w, const LlrpStatus& s);
std::vector<std::uint8_t> encodeStatusResponse(std::uint16_t type, std::uint32_t id, const LlrpStatus& s);
std::vector<std::uint8_t> encodeReaderEvent(std::uint32_t id, const ReaderEvent& e);
std::vector<std::uint8_t> encodeCapabilities(std::uint32_t id, const ReaderCapabilities& c);
std::vector<std::uint8_t> encodeRoAccessReport(std::uint32_t id, const RoAccessReport& r);
std::vector<std::uint8_t> encodeImpinjEnableExtensionsResponse(std::uint32_t id, const LlrpStatus& s);
void encodeTagReport(ByteWriter& w, const TagReport& t);

}  // namespace rfid_llrp
