#include "rfid_llrp/ReaderMessages.h"

#include "rfid_llrp/LlrpTypes.h"
#include "rfid_llrp/Parameter.h"

#include <cmath>
#include <string>

namespace rfid_llrp {

namespace {

std::string num(std::uint64_t v) { return std::to_string(v); }

void expectType(const Message& m, std::uint16_t type, const char* name) {
  if (m.type != type) {
    throw DecodeError(std::string(name) + ": message type " + num(m.type) + " is not " + num(type));
  }
}

std::uint64_t u64Of(const Parameter& p, const char* what) { return p.reader(what).u64(); }

void decodeErrorDetails(ParameterReader sub, std::string& where, int depth);

void decodeParameterError(const Parameter& p, std::string& where, int depth) {
  if (depth > 8) throw DecodeError("ParameterError: nested too deeply");
  ByteReader r = p.reader("ParameterError");
  const std::uint16_t type = r.u16();
  const std::uint16_t code = r.u16();
  where += (where.empty() ? "" : " / ") + std::string("parameter ") + num(type) + " error " + num(code) + " (" +
           status::name(code) + ")";
  decodeErrorDetails(ParameterReader(p, 4, "ParameterError"), where, depth + 1);
}

// The FieldError / ParameterError parameters of an LLRPStatus or ParameterError, appended to `where`.
void decodeErrorDetails(ParameterReader sub, std::string& where, int depth) {
  Parameter q;
  while (sub.next(q)) {
    if (q.tv) continue;
    if (q.type == param::kFieldError) {
      ByteReader f = q.reader("FieldError");
      const std::uint16_t field = f.u16();
      const std::uint16_t code = f.u16();
      where += (where.empty() ? "" : " / ") + std::string("field ") + num(field) + " error " + num(code) + " (" +
               status::name(code) + ")";
    } else if (q.type == param::kParameterError) {
      decodeParameterError(q, where, depth);
    }
  }
}

}  // namespace

std::string LlrpStatus::text() const {
  std::string s = std::string(status::name(code)) + " (" + num(code) + ")";
  if (!description.empty()) s += ": " + description;
  if (!where.empty()) s += " [" + where + "]";
  return s;
}

LlrpStatus decodeLlrpStatus(const Parameter& p) {
  if (p.tv || p.type != param::kLlrpStatus) throw DecodeError("LLRPStatus expected, got parameter " + num(p.type));
  ByteReader r = p.reader("LLRPStatus");
  LlrpStatus s;
  s.code = r.u16();
  s.description = r.utf8();
  decodeErrorDetails(ParameterReader(p, r.position(), "LLRPStatus"), s.where, 0);
  return s;
}

LlrpStatus decodeStatusResponse(const Message& m) {
  ParameterReader r(m.body.data(), m.body.size(), "response");
  Parameter p;
  while (r.next(p)) {
    if (!p.tv && p.type == param::kLlrpStatus) return decodeLlrpStatus(p);
  }
  throw DecodeError("message type " + num(m.type) + ": no LLRPStatus");
}

ReaderEvent decodeReaderEvent(const Message& m) {
  expectType(m, msg::kReaderEventNotification, "READER_EVENT_NOTIFICATION");
  ParameterReader top(m.body.data(), m.body.size(), "READER_EVENT_NOTIFICATION");
  Parameter data;
  bool found = false;
  while (top.next(data)) {
    if (!data.tv && data.type == param::kReaderEventNotificationData) { found = true; break; }
  }
  if (!found) throw DecodeError("READER_EVENT_NOTIFICATION: no ReaderEventNotificationData");
  ReaderEvent e;
  ParameterReader r(data, "ReaderEventNotificationData");
  Parameter p;
  bool have_time = false;
  while (r.next(p)) {
    if (p.tv) continue;
    switch (p.type) {
      case param::kUtcTimestamp: e.timestamp_us = u64Of(p, "UTCTimestamp"); e.utc = true; have_time = true; break;
      case param::kUptime: e.timestamp_us = u64Of(p, "Uptime"); e.utc = false; have_time = true; break;
      case param::kConnectionAttemptEvent: e.connection_attempt = p.reader("ConnectionAttemptEvent").u16(); break;
      case param::kConnectionCloseEvent: e.connection_close = true; break;
      case param::kRoSpecEvent: {
        ByteReader b = p.reader("ROSpecEvent");
        e.rospec_event = b.u8();
        e.rospec_id = b.u32();
        b.u32();  // PreemptingROSpecID
        break;
      }
      case param::kAiSpecEvent: {
        ByteReader b = p.reader("AISpecEvent");
        e.aispec_event = b.u8();
        e.rospec_id = b.u32();
        e.aispec_index = b.u16();
        break;
      }
      case param::kAntennaEvent: {
        ByteReader b = p.reader("AntennaEvent");
        e.antenna_event = b.u8();
        e.antenna_id = b.u16();
        break;
      }
      case param::kReaderExceptionEvent: {
        ByteReader b = p.reader("ReaderExceptionEvent");
        e.reader_exception = b.utf8();
        if (e.reader_exception.empty()) e.reader_exception = "(no message)";
        break;
      }
      default: break;  // other events: skipped by length
    }
  }
  if (!have_time) throw DecodeError("ReaderEventNotificationData: no UTCTimestamp or Uptime");
  return e;
}

double FrequencyInformation::frequencyHz(std::uint16_t channel_index, std::uint8_t hop_table_id) const {
  if (channel_index == 0) return 0.0;
  const std::vector<std::uint32_t>* table = nullptr;
  if (hopping) {
    for (const HopTable& h : hop_tables) {
      if (h.id == hop_table_id) table = &h.frequencies_khz;
    }
    if (!table && hop_tables.size() == 1) table = &hop_tables[0].frequencies_khz;
  } else {
    table = &fixed_khz;
  }
  if (!table || channel_index > table->size()) return 0.0;
  return 1e3 * static_cast<double>((*table)[channel_index - 1u]);
}

namespace {

void decodeFrequencyInformation(const Parameter& p, FrequencyInformation& f) {
  ByteReader r = p.reader("FrequencyInformation");
  f.hopping = (r.u8() & 0x80) != 0;
  ParameterReader sub(p, 1, "FrequencyInformation");
  Parameter q;
  while (sub.next(q)) {
    if (q.tv) continue;
    if (q.type == param::kFrequencyHopTable) {
      ByteReader t = q.reader("FrequencyHopTable");
      HopTable h;
      h.id = t.u8();
      t.u8();  // reserved
      const std::uint16_t n = t.u16();
      if (std::size_t(n) * 4 > t.remaining()) throw DecodeError("FrequencyHopTable: NumHops " + num(n) + " exceeds the parameter");
      for (std::uint16_t i = 0; i < n; ++i) h.frequencies_khz.push_back(t.u32());
      f.hop_tables.push_back(std::move(h));
    } else if (q.type == param::kFixedFrequencyTable) {
      ByteReader t = q.reader("FixedFrequencyTable");
      const std::uint16_t n = t.u16();
      if (std::size_t(n) * 4 > t.remaining()) throw DecodeError("FixedFrequencyTable: NumFrequencies " + num(n) + " exceeds the parameter");
      f.fixed_khz.clear();
      for (std::uint16_t i = 0; i < n; ++i) f.fixed_khz.push_back(t.u32());
    }
  }
}

}  // namespace

ReaderCapabilities decodeCapabilities(const Message& m) {
  expectType(m, msg::kGetReaderCapabilitiesResponse, "GET_READER_CAPABILITIES_RESPONSE");
  ReaderCapabilities c;
  ParameterReader top(m.body.data(), m.body.size(), "GET_READER_CAPABILITIES_RESPONSE");
  Parameter p;
  bool have_status = false;
  while (top.next(p)) {
    if (p.tv) continue;
    if (p.type == param::kLlrpStatus) {
      c.status = decodeLlrpStatus(p);
      have_status = true;
    } else if (p.type == param::kGeneralDeviceCapabilities) {
      ByteReader r = p.reader("GeneralDeviceCapabilities");
      c.max_antennas = r.u16();
      c.has_utc_clock = (r.u16() & 0x4000) != 0;
      c.manufacturer = r.u32();
      c.model = r.u32();
      c.firmware = r.utf8();
      ParameterReader sub(p, r.position(), "GeneralDeviceCapabilities");
      Parameter q;
      while (sub.next(q)) {
        if (q.tv || q.type != param::kPerAntennaAirProtocol) continue;
        ByteReader a = q.reader("PerAntennaAirProtocol");
        c.antennas.push_back(a.u16());
      }
    } else if (p.type == param::kRegulatoryCapabilities) {
      ByteReader r = p.reader("RegulatoryCapabilities");
      c.country_code = r.u16();
      c.communications_standard = r.u16();
      ParameterReader sub(p, 4, "RegulatoryCapabilities");
      Parameter q;
      while (sub.next(q)) {
        if (q.tv || q.type != param::kUhfBandCapabilities) continue;
        ParameterReader band(q, "UHFBandCapabilities");
        Parameter b;
        while (band.next(b)) {
          if (b.tv) continue;
          if (b.type == param::kTransmitPowerLevelTableEntry) {
            ByteReader t = b.reader("TransmitPowerLevelTableEntry");
            TransmitPowerEntry e;
            e.index = t.u16();
            e.dbm100 = t.s16();
            c.transmit_power.push_back(e);
          } else if (b.type == param::kFrequencyInformation) {
            decodeFrequencyInformation(b, c.frequency);
          }
        }
      }
    }
  }
  if (!have_status) throw DecodeError("GET_READER_CAPABILITIES_RESPONSE: no LLRPStatus");
  return c;
}

TagReport decodeTagReport(const Parameter& tp) {
  TagReport t;
  ParameterReader r(tp, "TagReportData");
  Parameter p;
  bool have_epc = false;
  while (r.next(p)) {
    if (p.tv) {
      ByteReader b = p.reader("TagReportData TV");
      switch (p.type) {
        case param::kEpc96: b.bytes(12, t.epc); t.epc_bits = 96; have_epc = true; break;
        case param::kAntennaId: t.antenna_id = b.u16(); break;
        case param::kPeakRssi: t.peak_rssi_dbm = b.s8(); t.has_peak_rssi = true; break;
        case param::kChannelIndex: t.channel_index = b.u16(); break;
        case param::kFirstSeenTimestampUtc: t.first_seen_utc_us = b.u64(); t.has_first_seen_utc = true; break;
        case param::kFirstSeenTimestampUptime: t.first_seen_uptime_us = b.u64(); t.has_first_seen_uptime = true; break;
        case param::kLastSeenTimestampUtc: t.last_seen_utc_us = b.u64(); t.has_last_seen_utc = true; break;
        case param::kRoSpecId: t.rospec_id = b.u32(); break;
        case param::kSpecIndex: t.spec_index = b.u16(); break;
        case param::kTagSeenCount: t.seen_count = b.u16(); break;
        default: break;  // known size, not used
      }
      continue;
    }
    if (p.type == param::kEpcData) {
      ByteReader b = p.reader("EPCData");
      t.epc_bits = b.u16();
      const std::size_t n = (std::size_t(t.epc_bits) + 7) / 8;
      if (n > b.remaining()) {
        throw DecodeError("EPCData: EPCLengthBits " + num(t.epc_bits) + " needs " + num(n) + " bytes, has " +
                          num(b.remaining()));
      }
      b.bytes(n, t.epc);
      have_epc = true;
    } else if (p.isCustom(kImpinjVendor, param::kImpinjRfPhaseAngle)) {
      ByteReader b = p.reader("ImpinjRFPhaseAngle");
      b.skip(8);
      t.impinj_phase = b.u16();
      if (t.impinj_phase > 4095) throw DecodeError("ImpinjRFPhaseAngle: " + num(t.impinj_phase) + " outside [0, 4095]");
      t.has_impinj_phase = true;
    } else if (p.isCustom(kImpinjVendor, param::kImpinjPeakRssi)) {
      ByteReader b = p.reader("ImpinjPeakRSSI");
      b.skip(8);
      t.impinj_rssi_dbm100 = b.s16();
      t.has_impinj_rssi = true;
    }
  }
  if (!have_epc) throw DecodeError("TagReportData: no EPC-96 or EPCData");
  return t;
}

void decodeRoAccessReport(const Message& m, RoAccessReport& out) {
  expectType(m, msg::kRoAccessReport, "RO_ACCESS_REPORT");
  out.tags.clear();
  ParameterReader r(m.body.data(), m.body.size(), "RO_ACCESS_REPORT");
  Parameter p;
  while (r.next(p)) {
    if (!p.tv && p.type == param::kTagReportData) out.tags.push_back(decodeTagReport(p));
  }
}

RoAccessReport decodeRoAccessReport(const Message& m) {
  RoAccessReport r;
  decodeRoAccessReport(m, r);
  return r;
}

bool decodeImpinjEnableExtensionsResponse(const Message& m, LlrpStatus& status) {
  if (m.type != msg::kCustomMessage) return false;
  ByteReader r(m.body.data(), m.body.size(), "CUSTOM_MESSAGE");
  if (r.remaining() < 5) throw DecodeError("CUSTOM_MESSAGE: truncated (vendor, subtype)");
  if (r.u32() != kImpinjVendor || r.u8() != msg::kImpinjEnableExtensionsResponse) return false;
  ParameterReader ps(m.body.data() + 5, m.body.size() - 5, "IMPINJ_ENABLE_EXTENSIONS_RESPONSE");
  Parameter p;
  while (ps.next(p)) {
    if (!p.tv && p.type == param::kLlrpStatus) {
      status = decodeLlrpStatus(p);
      return true;
    }
  }
  throw DecodeError("IMPINJ_ENABLE_EXTENSIONS_RESPONSE: no LLRPStatus");
}

std::string epcHex(const std::vector<std::uint8_t>& epc) {
  static const char* digits = "0123456789ABCDEF";
  std::string s;
  s.reserve(epc.size() * 2);
  for (std::uint8_t b : epc) {
    s.push_back(digits[b >> 4]);
    s.push_back(digits[b & 0xF]);
  }
  return s;
}

bool parseEpcHex(const std::string& hex, std::vector<std::uint8_t>& out) {
  if (hex.size() % 2 != 0) return false;
  out.clear();
  auto nibble = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    return -1;
  };
  for (std::size_t i = 0; i < hex.size(); i += 2) {
    const int hi = nibble(hex[i]), lo = nibble(hex[i + 1]);
    if (hi < 0 || lo < 0) return false;
    out.push_back(static_cast<std::uint8_t>(hi * 16 + lo));
  }
  return true;
}

double impinjPhaseToRad(std::uint16_t phase) { return 2.0 * M_PI * static_cast<double>(phase % 4096u) / 4096.0; }

std::uint16_t radToImpinjPhase(double rad) {
  double turns = std::fmod(rad / (2.0 * M_PI), 1.0);
  if (turns < 0.0) turns += 1.0;
  return static_cast<std::uint16_t>(static_cast<long>(std::lround(turns * 4096.0)) % 4096);
}

// --- encoders ---

void encodeLlrpStatus(ByteWriter& w, const LlrpStatus& s) {
  const std::size_t p = w.beginTlv(param::kLlrpStatus);
  w.u16(s.code);
  w.utf8(s.description);
  w.endTlv(p);
}

std::vector<std::uint8_t> encodeStatusResponse(std::uint16_t type, std::uint32_t id, const LlrpStatus& s) {
  ByteWriter w;
  encodeLlrpStatus(w, s);
  return encodeMessage(type, id, w.data());
}

std::vector<std::uint8_t> encodeReaderEvent(std::uint32_t id, const ReaderEvent& e) {
  ByteWriter w;
  const std::size_t d = w.beginTlv(param::kReaderEventNotificationData);
  const std::size_t t = w.beginTlv(e.utc ? param::kUtcTimestamp : param::kUptime);
  w.u64(e.timestamp_us);
  w.endTlv(t);
  if (e.rospec_event >= 0) {
    const std::size_t p = w.beginTlv(param::kRoSpecEvent);
    w.u8(static_cast<std::uint8_t>(e.rospec_event));
    w.u32(e.rospec_id);
    w.u32(0);
    w.endTlv(p);
  }
  if (!e.reader_exception.empty()) {
    const std::size_t p = w.beginTlv(param::kReaderExceptionEvent);
    w.utf8(e.reader_exception);
    w.endTlv(p);
  }
  if (e.aispec_event >= 0) {
    const std::size_t p = w.beginTlv(param::kAiSpecEvent);
    w.u8(static_cast<std::uint8_t>(e.aispec_event));
    w.u32(e.rospec_id);
    w.u16(e.aispec_index);
    w.endTlv(p);
  }
  if (e.antenna_event >= 0) {
    const std::size_t p = w.beginTlv(param::kAntennaEvent);
    w.u8(static_cast<std::uint8_t>(e.antenna_event));
    w.u16(e.antenna_id);
    w.endTlv(p);
  }
  if (e.connection_attempt >= 0) {
    const std::size_t p = w.beginTlv(param::kConnectionAttemptEvent);
    w.u16(static_cast<std::uint16_t>(e.connection_attempt));
    w.endTlv(p);
  }
  if (e.connection_close) w.endTlv(w.beginTlv(param::kConnectionCloseEvent));
  w.endTlv(d);
  return encodeMessage(msg::kReaderEventNotification, id, w.data());
}

std::vector<std::uint8_t> encodeCapabilities(std::uint32_t id, const ReaderCapabilities& c) {
  ByteWriter w;
  encodeLlrpStatus(w, c.status);
  const std::size_t g = w.beginTlv(param::kGeneralDeviceCapabilities);
  w.u16(c.max_antennas);
  w.u16(c.has_utc_clock ? 0x4000 : 0x0000);
  w.u32(c.manufacturer);
  w.u32(c.model);
  w.utf8(c.firmware);
  const std::size_t s = w.beginTlv(param::kReceiveSensitivityTableEntry);
  w.u16(1);
  w.s16(0);
  w.endTlv(s);
  const std::size_t gpio = w.beginTlv(param::kGpioCapabilities);
  w.u16(0);
  w.u16(0);
  w.endTlv(gpio);
  for (std::uint16_t a : c.antennas) {
    const std::size_t p = w.beginTlv(param::kPerAntennaAirProtocol);
    w.u16(a);
    w.u16(1);
    w.u8(1);  // EPCGlobal Class 1 Gen 2
    w.endTlv(p);
  }
  w.endTlv(g);
  const std::size_t l = w.beginTlv(param::kLlrpCapabilities);
  w.u8(0x00);  // no RF survey, buffer warning, client OpSpec, state-aware singulation, event holding
  w.u8(1);     // priority levels
  w.u16(0);    // ClientRequestOpSpecTimeout
  w.u32(1);    // MaxNumROSpecs
  w.u32(1);    // MaxNumSpecsPerROSpec
  w.u32(1);    // MaxNumInventoryParameterSpecsPerAISpec
  w.u32(0);    // MaxNumAccessSpecs
  w.u32(0);    // MaxNumOpSpecsPerAccessSpec
  w.endTlv(l);
  const std::size_t reg = w.beginTlv(param::kRegulatoryCapabilities);
  w.u16(c.country_code);
  w.u16(c.communications_standard);
  const std::size_t band = w.beginTlv(param::kUhfBandCapabilities);
  for (const TransmitPowerEntry& e : c.transmit_power) {
    const std::size_t p = w.beginTlv(param::kTransmitPowerLevelTableEntry);
    w.u16(e.index);
    w.s16(e.dbm100);
    w.endTlv(p);
  }
  const std::size_t fi = w.beginTlv(param::kFrequencyInformation);
  w.u8(c.frequency.hopping ? 0x80 : 0x00);
  for (const HopTable& h : c.frequency.hop_tables) {
    const std::size_t p = w.beginTlv(param::kFrequencyHopTable);
    w.u8(h.id);
    w.u8(0);
    w.u16(static_cast<std::uint16_t>(h.frequencies_khz.size()));
    for (std::uint32_t f : h.frequencies_khz) w.u32(f);
    w.endTlv(p);
  }
  if (!c.frequency.hopping) {
    const std::size_t p = w.beginTlv(param::kFixedFrequencyTable);
    w.u16(static_cast<std::uint16_t>(c.frequency.fixed_khz.size()));
    for (std::uint32_t f : c.frequency.fixed_khz) w.u32(f);
    w.endTlv(p);
  }
  w.endTlv(fi);
  // C1G2UHFRFModeTable with one mode (M = 4, Miller; Tari 25 us): readers list at least one.
  const std::size_t mt = w.beginTlv(328);
  const std::size_t me = w.beginTlv(329);
  w.u32(0);       // ModeIdentifier
  w.u8(0x00);     // DR 8, not EPC HAG T&C conformant
  w.u8(3);        // M = 4
  w.u8(2);        // forward link PR-ASK
  w.u8(2);        // spectral mask: multi-interrogator
  w.u32(160000);  // BDR bps
  w.u32(1500);    // PIE x1000
  w.u32(25000);   // MinTari ns
  w.u32(25000);   // MaxTari ns
  w.u32(0);       // StepTari
  w.endTlv(me);
  w.endTlv(mt);
  w.endTlv(band);
  w.endTlv(reg);
  const std::size_t c1g2 = w.beginTlv(327);  // C1G2LLRPCapabilities
  w.u8(0x00);
  w.u16(0);
  w.endTlv(c1g2);
  return encodeMessage(msg::kGetReaderCapabilitiesResponse, id, w.data());
}

void encodeTagReport(ByteWriter& w, const TagReport& t) {
  const std::size_t p = w.beginTlv(param::kTagReportData);
  if (t.epc_bits == 96 && t.epc.size() == 12) {
    w.tv(param::kEpc96);
    w.bytes(t.epc);
  } else {
    const std::size_t e = w.beginTlv(param::kEpcData);
    w.u16(t.epc_bits);
    w.bytes(t.epc);
    w.endTlv(e);
  }
  if (t.rospec_id != 0) { w.tv(param::kRoSpecId); w.u32(t.rospec_id); }
  if (t.spec_index != 0) { w.tv(param::kSpecIndex); w.u16(t.spec_index); }
  if (t.antenna_id != 0) { w.tv(param::kAntennaId); w.u16(t.antenna_id); }
  if (t.has_peak_rssi) { w.tv(param::kPeakRssi); w.s8(t.peak_rssi_dbm); }
  if (t.channel_index != 0) { w.tv(param::kChannelIndex); w.u16(t.channel_index); }
  if (t.has_first_seen_utc) { w.tv(param::kFirstSeenTimestampUtc); w.u64(t.first_seen_utc_us); }
  if (t.has_first_seen_uptime) { w.tv(param::kFirstSeenTimestampUptime); w.u64(t.first_seen_uptime_us); }
  if (t.has_last_seen_utc) { w.tv(param::kLastSeenTimestampUtc); w.u64(t.last_seen_utc_us); }
  if (t.seen_count != 0) { w.tv(param::kTagSeenCount); w.u16(t.seen_count); }
  if (t.has_impinj_phase) {
    const std::size_t c = w.beginCustom(kImpinjVendor, param::kImpinjRfPhaseAngle);
    w.u16(t.impinj_phase);
    w.endTlv(c);
  }
  if (t.has_impinj_rssi) {
    const std::size_t c = w.beginCustom(kImpinjVendor, param::kImpinjPeakRssi);
    w.s16(t.impinj_rssi_dbm100);
    w.endTlv(c);
  }
  w.endTlv(p);
}

std::vector<std::uint8_t> encodeRoAccessReport(std::uint32_t id, const RoAccessReport& r) {
  ByteWriter w;
  for (const TagReport& t : r.tags) encodeTagReport(w, t);
  return encodeMessage(msg::kRoAccessReport, id, w.data());
}

std::vector<std::uint8_t> encodeImpinjEnableExtensionsResponse(std::uint32_t id, const LlrpStatus& s) {
  ByteWriter w;
  w.u32(kImpinjVendor);
  w.u8(msg::kImpinjEnableExtensionsResponse);
  encodeLlrpStatus(w, s);
  return encodeMessage(msg::kCustomMessage, id, w.data());
}

}  // namespace rfid_llrp
