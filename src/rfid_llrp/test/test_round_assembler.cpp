// Rounds from reports and AISpec end events, in both orders the standard allows.
#include "rfid_llrp/RoundAssembler.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rfid_llrp;

namespace {
TagReport tag(std::uint8_t last, std::uint16_t antenna, std::uint64_t first_seen_us) {
  TagReport t;
  t.epc = {0xE2, 0x00, last};
  t.epc_bits = 24;
  t.antenna_id = antenna;
  t.has_first_seen_utc = true;
  t.first_seen_utc_us = first_seen_us;
  t.has_peak_rssi = true;
  t.peak_rssi_dbm = -61;
  t.channel_index = 2;
  return t;
}
FrequencyInformation etsi() {
  FrequencyInformation f;
  f.fixed_khz = {865700, 866300, 866900, 867500};
  return f;
}
}  // namespace

TEST(RoundRead, UnitsAndImpinjPrecedence) {
  TagReport t = tag(1, 2, 5);
  RoundRead r = toRoundRead(t, etsi(), 1);
  EXPECT_EQ(r.epc, "E20001");
  EXPECT_DOUBLE_EQ(r.rssi_dbm, -61.0);
  EXPECT_TRUE(std::isnan(r.phase_rad));
  EXPECT_DOUBLE_EQ(r.frequency_hz, 866.3e6);
  t.has_impinj_rssi = true;
  t.impinj_rssi_dbm100 = -6125;
  t.has_impinj_phase = true;
  t.impinj_phase = 2048;
  r = toRoundRead(t, etsi(), 1);
  EXPECT_DOUBLE_EQ(r.rssi_dbm, -61.25);  // Impinj's dBm x 100 wins over the integer PeakRSSI
  EXPECT_DOUBLE_EQ(r.phase_rad, M_PI);
}

TEST(RoundAssembler, ReportBeforeEvent) {
  RoundAssembler a(etsi(), 1, 0.3);
  std::vector<Round> out;
  a.onReport({{tag(1, 1, 100), tag(2, 2, 200)}}, 0.0, out);
  EXPECT_TRUE(out.empty());
  a.onAiSpecEnd(500, true, 0.0, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].end_us, 500u);
  EXPECT_EQ(out[0].reads.size(), 2u);
}

TEST(RoundAssembler, EventBeforeReportAndEmptyRounds) {
  RoundAssembler a(etsi(), 1, 0.3);
  std::vector<Round> out;
  a.onAiSpecEnd(500, true, 10.0, out);       // round 1 ended; its report is still to come
  EXPECT_TRUE(out.empty());
  a.onReport({{tag(1, 1, 400)}}, 10.01, out);  // seen before 500: round 1's
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].reads.size(), 1u);
  a.onAiSpecEnd(1000, true, 10.5, out);      // round 2 ended, no report yet
  a.onReport({{tag(3, 1, 1200)}}, 10.6, out);  // seen after 1000: round 2 had none, this is round 3's
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[1].end_us, 1000u);
  EXPECT_TRUE(out[1].reads.empty());
  a.onAiSpecEnd(1500, true, 11.0, out);      // round 3 ends with its read
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[2].reads.size(), 1u);
  a.onAiSpecEnd(2000, true, 11.5, out);      // round 4: no tag at all
  a.poll(11.7, out);
  EXPECT_EQ(out.size(), 3u);                 // within the grace
  a.poll(11.85, out);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_TRUE(out[3].reads.empty());
  EXPECT_EQ(out[3].end_us, 2000u);
}

TEST(RoundAssembler, ResetDropsTheOpenRound) {
  RoundAssembler a(etsi(), 1, 0.3);
  std::vector<Round> out;
  a.onReport({{tag(1, 1, 100), tag(2, 1, 150)}}, 0.0, out);
  EXPECT_EQ(a.reset(), 2u);
  a.onAiSpecEnd(500, true, 0.0, out);
  a.poll(1.0, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(out[0].reads.empty());
}

TEST(RoundAssembler, AReaderThatReportsFirstGetsItsEmptyRoundsAtOnce) {
  RoundAssembler a(etsi(), 1, 0.3);
  std::vector<Round> out;
  a.onAiSpecEnd(500, true, 0.0, out);  // order not known yet: waits
  EXPECT_TRUE(out.empty());
  a.onReport({{tag(1, 1, 600)}}, 0.1, out);  // seen after 500: round 1 was empty, this opens round 2
  ASSERT_EQ(out.size(), 1u);
  a.onAiSpecEnd(1000, true, 0.2, out);  // round 2's reads came before its event: report first
  ASSERT_EQ(out.size(), 2u);
  a.onAiSpecEnd(1500, true, 0.3, out);  // round 3, no reads: closed at once
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[2].end_us, 1500u);
  EXPECT_TRUE(out[2].reads.empty());
}
