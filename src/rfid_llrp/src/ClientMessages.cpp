#include "rfid_llrp/ClientMessages.h"

#include "rfid_llrp/LlrpTypes.h"
#include "rfid_llrp/Parameter.h"

#include <string>

namespace rfid_llrp {

namespace {

void encodeReportSpec(ByteWriter& w, const ReportSpec& r) {
  const std::size_t p = w.beginTlv(param::kRoReportSpec);
  w.u8(r.trigger);
  w.u16(r.n);
  const std::size_t c = w.beginTlv(param::kTagReportContentSelector);
  w.u16(r.content);
  w.endTlv(c);
  if (r.impinj_selector) {
    const std::size_t i = w.beginCustom(kImpinjVendor, param::kImpinjTagReportContentSelector);
    const std::size_t ph = w.beginCustom(kImpinjVendor, param::kImpinjEnableRfPhaseAngle);
    w.u16(r.impinj_phase ? 1 : 0);
    w.endTlv(ph);
    const std::size_t rs = w.beginCustom(kImpinjVendor, param::kImpinjEnablePeakRssi);
    w.u16(r.impinj_peak_rssi ? 1 : 0);
    w.endTlv(rs);
    w.endTlv(i);
  }
  w.endTlv(p);
}

ReportSpec decodeReportSpec(const Parameter& p) {
  ReportSpec r;
  ByteReader b = p.reader("ROReportSpec");
  r.trigger = b.u8();
  r.n = b.u16();
  r.content = 0;
  ParameterReader sub(p, 3, "ROReportSpec");
  Parameter q;
  while (sub.next(q)) {
    if (q.tv) continue;
    if (q.type == param::kTagReportContentSelector) {
      r.content = q.reader("TagReportContentSelector").u16();
    } else if (q.isCustom(kImpinjVendor, param::kImpinjTagReportContentSelector)) {
      r.impinj_selector = true;
      ParameterReader in(q, 8, "ImpinjTagReportContentSelector");
      Parameter e;
      while (in.next(e)) {
        if (e.isCustom(kImpinjVendor, param::kImpinjEnableRfPhaseAngle)) {
          ByteReader v = e.reader("ImpinjEnableRFPhaseAngle");
          v.skip(8);
          r.impinj_phase = v.u16() == 1;
        } else if (e.isCustom(kImpinjVendor, param::kImpinjEnablePeakRssi)) {
          ByteReader v = e.reader("ImpinjEnablePeakRSSI");
          v.skip(8);
          r.impinj_peak_rssi = v.u16() == 1;
        }
      }
    }
  }
  return r;
}

void encodeAntennaSetting(ByteWriter& w, const AntennaSetting& a) {
  const std::size_t p = w.beginTlv(param::kAntennaConfiguration);
  w.u16(a.antenna);
  if (a.has_transmitter) {
    const std::size_t t = w.beginTlv(param::kRfTransmitter);
    w.u16(a.hop_table_id);
    w.u16(a.channel_index);
    w.u16(a.tx_power_index);
    w.endTlv(t);
  }
  if (a.session >= 0 || a.impinj_search_mode >= 0) {
    const std::size_t c = w.beginTlv(param::kC1G2InventoryCommand);
    w.u8(0x00);  // TagInventoryStateAware = 0
    if (a.session >= 0) {
      const std::size_t s = w.beginTlv(param::kC1G2SingulationControl);
      w.u8(static_cast<std::uint8_t>((a.session & 0x3) << 6));
      w.u16(a.tag_population);
      w.u32(a.tag_transit_ms);
      w.endTlv(s);
    }
    if (a.impinj_search_mode >= 0) {
      const std::size_t m = w.beginCustom(kImpinjVendor, param::kImpinjInventorySearchMode);
      w.u16(static_cast<std::uint16_t>(a.impinj_search_mode));
      w.endTlv(m);
    }
    w.endTlv(c);
  }
  w.endTlv(p);
}

AntennaSetting decodeAntennaSetting(const Parameter& p) {
  AntennaSetting a;
  a.antenna = p.reader("AntennaConfiguration").u16();
  ParameterReader sub(p, 2, "AntennaConfiguration");
  Parameter q;
  while (sub.next(q)) {
    if (q.tv) continue;
    if (q.type == param::kRfTransmitter) {
      ByteReader t = q.reader("RFTransmitter");
      a.has_transmitter = true;
      a.hop_table_id = t.u16();
      a.channel_index = t.u16();
      a.tx_power_index = t.u16();
    } else if (q.type == param::kC1G2InventoryCommand) {
      ParameterReader in(q, 1, "C1G2InventoryCommand");
      Parameter c;
      while (in.next(c)) {
        if (!c.tv && c.type == param::kC1G2SingulationControl) {
          ByteReader s = c.reader("C1G2SingulationControl");
          a.session = s.u8() >> 6;
          a.tag_population = s.u16();
          a.tag_transit_ms = s.u32();
        } else if (c.isCustom(kImpinjVendor, param::kImpinjInventorySearchMode)) {
          ByteReader s = c.reader("ImpinjInventorySearchMode");
          s.skip(8);
          a.impinj_search_mode = s.u16();
        }
      }
    }
  }
  return a;
}

}  // namespace

std::vector<std::uint8_t> encodeGetReaderCapabilities(std::uint32_t id, std::uint8_t requested) {
  return encodeMessage(msg::kGetReaderCapabilities, id, {requested});
}

std::vector<std::uint8_t> encodeSetReaderConfig(std::uint32_t id, const ReaderConfig& c) {
  ByteWriter w;
  w.u8(c.reset_to_factory_default ? 0x80 : 0x00);
  if (!c.events.empty()) {
    const std::size_t s = w.beginTlv(param::kReaderEventNotificationSpec);
    for (const auto& e : c.events) {
      const std::size_t p = w.beginTlv(param::kEventNotificationState);
      w.u16(e.first);
      w.u8(e.second ? 0x80 : 0x00);
      w.endTlv(p);
    }
    w.endTlv(s);
  }
  if (c.has_report) encodeReportSpec(w, c.report);
  if (c.has_keepalive) {
    const std::size_t k = w.beginTlv(param::kKeepaliveSpec);
    w.u8(c.keepalive_ms > 0 ? 1 : 0);
    w.u32(c.keepalive_ms);
    w.endTlv(k);
  }
  if (c.has_events_and_reports) {
    const std::size_t e = w.beginTlv(param::kEventsAndReports);
    w.u8(c.hold_events_and_reports ? 0x80 : 0x00);
    w.endTlv(e);
  }
  return encodeMessage(msg::kSetReaderConfig, id, w.data());
}

std::vector<std::uint8_t> encodeAddRoSpec(std::uint32_t id, const RoSpecDefinition& s) {
  ByteWriter w;
  const std::size_t r = w.beginTlv(param::kRoSpec);
  w.u32(s.id);
  w.u8(s.priority);
  w.u8(s.current_state);
  const std::size_t b = w.beginTlv(param::kRoBoundarySpec);
  const std::size_t st = w.beginTlv(param::kRoSpecStartTrigger);
  w.u8(s.start_trigger);
  if (s.start_trigger == 2) {
    const std::size_t pt = w.beginTlv(param::kPeriodicTriggerValue);
    w.u32(s.period_offset_ms);
    w.u32(s.period_ms);
    w.endTlv(pt);
  }
  w.endTlv(st);
  const std::size_t sp = w.beginTlv(param::kRoSpecStopTrigger);
  w.u8(s.stop_trigger);
  w.u32(s.stop_duration_ms);
  w.endTlv(sp);
  w.endTlv(b);
  for (const AiSpec& a : s.aispecs) {
    const std::size_t ai = w.beginTlv(param::kAiSpec);
    w.u16(static_cast<std::uint16_t>(a.antennas.size()));
    for (std::uint16_t id16 : a.antennas) w.u16(id16);
    const std::size_t t = w.beginTlv(param::kAiSpecStopTrigger);
    w.u8(a.stop_trigger);
    w.u32(a.duration_ms);
    w.endTlv(t);
    const std::size_t ip = w.beginTlv(param::kInventoryParameterSpec);
    w.u16(a.inventory_spec_id);
    w.u8(a.protocol);
    for (const AntennaSetting& as : a.settings) encodeAntennaSetting(w, as);
    w.endTlv(ip);
    w.endTlv(ai);
  }
  if (s.has_report) encodeReportSpec(w, s.report);
  w.endTlv(r);
  return encodeMessage(msg::kAddRoSpec, id, w.data());
}

std::vector<std::uint8_t> encodeRoSpecCommand(std::uint16_t type, std::uint32_t id, std::uint32_t rospec_id) {
  ByteWriter w;
  w.u32(rospec_id);
  return encodeMessage(type, id, w.data());
}

std::vector<std::uint8_t> encodeEmpty(std::uint16_t type, std::uint32_t id) { return encodeMessage(type, id, {}); }

std::vector<std::uint8_t> encodeImpinjEnableExtensions(std::uint32_t id) {
  ByteWriter w;
  w.u32(kImpinjVendor);
  w.u8(msg::kImpinjEnableExtensions);
  w.u32(0);  // reserved
  return encodeMessage(msg::kCustomMessage, id, w.data());
}

ReaderConfig decodeSetReaderConfig(const Message& m) {
  if (m.type != msg::kSetReaderConfig) throw DecodeError("SET_READER_CONFIG expected");
  ByteReader head(m.body.data(), m.body.size(), "SET_READER_CONFIG");
  ReaderConfig c;
  c.reset_to_factory_default = (head.u8() & 0x80) != 0;
  ParameterReader r(m.body.data() + 1, m.body.size() - 1, "SET_READER_CONFIG");
  Parameter p;
  while (r.next(p)) {
    if (p.tv) continue;
    if (p.type == param::kReaderEventNotificationSpec) {
      ParameterReader s(p, "ReaderEventNotificationSpec");
      Parameter e;
      while (s.next(e)) {
        if (e.tv || e.type != param::kEventNotificationState) continue;
        ByteReader b = e.reader("EventNotificationState");
        const std::uint16_t type = b.u16();
        c.events.emplace_back(type, (b.u8() & 0x80) != 0);
      }
    } else if (p.type == param::kRoReportSpec) {
      c.has_report = true;
      c.report = decodeReportSpec(p);
    } else if (p.type == param::kKeepaliveSpec) {
      ByteReader b = p.reader("KeepaliveSpec");
      c.has_keepalive = true;
      const std::uint8_t type = b.u8();
      c.keepalive_ms = b.u32();
      if (type == 0) c.keepalive_ms = 0;
    } else if (p.type == param::kEventsAndReports) {
      c.has_events_and_reports = true;
      c.hold_events_and_reports = (p.reader("EventsAndReports").u8() & 0x80) != 0;
    }
  }
  return c;
}

RoSpecDefinition decodeAddRoSpec(const Message& m) {
  if (m.type != msg::kAddRoSpec) throw DecodeError("ADD_ROSPEC expected");
  ParameterReader top(m.body.data(), m.body.size(), "ADD_ROSPEC");
  Parameter rp;
  if (!top.next(rp) || rp.tv || rp.type != param::kRoSpec) throw DecodeError("ADD_ROSPEC: no ROSpec");
  RoSpecDefinition s;
  ByteReader b = rp.reader("ROSpec");
  s.id = b.u32();
  s.priority = b.u8();
  s.current_state = b.u8();
  ParameterReader r(rp, 6, "ROSpec");
  Parameter p;
  bool boundary = false;
  while (r.next(p)) {
    if (p.tv) continue;
    if (p.type == param::kRoBoundarySpec) {
      boundary = true;
      ParameterReader bs(p, "ROBoundarySpec");
      Parameter q;
      while (bs.next(q)) {
        if (q.tv) continue;
        if (q.type == param::kRoSpecStartTrigger) {
          s.start_trigger = q.reader("ROSpecStartTrigger").u8();
          ParameterReader st(q, 1, "ROSpecStartTrigger");
          Parameter t;
          while (st.next(t)) {
            if (!t.tv && t.type == param::kPeriodicTriggerValue) {
              ByteReader v = t.reader("PeriodicTriggerValue");
              s.period_offset_ms = v.u32();
              s.period_ms = v.u32();
            }
          }
        } else if (q.type == param::kRoSpecStopTrigger) {
          ByteReader v = q.reader("ROSpecStopTrigger");
          s.stop_trigger = v.u8();
          s.stop_duration_ms = v.u32();
        }
      }
    } else if (p.type == param::kAiSpec) {
      AiSpec a;
      ByteReader v = p.reader("AISpec");
      const std::uint16_t n = v.u16();
      if (std::size_t(n) * 2 > v.remaining()) throw DecodeError("AISpec: AntennaCount " + std::to_string(n) + " exceeds the parameter");
      for (std::uint16_t i = 0; i < n; ++i) a.antennas.push_back(v.u16());
      ParameterReader ai(p, v.position(), "AISpec");
      Parameter q;
      bool inventory = false;
      while (ai.next(q)) {
        if (q.tv) continue;
        if (q.type == param::kAiSpecStopTrigger) {
          ByteReader t = q.reader("AISpecStopTrigger");
          a.stop_trigger = t.u8();
          a.duration_ms = t.u32();
        } else if (q.type == param::kInventoryParameterSpec) {
          inventory = true;
          ByteReader t = q.reader("InventoryParameterSpec");
          a.inventory_spec_id = t.u16();
          a.protocol = t.u8();
          ParameterReader ip(q, 3, "InventoryParameterSpec");
          Parameter c;
          while (ip.next(c)) {
            if (!c.tv && c.type == param::kAntennaConfiguration) a.settings.push_back(decodeAntennaSetting(c));
          }
        }
      }
      if (!inventory) throw DecodeError("AISpec: no InventoryParameterSpec");
      s.aispecs.push_back(std::move(a));
    } else if (p.type == param::kRoReportSpec) {
      s.has_report = true;
      s.report = decodeReportSpec(p);
    }
  }
  if (!boundary) throw DecodeError("ROSpec: no ROBoundarySpec");
  return s;
}

std::uint32_t decodeRoSpecCommand(const Message& m) {
  ByteReader r(m.body.data(), m.body.size(), "ROSPEC command");
  return r.u32();
}

bool customMessageKind(const Message& m, std::uint32_t& vendor, std::uint8_t& subtype) {
  if (m.body.size() < 5) return false;
  ByteReader r(m.body.data(), m.body.size(), "CUSTOM_MESSAGE");
  vendor = r.u32();
  subtype = r.u8();
  return true;
}

}  // namespace rfid_llrp
