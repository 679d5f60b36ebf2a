// What the client asks the reader for, decided from the reader's capabilities.
#include "rfid_llrp/LlrpClient.h"
#include "rfid_llrp/LlrpTypes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rfid_llrp;

TEST(LlrpClient, ChoosesTheNearestPowerOrTheHighest) {
  const std::vector<TransmitPowerEntry> table = {{1, 1000}, {2, 1025}, {3, 3000}, {4, 3150}};
  double chosen = 0.0;
  EXPECT_EQ(LlrpClient::choosePowerIndex(table, 30.0, chosen), 3);
  EXPECT_DOUBLE_EQ(chosen, 30.0);
  EXPECT_EQ(LlrpClient::choosePowerIndex(table, 10.2, chosen), 2);
  EXPECT_EQ(LlrpClient::choosePowerIndex(table, std::nan(""), chosen), 4);
  EXPECT_DOUBLE_EQ(chosen, 31.5);
  EXPECT_EQ(LlrpClient::choosePowerIndex({}, 30.0, chosen), 0);
  EXPECT_TRUE(std::isnan(chosen));
}

TEST(LlrpClient, OneAiSpecPerRoundOverTheConfiguredAntennas) {
  LlrpClientConfig c;
  c.antennas = {2, 1};
  c.round_duration_s = 0.25;
  c.tx_power_dbm = 30.0;
  c.session = 2;
  LlrpClient client(c, {}, [] { return 0.0; });
  ReaderCapabilities caps;
  caps.transmit_power = {{1, 2000}, {2, 3000}};
  caps.frequency.hopping = true;
  caps.frequency.hop_tables = {{7, {902750}}};
  double tx = 0.0;
  const RoSpecDefinition s = client.roSpec(caps, true, tx);
  EXPECT_DOUBLE_EQ(tx, 30.0);
  EXPECT_EQ(s.start_trigger, 0);
  EXPECT_EQ(s.stop_trigger, 0);
  ASSERT_EQ(s.aispecs.size(), 1u);
  EXPECT_EQ(s.aispecs[0].antennas, (std::vector<std::uint16_t>{2, 1}));
  EXPECT_EQ(s.aispecs[0].stop_trigger, 1);
  EXPECT_EQ(s.aispecs[0].duration_ms, 250u);
  ASSERT_EQ(s.aispecs[0].settings.size(), 2u);
  EXPECT_EQ(s.aispecs[0].settings[0].tx_power_index, 2);
  EXPECT_EQ(s.aispecs[0].settings[0].hop_table_id, 7);
  EXPECT_EQ(s.aispecs[0].settings[0].session, 2);
  EXPECT_EQ(s.aispecs[0].settings[0].impinj_search_mode, 2);
  EXPECT_EQ(s.report.trigger, 1);  // a report at the end of every AISpec
  EXPECT_TRUE(s.report.impinj_phase);
  const ReaderConfig rc = client.readerConfig(false);
  EXPECT_TRUE(rc.reset_to_factory_default);
  EXPECT_EQ(rc.keepalive_ms, 5000u);
  EXPECT_FALSE(rc.report.impinj_selector);
  bool aispec_events = false;
  for (const auto& e : rc.events) aispec_events = aispec_events || (e.first == event::kAiSpec && e.second);
  EXPECT_TRUE(aispec_events);
}
