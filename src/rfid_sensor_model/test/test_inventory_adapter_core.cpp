#include <gtest/gtest.h>

#include <cmath>

#include "rfid_sensor_model/InventoryGrouper.h"
#include "rfid_sensor_model/MercuryReadParser.h"
#include "rfid_sensor_model/ReaderClockCheck.h"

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
  EXPECT_FALSE(parseMercuryRead("", r, &error));
  // The kind of problem, for the adapter's drop counters.
  MercuryReadProblem problem = MercuryReadProblem::kNone;
  EXPECT_FALSE(parseMercuryRead("0:3900:nan:101:865700:0:1", r, &error, &problem));
  EXPECT_EQ(problem, MercuryReadProblem::kBadRssi);
  EXPECT_FALSE(parseMercuryRead("0:3900:-inf:101:865700:0:1", r, &error, &problem));
  EXPECT_EQ(problem, MercuryReadProblem::kBadRssi);
  EXPECT_FALSE(parseMercuryRead("0:3900:-75:101:865700:0", r, &error, &problem));
  EXPECT_EQ(problem, MercuryReadProblem::kMalformed);
  // A huge phase still wraps into [0, 2 pi); a frequency finite in kHz but infinite in Hz is refused.
  ASSERT_TRUE(parseMercuryRead("0:3900:-75:1e308:865700:0:1", r, &error, &problem)) << error;
  EXPECT_GE(r.phase, 0.0);
  EXPECT_LT(r.phase, 2 * M_PI);
  EXPECT_FALSE(parseMercuryRead("0:3900:-75:10:1e307:0:1", r, &error, &problem));
  EXPECT_NE(error.find("the frequency is too large"), std::string::npos) << error;
  EXPECT_EQ(problem, MercuryReadProblem::kMalformed);
  // A long junk string is quoted only in part.
  EXPECT_FALSE(parseMercuryRead(std::string(1000, 'x'), r, &error));
  EXPECT_LT(error.size(), 260u);
  EXPECT_TRUE(parseMercuryRead("0:3900:-75:101:865700:0:1", r, &error, &problem));
  EXPECT_EQ(problem, MercuryReadProblem::kNone);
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

TEST(ReaderClockCheck, RefusesReadsFromThePastAndFutureAndReanchors) {
  // Reader clock 1000 s behind the host, 0.1 s latency jitter; tolerance 5 s, re-anchor after 3 reads.
  ReaderClockCheck c(5.0, 3);
  using R = ReaderClockCheck::Result;
  EXPECT_EQ(c.check(2000.0, 1000.0), R::kOk);  // anchors at 1000
  EXPECT_EQ(c.check(2001.1, 1001.0), R::kOk);  // offset 1000.1: within 5 s, usual offset moves by 2 %
  EXPECT_NEAR(c.offset(), 1000.002, 1e-9);
  // A buffered read taken 60 s before it arrived: from the past; a reader time 10 s ahead: from the future.
  EXPECT_EQ(c.check(2002.0, 942.0), R::kFromPast);
  EXPECT_EQ(c.check(2002.1, 1012.1), R::kFromFuture);
  EXPECT_EQ(c.check(2002.2, 1002.1), R::kOk);
  // The reader reboots (its clock restarts at 0): two reads refused, the third agreeing one re-anchors.
  EXPECT_EQ(c.check(2003.0, 0.5), R::kFromPast);
  EXPECT_EQ(c.check(2003.1, 0.6), R::kFromPast);
  EXPECT_EQ(c.check(2003.2, 0.7), R::kOk);
  EXPECT_EQ(c.reanchors(), 1u);
  EXPECT_NEAR(c.offset(), 2002.5, 1e-9);
  EXPECT_EQ(c.check(2003.3, 0.8), R::kOk);
  // Refused reads that disagree with each other never re-anchor.
  EXPECT_EQ(c.check(2004.0, 100.0), R::kFromFuture);
  EXPECT_EQ(c.check(2004.1, 900.0), R::kFromFuture);
  EXPECT_EQ(c.check(2004.2, 50.0), R::kFromFuture);
  EXPECT_EQ(c.reanchors(), 1u);
  EXPECT_EQ(c.check(2004.3, std::nan("")), R::kFromFuture);
  c.reset();
  EXPECT_EQ(c.check(10.0, 5.0), R::kOk);  // anchors anew
  EXPECT_NEAR(c.offset(), 5.0, 1e-12);
  EXPECT_THROW(ReaderClockCheck(0.0, 3), std::invalid_argument);
  EXPECT_THROW(ReaderClockCheck(1.0, 0), std::invalid_argument);
}
