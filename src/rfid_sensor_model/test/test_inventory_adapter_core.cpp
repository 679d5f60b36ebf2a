#include <gtest/gtest.h>

#include <cmath>

#include "rfid_sensor_model/InventoryGrouper.h"
#include "rfid_sensor_model/MercuryReadParser.h"

using namespace rfid_sensor_model;

TEST(MercuryReadParser, ParsesARealRead) {
  MercuryRead r;
  std::string error;
  ASSERT_TRUE(parseMercuryRead("0:390000010000000000000015:-75:101:865700:342:3772555736", r, &error)) << error;
  EXPECT_EQ(r.field, 0);
  EXPECT_EQ(r.epc, "390000010000000000000015");
  EXPECT_DOUBLE_EQ(r.rssi, -75.0);
  EXPECT_NEAR(r.phase, 101.0 * M_PI / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.frequency, 865.7e6);
  EXPECT_EQ(r.reader_ms, (342ULL << 32) + 3772555736ULL);  // 1472651370968 ms: 2016-08-31, the recording's date
  ASSERT_TRUE(parseMercuryRead("1:300833b2ddd9014000000014:-58.5:-90:866300:0:5\n", r));
  EXPECT_EQ(r.epc, "300833B2DDD9014000000014");
  EXPECT_NEAR(r.phase, 270.0 * M_PI / 180.0, 1e-12);  // wrapped into [0, 2 pi)
  EXPECT_EQ(r.reader_ms, 5u);
}

TEST(MercuryReadParser, RefusesMalformedStrings) {
  MercuryRead r;
  std::string error;
  EXPECT_FALSE(parseMercuryRead("0:3900:-75:101:865700:342", r, &error));
  EXPECT_NE(error.find("expected 7"), std::string::npos) << error;
  EXPECT_FALSE(parseMercuryRead("0:39ZZ:-75:101:865700:342:1", r, &error));
  EXPECT_NE(error.find("EPC"), std::string::npos) << error;
  EXPECT_FALSE(parseMercuryRead("0:3900:loud:101:865700:342:1", r, &error));
  EXPECT_FALSE(parseMercuryRead("0:3900:-75:101:865700:-1:1", r, &error));
  EXPECT_FALSE(parseMercuryRead("0:3900:-75:101:865700:4294967296:1", r, &error));
  EXPECT_FALSE(parseMercuryRead("-1:3900:-75:101:865700:0:1", r, &error));
  EXPECT_FALSE(parseMercuryRead("0:3900:nan:101:865700:0:1", r, &error));
  EXPECT_FALSE(parseMercuryRead("", r, &error));
}

namespace {
TagReadData readAt(double t, const std::string& epc, const std::string& antenna = "rfid_antenna") {
  TagReadData d;
  d.epc = epc;
  d.antenna = antenna;
  d.stamp = t;
  d.rssi = -60.0;
  return d;
}
}  // namespace

TEST(InventoryGrouper, GroupsReadsIntoAlignedWindows) {
  InventoryGrouperParams p;
  p.window = 0.5;
  p.reader = "m6e";
  InventoryGrouper g(p);
  std::vector<InventoryRound> out;
  g.add(readAt(10.0, "A"), out);
  g.add(readAt(10.2, "B"), out);
  g.add(readAt(10.49, "A"), out);
  EXPECT_TRUE(out.empty());
  g.add(readAt(10.6, "C"), out);  // opens [10.5, 11.0): the first round is complete
  ASSERT_EQ(out.size(), 1u);
  EXPECT_DOUBLE_EQ(out[0].stamp, 10.5);
  EXPECT_EQ(out[0].reads.size(), 3u);
  EXPECT_EQ(out[0].antennas, std::vector<std::string>{"rfid_antenna"});
  EXPECT_EQ(out[0].reader, "m6e");
  EXPECT_EQ(out[0].base_frame, "base_link");
  g.add(readAt(10.4, "D"), out);  // late: joins the open round
  EXPECT_EQ(g.lateReads(), 1);
  g.add(readAt(12.1, "E"), out);  // skips [11.0, 11.5) and [11.5, 12.0): no empty rounds by default
  ASSERT_EQ(out.size(), 2u);
  EXPECT_DOUBLE_EQ(out[1].stamp, 11.0);
  EXPECT_EQ(out[1].reads.size(), 2u);
  g.advanceTo(12.49, out);
  EXPECT_EQ(out.size(), 2u);
  g.advanceTo(12.5, out);  // the clock passed the end of [12.0, 12.5)
  ASSERT_EQ(out.size(), 3u);
  EXPECT_DOUBLE_EQ(out[2].stamp, 12.5);
  EXPECT_EQ(out[2].reads[0].epc, "E");
  g.flush(out);
  EXPECT_EQ(out.size(), 3u);  // nothing open
}

TEST(InventoryGrouper, EmitsEmptyRoundsWhenAsked) {
  InventoryGrouperParams p;
  p.window = 1.0;
  p.emit_empty_rounds = true;
  p.max_empty_rounds = 2;
  InventoryGrouper g(p);
  std::vector<InventoryRound> out;
  g.add(readAt(0.0, "A"), out);
  g.advanceTo(3.0, out);  // [0,1) with A, then empty [1,2) and [2,3)
  ASSERT_EQ(out.size(), 3u);
  EXPECT_TRUE(out[1].reads.empty());
  EXPECT_DOUBLE_EQ(out[2].stamp, 3.0);
  g.add(readAt(10.5, "B"), out);  // gap of 7 windows, capped at 2 empty rounds + the open one
  EXPECT_EQ(out.size(), 6u);
  g.flush(out);
  ASSERT_EQ(out.size(), 7u);
  EXPECT_DOUBLE_EQ(out.back().stamp, 11.0);
}

TEST(InventoryGrouper, RefusesUnknownAntennasAndBadParams) {
  InventoryGrouper g(InventoryGrouperParams{});
  std::vector<InventoryRound> out;
  EXPECT_THROW(g.add(readAt(1.0, "A", "rfid_antenna_top"), out), std::invalid_argument);
  EXPECT_THROW(g.add(readAt(NAN, "A"), out), std::invalid_argument);
  InventoryGrouperParams p;
  p.window = 0.0;
  EXPECT_THROW(InventoryGrouper{p}, std::invalid_argument);
  p = {};
  p.antennas.clear();
  EXPECT_THROW(InventoryGrouper{p}, std::invalid_argument);
}

TEST(MercuryReadParser, ToTagReadMapsThePortToAnAntennaFrame) {
  rfid_sensor_model::MercuryRead r;
  ASSERT_TRUE(rfid_sensor_model::parseMercuryRead("1:390000010000000000000015:-75:101:865700:342:3772555736", r));
  rfid_sensor_model::TagReadData d;
  // One frame takes every read, whatever the port.
  ASSERT_TRUE(rfid_sensor_model::toTagRead(r, {"rfid_antenna"}, 12.5, d));
  EXPECT_EQ(d.antenna, "rfid_antenna");
  EXPECT_EQ(d.epc, "390000010000000000000015");
  EXPECT_DOUBLE_EQ(d.rssi, -75.0);
  EXPECT_DOUBLE_EQ(d.frequency, 865.7e6);
  EXPECT_DOUBLE_EQ(d.stamp, 12.5);
  // Several frames: port 1 is the second; a port beyond the list or no frame at all is refused.
  ASSERT_TRUE(rfid_sensor_model::toTagRead(r, {"a0", "a1"}, 0.0, d));
  EXPECT_EQ(d.antenna, "a1");
  r.field = 2;
  EXPECT_FALSE(rfid_sensor_model::toTagRead(r, {"a0", "a1"}, 0.0, d));
  EXPECT_FALSE(rfid_sensor_model::toTagRead(r, {}, 0.0, d));
}
