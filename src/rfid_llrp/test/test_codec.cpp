// The codec against byte strings assembled by hand from the field layouts of the LLRP 1.0.1 standard
// (header Sect. 4.1, parameter encoding Sect. 4.2, the message and parameter tables) and of Impinj's
// extensions; each byte is commented with the field it encodes. None of them came from an encoder.
#include "rfid_llrp/ClientMessages.h"
#include "rfid_llrp/LlrpTypes.h"
#include "rfid_llrp/Message.h"
#include "rfid_llrp/ReaderMessages.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rfid_llrp;

namespace {

std::vector<std::uint8_t> hex(const std::string& text) {
  // Pairs of hex digits; spaces are only for the eye (adjacent string literals join without one).
  std::string digits;
  for (char c : text) {
    if (c != ' ') digits.push_back(c);
  }
  std::vector<std::uint8_t> out;
  for (std::size_t i = 0; i + 1 < digits.size(); i += 2) {
    out.push_back(static_cast<std::uint8_t>(std::stoul(digits.substr(i, 2), nullptr, 16)));
  }
  return out;
}

Message decode(const std::vector<std::uint8_t>& b) { return decodeMessage(b.data(), b.size()); }

}  // namespace

TEST(Header, KeepaliveAckEchoesIdAndPacksVersionAndType) {
  // 3 reserved bits 0, version 1 (001), type 72 (0001001000): 000 001 0001001000 = 0x0448; length 10; ID.
  EXPECT_EQ(encodeEmpty(msg::kKeepaliveAck, 0x12345678), hex("04 48  00 00 00 0A  12 34 56 78"));
}

TEST(Header, GetReaderCapabilitiesAll) {
  // type 1 -> 0x0401, length 11, ID 1, RequestedData 0 (all).
  EXPECT_EQ(encodeGetReaderCapabilities(1, 0), hex("04 01  00 00 00 0B  00 00 00 01  00"));
}

TEST(Header, DecodesVersionTypeIdAndRejectsAWrongLength) {
  // Reserved bits set (0xE0) are ignored; version 2 is reported as such.
  const Message m = decode(hex("E8 3E  00 00 00 0A  00 00 00 2A"));
  EXPECT_EQ(m.version, 2);
  EXPECT_EQ(m.type, msg::kKeepalive);
  EXPECT_EQ(m.id, 42u);
  EXPECT_TRUE(m.body.empty());
  EXPECT_THROW(decode(hex("04 3E  00 00 00 0B  00 00 00 2A")), DecodeError);  // says 11, has 10
  EXPECT_THROW(decode(hex("04 3E  00 00 00")), DecodeError);                  // truncated header
}

TEST(Framer, SplitsAStreamAndWaitsForTheRest) {
  const auto a = hex("04 3E 00 00 00 0A 00 00 00 01");
  const auto b = hex("04 3E 00 00 00 0A 00 00 00 02");
  std::vector<std::uint8_t> stream = a;
  stream.insert(stream.end(), b.begin(), b.begin() + 4);
  MessageFramer f;
  f.append(stream.data(), stream.size());
  Message m;
  ASSERT_TRUE(f.next(m));
  EXPECT_EQ(m.id, 1u);
  EXPECT_FALSE(f.next(m));
  f.append(b.data() + 4, b.size() - 4);
  ASSERT_TRUE(f.next(m));
  EXPECT_EQ(m.id, 2u);
  EXPECT_FALSE(f.next(m));
  EXPECT_EQ(f.buffered(), 0u);
}

TEST(Framer, RefusesALengthBelowTheHeader) {
  const auto bad = hex("04 3E 00 00 00 09 00 00 00 01");
  MessageFramer f;
  f.append(bad.data(), bad.size());
  Message m;
  EXPECT_THROW(f.next(m), DecodeError);
  const auto huge = hex("04 3E FF FF FF FF 00 00 00 01");
  MessageFramer g;
  g.append(huge.data(), huge.size());
  EXPECT_THROW(g.next(m), DecodeError);
}

TEST(ReaderEvent, ConnectionAttemptSuccess) {
  const auto b = hex(
      "04 3F  00 00 00 20  00 00 00 00"        // READER_EVENT_NOTIFICATION (63), length 32, ID 0
      "00 F6 00 16"                            // ReaderEventNotificationData (246), length 22
      "00 80 00 0C 00 05 E0 F1 A2 B3 C4 D5"    //   UTCTimestamp (128), 12: microseconds
      "01 00 00 06 00 00");                    //   ConnectionAttemptEvent (256), 6: status 0 = success
  const ReaderEvent e = decodeReaderEvent(decode(b));
  EXPECT_EQ(e.connection_attempt, 0);
  EXPECT_TRUE(e.utc);
  EXPECT_EQ(e.timestamp_us, 0x0005E0F1A2B3C4D5ull);
  EXPECT_EQ(e.aispec_event, -1);
  EXPECT_EQ(e.rospec_event, -1);
}

TEST(ReaderEvent, AiSpecEndWithUptimeAndAnUnknownEventSkipped) {
  const auto b = hex(
      "04 3F  00 00 00 32  00 00 00 07"        // length 50
      "00 F6 00 28"                            // ReaderEventNotificationData, 40
      "00 81 00 0C 00 00 00 00 00 0F 42 40"    //   Uptime (129): 1,000,000 us
      "01 F3 00 06 AA BB"                      //   type 499 (not defined): skipped by its length
      "00 FE 00 0B 00 00 00 00 05 00 01"       //   AISpecEvent (254), 11: end (0), ROSpecID 5, SpecIndex 1
      "00 FF 00 07 01 00 03");                 //   AntennaEvent (255), 7: connected (1), antenna 3
  const ReaderEvent e = decodeReaderEvent(decode(b));
  EXPECT_FALSE(e.utc);
  EXPECT_EQ(e.timestamp_us, 1000000u);
  EXPECT_EQ(e.aispec_event, 0);
  EXPECT_EQ(e.rospec_id, 5u);
  EXPECT_EQ(e.aispec_index, 1);
  EXPECT_EQ(e.antenna_event, 1);
  EXPECT_EQ(e.antenna_id, 3);
}

TEST(ReaderEvent, RefusesAParameterLongerThanItsParent) {
  const auto b = hex(
      "04 3F  00 00 00 1A  00 00 00 00"
      "00 F6 00 10"
      "00 80 00 0C 00 00 00 00 00 00 00 01"
      "");
  // A correct one first (16 bytes of data), then the same with the timestamp claiming 13 bytes.
  EXPECT_NO_THROW(decodeReaderEvent(decode(b)));
  auto bad = b;
  bad[17] = 0x0D;
  EXPECT_THROW(decodeReaderEvent(decode(bad)), DecodeError);
  auto tiny = b;
  tiny[17] = 0x03;  // a TLV length below its own 4-byte header
  EXPECT_THROW(decodeReaderEvent(decode(tiny)), DecodeError);
}

TEST(Status, ResponseWithDescriptionAndNestedErrors) {
  const auto b = hex(
      "04 1E  00 00 00 2D  00 00 00 09"        // ADD_ROSPEC_RESPONSE (30), length 45, ID 9
      "01 1F 00 23"                            // LLRPStatus (287), 35
      "01 2D"                                  //   StatusCode 301 = A_OutOfRange
      "00 0B 62 61 64 20 61 6E 74 65 6E 6E 61" //   ErrorDescription "bad antenna"
      "01 21 00 10 00 B7 01 2D"                //   ParameterError (289), 16: parameter 183 (AISpec), 301
      "01 20 00 08 00 01 01 2D");              //     FieldError (288), 8: field 1, 301
  const Message m = decode(b);
  EXPECT_EQ(m.id, 9u);
  const LlrpStatus s = decodeStatusResponse(m);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.code, 301);
  EXPECT_EQ(s.description, "bad antenna");
  EXPECT_NE(s.where.find("parameter 183"), std::string::npos);
  EXPECT_NE(s.where.find("field 1"), std::string::npos);
  EXPECT_NE(s.text().find("A_OutOfRange (301): bad antenna"), std::string::npos);
  // The description claims 12 bytes: it runs into the ParameterError and past the parameter's end.
  auto bad = b;
  bad[17] = 0x20;
  EXPECT_THROW(decodeStatusResponse(decode(bad)), DecodeError);
}

TEST(Status, Success) {
  const auto b = hex("04 0D 00 00 00 12 00 00 00 03  01 1F 00 08 00 00 00 00");  // SET_READER_CONFIG_RESPONSE
  EXPECT_TRUE(decodeStatusResponse(decode(b)).ok());
}

TEST(Capabilities, AntennasPowerTableAndFixedFrequencies) {
  const auto b = hex(
      "04 0B  00 00 00 70  00 00 00 02"        // GET_READER_CAPABILITIES_RESPONSE (11), length 112
      "01 1F 00 08 00 00 00 00"                // LLRPStatus: success, no description
      "00 89 00 27"                            // GeneralDeviceCapabilities (137), 39
      "00 04 40 00"                            //   4 antennas; CanSetAntennaProperties 0, HasUTCClock 1
      "00 00 65 1A 00 00 00 01"                //   manufacturer 25882 (Impinj), model 1
      "00 03 35 2E 30"                         //   firmware "5.0"
      "00 8C 00 09 00 01 00 01 01"             //   PerAntennaAirProtocol (140): antenna 1, 1 protocol: C1G2
      "00 8C 00 09 00 02 00 01 01"             //   antenna 2
      "00 8F 00 37 01 14 00 02"                // RegulatoryCapabilities (143), 55: country 276, ETSI (2)
      "00 90 00 2F"                            //   UHFBandCapabilities (144), 47
      "00 91 00 08 00 01 0A 28"                //     TransmitPowerLevelTableEntry (145): 1 -> 26.00 dBm
      "00 91 00 08 00 02 0B B8"                //     2 -> 30.00 dBm
      "00 92 00 1B 00"                         //     FrequencyInformation (146), 27: not hopping
      "00 94 00 16 00 04"                      //       FixedFrequencyTable (148), 22: 4 frequencies (kHz)
      "00 0D 35 A4 00 0D 37 FC 00 0D 3A 54 00 0D 3C AC");
  const ReaderCapabilities c = decodeCapabilities(decode(b));
  EXPECT_TRUE(c.status.ok());
  EXPECT_EQ(c.max_antennas, 4);
  EXPECT_TRUE(c.has_utc_clock);
  EXPECT_EQ(c.manufacturer, kImpinjVendor);
  EXPECT_EQ(c.firmware, "5.0");
  EXPECT_EQ(c.antennas, (std::vector<std::uint16_t>{1, 2}));
  EXPECT_EQ(c.country_code, 276);
  ASSERT_EQ(c.transmit_power.size(), 2u);
  EXPECT_EQ(c.transmit_power[1].index, 2);
  EXPECT_EQ(c.transmit_power[1].dbm100, 3000);
  EXPECT_FALSE(c.frequency.hopping);
  EXPECT_EQ(c.frequency.fixed_khz, (std::vector<std::uint32_t>{865700, 866300, 866900, 867500}));
  EXPECT_DOUBLE_EQ(c.frequency.frequencyHz(1, 1), 865.7e6);
  EXPECT_DOUBLE_EQ(c.frequency.frequencyHz(4, 1), 867.5e6);
  EXPECT_EQ(c.frequency.frequencyHz(5, 1), 0.0);  // beyond the table: unknown
  EXPECT_EQ(c.frequency.frequencyHz(0, 1), 0.0);  // not reported
}

TEST(Capabilities, HopTable) {
  const auto b = hex(
      "04 0B  00 00 00 37  00 00 00 02"        // length 55
      "01 1F 00 08 00 00 00 00"
      "00 8F 00 25 00 00 00 01"                // RegulatoryCapabilities, 37: FCC part 15 (1)
      "00 90 00 1D"                            //   UHFBandCapabilities, 29
      "00 92 00 19 80"                         //     FrequencyInformation, 25: hopping
      "00 93 00 14 03 00 00 03"                //       FrequencyHopTable (147), 20: ID 3, 3 hops
      "00 0D C4 74 00 0D E2 6C 00 0D D2 98");  //         902.260, 909.932, 905.880 MHz (hop order)
  const ReaderCapabilities c = decodeCapabilities(decode(b));
  ASSERT_TRUE(c.frequency.hopping);
  ASSERT_EQ(c.frequency.hop_tables.size(), 1u);
  EXPECT_EQ(c.frequency.hop_tables[0].id, 3);
  EXPECT_DOUBLE_EQ(c.frequency.frequencyHz(2, 3), 909.932e6);
  // NumHops larger than the parameter holds.
  auto bad = b;
  bad[42] = 0x04;
  EXPECT_THROW(decodeCapabilities(decode(bad)), DecodeError);
}

TEST(Report, Epc96WithImpinjPhaseAndRssiAndEpcData) {
  const auto b = hex(
      "04 3D  00 00 00 63  00 00 00 00"        // RO_ACCESS_REPORT (61), length 99
      "00 F0 00 44"                            // TagReportData (240), 68
      "8D E2 00 34 11 00 00 00 00 00 00 00 01" //   EPC-96 (TV 13)
      "81 00 02"                               //   AntennaID (TV 1): 2
      "86 C4"                                  //   PeakRSSI (TV 6): -60 dBm
      "87 00 03"                               //   ChannelIndex (TV 7): 3
      "82 00 00 00 00 3B 9A CA 00"             //   FirstSeenTimestampUTC (TV 2): 1e9 us
      "03 FF 00 0E 00 00 65 1A 00 00 00 38 04 00"  // Custom: Impinj RFPhaseAngle (56): 1024 = pi/2
      "03 FF 00 0E 00 00 65 1A 00 00 00 39 E8 90"  // Custom: Impinj PeakRSSI (57): -6000 = -60.00 dBm
      "01 F4 00 06 AB CD"                      //   type 500 (unknown): skipped
      "00 F0 00 15"                            // TagReportData, 21
      "00 F1 00 0E 00 40 E2 00 34 11 00 00 00 01"  // EPCData (241): 64 bits
      "81 00 01");                             //   AntennaID 1
  const RoAccessReport r = decodeRoAccessReport(decode(b));
  ASSERT_EQ(r.tags.size(), 2u);
  const TagReport& t = r.tags[0];
  EXPECT_EQ(epcHex(t.epc), "E20034110000000000000001");
  EXPECT_EQ(t.epc_bits, 96);
  EXPECT_EQ(t.antenna_id, 2);
  EXPECT_TRUE(t.has_peak_rssi);
  EXPECT_EQ(t.peak_rssi_dbm, -60);
  EXPECT_EQ(t.channel_index, 3);
  EXPECT_TRUE(t.has_first_seen_utc);
  EXPECT_EQ(t.first_seen_utc_us, 1000000000u);
  EXPECT_TRUE(t.has_impinj_phase);
  EXPECT_EQ(t.impinj_phase, 1024);
  EXPECT_DOUBLE_EQ(impinjPhaseToRad(t.impinj_phase), M_PI / 2.0);
  EXPECT_EQ(t.impinj_rssi_dbm100, -6000);
  EXPECT_EQ(epcHex(r.tags[1].epc), "E200341100000001");
  EXPECT_EQ(r.tags[1].epc_bits, 64);
  EXPECT_EQ(r.tags[1].antenna_id, 1);
  EXPECT_FALSE(r.tags[1].has_peak_rssi);
  EXPECT_FALSE(r.tags[1].has_impinj_phase);
}

TEST(Report, RefusesBrokenTags) {
  // EPCData claiming 72 bits with 8 bytes.
  const auto epc = hex("04 3D 00 00 00 1C 00 00 00 00  00 F0 00 12  00 F1 00 0E 00 48 E2 00 34 11 00 00 00 01");
  EXPECT_THROW(decodeRoAccessReport(decode(epc)), DecodeError);
  // A TV type the standard does not define (TV 100): its size is unknown.
  const auto tv = hex("04 3D 00 00 00 1E 00 00 00 00  00 F0 00 14  8D 00 00 00 00 00 00 00 00 00 00 00 01 E4 00 00");
  EXPECT_THROW(decodeRoAccessReport(decode(tv)), DecodeError);
  // A TagReportData without an EPC.
  const auto none = hex("04 3D 00 00 00 11 00 00 00 00  00 F0 00 07  81 00 01");
  EXPECT_THROW(decodeRoAccessReport(decode(none)), DecodeError);
  // EPC-96 cut short by the parameter's length.
  const auto cut = hex("04 3D 00 00 00 19 00 00 00 00  00 F0 00 0F  8D 00 00 00 00 00 00 00 00 00 00");
  EXPECT_THROW(decodeRoAccessReport(decode(cut)), DecodeError);
  // Impinj phase outside 0..4095.
  const auto phase = hex("04 3D 00 00 00 29 00 00 00 00  00 F0 00 1F  8D 00 00 00 00 00 00 00 00 00 00 00 01"
                         "03 FF 00 0E 00 00 65 1A 00 00 00 38 10 00");
  EXPECT_THROW(decodeRoAccessReport(decode(phase)), DecodeError);
}

TEST(ImpinjExtensions, RequestAndResponse) {
  // CUSTOM_MESSAGE (1023 -> 0x07FF with version 1), length 19, vendor 25882, subtype 21, 32 reserved bits.
  EXPECT_EQ(encodeImpinjEnableExtensions(5), hex("07 FF 00 00 00 13 00 00 00 05  00 00 65 1A 15 00 00 00 00"));
  const auto resp = hex("07 FF 00 00 00 17 00 00 00 05  00 00 65 1A 16  01 1F 00 08 00 00 00 00");
  LlrpStatus s;
  s.code = 99;
  ASSERT_TRUE(decodeImpinjEnableExtensionsResponse(decode(resp), s));
  EXPECT_TRUE(s.ok());
}

TEST(Encoders, SetReaderConfigResetAndKeepalive) {
  ReaderConfig c;
  c.reset_to_factory_default = true;
  c.has_keepalive = true;
  c.keepalive_ms = 5000;
  EXPECT_EQ(encodeSetReaderConfig(7, c), hex(
      "04 03  00 00 00 14  00 00 00 07"        // SET_READER_CONFIG (3), length 20
      "80"                                     // ResetToFactoryDefault 1, 7 reserved bits
      "00 DC 00 09 01 00 00 13 88"));          // KeepaliveSpec (220): periodic (1), 5000 ms
}

TEST(Encoders, ReportSpecWithImpinjSelector) {
  ReaderConfig c;
  c.has_report = true;
  c.report.trigger = 1;
  c.report.n = 0;
  c.report.content = content::kAntennaId | content::kPeakRssi;
  c.report.impinj_selector = true;
  c.report.impinj_phase = true;
  c.report.impinj_peak_rssi = true;
  EXPECT_EQ(encodeSetReaderConfig(8, c), hex(
      "04 03  00 00 00 40  00 00 00 08"        // length 64
      "00"                                     // no reset
      "00 ED 00 35 01 00 00"                   // ROReportSpec (237), 53: upon N or end of AISpec, N = 0
      "00 EE 00 06 14 00"                      //   TagReportContentSelector (238): AntennaID + PeakRSSI
      "03 FF 00 28 00 00 65 1A 00 00 00 32"    //   Custom ImpinjTagReportContentSelector (50), 40
      "03 FF 00 0E 00 00 65 1A 00 00 00 34 00 01"    // ImpinjEnableRFPhaseAngle (52): enabled
      "03 FF 00 0E 00 00 65 1A 00 00 00 35 00 01")); // ImpinjEnablePeakRSSI (53): enabled
}

TEST(Encoders, AddRoSpecOneAiSpec) {
  RoSpecDefinition s;
  s.id = 1;
  s.start_trigger = 0;  // null: START_ROSPEC starts it
  s.stop_trigger = 0;
  AiSpec a;
  a.antennas = {1, 2};
  a.stop_trigger = 1;
  a.duration_ms = 500;
  AntennaSetting as;
  as.antenna = 1;
  as.has_transmitter = true;
  as.hop_table_id = 1;
  as.channel_index = 1;
  as.tx_power_index = 81;
  as.session = 1;
  as.tag_population = 32;
  a.settings.push_back(as);
  s.aispecs.push_back(a);
  const auto expected = hex(
      "04 14  00 00 00 60  00 00 00 03"        // ADD_ROSPEC (20), length 96
      "00 B1 00 56 00 00 00 01 00 00"          // ROSpec (177), 86: ID 1, priority 0, state disabled
      "00 B2 00 12"                            //   ROBoundarySpec (178), 18
      "00 B3 00 05 00"                         //     ROSpecStartTrigger (179): null
      "00 B6 00 09 00 00 00 00 00"             //     ROSpecStopTrigger (182): null, duration 0
      "00 B7 00 3A 00 02 00 01 00 02"          //   AISpec (183), 58: antennas 1, 2
      "00 B8 00 09 01 00 00 01 F4"             //     AISpecStopTrigger (184): duration, 500 ms
      "00 BA 00 27 00 01 01"                   //     InventoryParameterSpec (186), 39: ID 1, C1G2
      "00 DE 00 20 00 01"                      //       AntennaConfiguration (222), 32: antenna 1
      "00 E0 00 0A 00 01 00 01 00 51"          //         RFTransmitter (224): hop table 1, channel 1, power 81
      "01 4A 00 10 00"                         //         C1G2InventoryCommand (330), 16: not state aware
      "01 50 00 0B 40 00 20 00 00 00 00");     //           C1G2SingulationControl (336): session 1, 32 tags
  const auto got = encodeAddRoSpec(3, s);
  EXPECT_EQ(got, expected);
  // The simulated reader's decoder reads it back.
  const RoSpecDefinition d = decodeAddRoSpec(decode(expected));
  EXPECT_EQ(d.id, 1u);
  ASSERT_EQ(d.aispecs.size(), 1u);
  EXPECT_EQ(d.aispecs[0].antennas, (std::vector<std::uint16_t>{1, 2}));
  EXPECT_EQ(d.aispecs[0].duration_ms, 500u);
  ASSERT_EQ(d.aispecs[0].settings.size(), 1u);
  EXPECT_EQ(d.aispecs[0].settings[0].tx_power_index, 81);
  EXPECT_EQ(d.aispecs[0].settings[0].session, 1);
}

TEST(Encoders, RoSpecCommands) {
  EXPECT_EQ(encodeRoSpecCommand(msg::kStartRoSpec, 4, 1), hex("04 16 00 00 00 0E 00 00 00 04  00 00 00 01"));
  EXPECT_EQ(encodeRoSpecCommand(msg::kDeleteRoSpec, 5, 0), hex("04 15 00 00 00 0E 00 00 00 05  00 00 00 00"));
  EXPECT_EQ(encodeEmpty(msg::kCloseConnection, 6), hex("04 0E 00 00 00 0A 00 00 00 06"));
  EXPECT_EQ(encodeEmpty(msg::kEnableEventsAndReports, 7), hex("04 40 00 00 00 0A 00 00 00 07"));
}

TEST(Units, PhaseAndEpcHex) {
  EXPECT_EQ(radToImpinjPhase(0.0), 0);
  EXPECT_EQ(radToImpinjPhase(M_PI), 2048);
  EXPECT_EQ(radToImpinjPhase(2.0 * M_PI - 1e-6), 0);  // rounds to 4096 = 0
  EXPECT_EQ(radToImpinjPhase(-M_PI / 2.0), 3072);
  EXPECT_DOUBLE_EQ(impinjPhaseToRad(3072), 1.5 * M_PI);
  std::vector<std::uint8_t> b;
  EXPECT_TRUE(parseEpcHex("e2003411", b));
  EXPECT_EQ(epcHex(b), "E2003411");
  EXPECT_FALSE(parseEpcHex("E20", b));
  EXPECT_FALSE(parseEpcHex("E2G0", b));
}
