#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "rfid_core/TestTempDir.h"
#include "rfid_core/CsvPoseLog.h"
#include "rfid_sensor_model/CsvReadLog.h"

using namespace rfid_sensor_model;
using rfid_core::CsvPoseLog;
using rfid_core_test::tempPath;
using rfid_core_test::writeText;

namespace {

std::string readsFile(const std::string& name, const std::string& text) {
  const std::string path = tempPath(name);
  writeText(path, text);
  return path;
}

// The refusal message of loading `text` as a read log (or pose log), "" if it loaded.
std::string readsError(const std::string& text) {
  const std::string path = readsFile("reads_bad.csv", text);
  try {
    CsvReadLog::read(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

std::string posesError(const std::string& text) {
  const std::string path = readsFile("poses_bad.csv", text);
  try {
    CsvPoseLog::read(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(CsvReadLog, ReadsSixColumnsWithHeaderCommentsAndEmptyOptionalFields) {
  const std::string path = readsFile("reads6.csv",
                                     "# exported from the reader's web UI\n"
                                     "time, epc, antenna, rssi, phase, frequency\r\n"
                                     "\n"
                                     "1700000000.25, e200aa01, 1, -61.5, 3.0, 866900000\n"
                                     "1700000000.25,E200AA02,2,,,\n"
                                     "  1700000000.75 ,e200aa01 , left , -70 , 0.5 , 865700000  \n");
  const CsvReadLog log = CsvReadLog::read(path);
  ASSERT_EQ(log.reads().size(), 3u);
  EXPECT_TRUE(log.hasPhaseAndFrequency());
  const CsvRead& a = log.reads()[0];
  EXPECT_DOUBLE_EQ(a.stamp, 1700000000.25);
  EXPECT_EQ(a.epc, "E200AA01");
  EXPECT_EQ(a.antenna, "1");
  EXPECT_DOUBLE_EQ(a.rssi, -61.5);
  EXPECT_DOUBLE_EQ(a.phase, 3.0);
  EXPECT_DOUBLE_EQ(a.frequency, 866.9e6);
  EXPECT_EQ(a.line, 4);
  const CsvRead& b = log.reads()[1];  // same stamp as a: allowed; empty fields = not reported
  EXPECT_TRUE(std::isnan(b.rssi));
  EXPECT_TRUE(std::isnan(b.phase));
  EXPECT_EQ(b.frequency, 0.0);
  EXPECT_EQ(log.reads()[2].antenna, "left");
  EXPECT_EQ(log.reads()[2].line, 6);
  EXPECT_EQ(log.antennas(), (std::vector<std::string>{"1", "2", "left"}));
}

TEST(CsvReadLog, ReadsFourColumnsWithoutHeader) {
  const CsvReadLog log = CsvReadLog::read(readsFile("reads4.csv", "10,AA,0,-60\n10.5,BB,0,-65\n"));
  ASSERT_EQ(log.reads().size(), 2u);
  EXPECT_FALSE(log.hasPhaseAndFrequency());
  EXPECT_TRUE(std::isnan(log.reads()[1].phase));  // no phase column: not reported
  EXPECT_EQ(log.reads()[1].frequency, 0.0);
  EXPECT_DOUBLE_EQ(log.reads()[1].rssi, -65.0);
}

TEST(CsvReadLog, RefusesEachProblemWithFileAndLine) {
  const std::string f = tempPath("reads_bad.csv");
  // Header present but not the expected columns.
  EXPECT_EQ(readsError("time,tag,antenna,rssi\n10,AA,0,-60\n"),
            f + ":1: header 'time,tag,antenna,rssi' is not 'time,epc,antenna,rssi' or "
                "'time,epc,antenna,rssi,phase,frequency' (or the time is not a number)");
  // Wrong column counts: 5 columns, and a row differing from the first / the header.
  EXPECT_EQ(readsError("10,AA,0,-60,1\n"), f + ":1: 5 columns, expected 4 or 6");
  EXPECT_EQ(readsError("10,AA,0,-60\n11,AA,0,-60,1,2\n"), f + ":2: 6 columns, expected 4 (as the first row)");
  EXPECT_EQ(readsError("time,epc,antenna,rssi\n10,AA,0\n"), f + ":2: 3 columns, expected 4 (as the header)");
  // A truncated last line is a wrong column count too.
  EXPECT_EQ(readsError("10,AA,0,-60\n11,AA"), f + ":2: 2 columns, expected 4 (as the first row)");
  // Non-numbers and non-finite values.
  EXPECT_EQ(readsError("10,AA,0,-60\n11,AA,0,strong\n"), f + ":2: rssi 'strong' is not a number");
  EXPECT_EQ(readsError("10,AA,0,-60\n11,AA,0,nan\n"), f + ":2: rssi 'nan' is not a number");
  EXPECT_EQ(readsError("10,AA,0,-60\n11,AA,0,1e999\n"), f + ":2: rssi '1e999' is not finite");
  EXPECT_EQ(readsError("10,AA,0,-60,0.1,-5\n"), f + ":1: frequency -5 is negative");
  // Bad EPC, empty antenna.
  EXPECT_EQ(readsError("10,E2-00,0,-60\n"), f + ":1: epc 'E2-00' is not a non-empty hex string");
  EXPECT_EQ(readsError("10,,0,-60\n"), f + ":1: epc '' is not a non-empty hex string");
  EXPECT_EQ(readsError("10,AA,,-60\n"), f + ":1: antenna is empty");
  // Time going backwards, zero or beyond ros::Time.
  EXPECT_EQ(readsError("10,AA,0,-60\n# c\n9.5,AA,0,-60\n"),
            f + ":3: time 9.5 is earlier than the previous read's (line 1): the log must be in time order");
  EXPECT_EQ(readsError("0,AA,0,-60\n"), f + ":1: time 0 is outside (0, 2^32) s");
  EXPECT_EQ(readsError("5e9,AA,0,-60\n"), f + ":1: time 5e9 is outside (0, 2^32) s");
  // Empty file, binary junk.
  EXPECT_EQ(readsError("# nothing\n"), f + ":1: no reads in the file");
  EXPECT_EQ(readsError(std::string("10,AA,0,-60\n11,A\0A,0,-60\n", 25)), f + ":2: NUL byte in the line (not a text file?)");
  EXPECT_THROW(CsvReadLog::read(tempPath("missing.csv")), std::runtime_error);
}

TEST(CsvPoseLog, ReadsPosesAndRefusesEachProblem) {
  const CsvPoseLog log = CsvPoseLog::read(readsFile("poses.csv", "time,x,y,yaw\n100,1.5,-2,0.25\n100.1,1.6,-2,0.3\n"));
  ASSERT_EQ(log.poses().size(), 2u);
  EXPECT_DOUBLE_EQ(log.poses()[1].stamp, 100.1);
  EXPECT_DOUBLE_EQ(log.poses()[1].x, 1.6);
  EXPECT_DOUBLE_EQ(log.poses()[1].y, -2.0);
  EXPECT_DOUBLE_EQ(log.poses()[1].yaw, 0.3);
  EXPECT_EQ(log.poses()[1].line, 3);

  const std::string f = tempPath("poses_bad.csv");
  EXPECT_EQ(posesError("time,x,y,theta\n"),
            f + ":1: header 'time,x,y,theta' is not 'time,x,y,yaw' (or the time is not a number)");
  EXPECT_EQ(posesError("100,1,2\n"), f + ":1: 3 columns, expected 4");
  EXPECT_EQ(posesError("100,1,2,0\n101,1,2,0,5\n"), f + ":2: 5 columns, expected 4 (as the first row)");
  EXPECT_EQ(posesError("100,1,two,0\n"), f + ":1: y 'two' is not a number");
  EXPECT_EQ(posesError("100,1,2,inf\n"), f + ":1: yaw 'inf' is not a number");
  EXPECT_EQ(posesError("100,1,2,0\n100,1,2,0\n"),
            f + ":2: time 100 is not later than the previous pose's (line 1): poses must be in strictly increasing time");
  EXPECT_EQ(posesError("-1,1,2,0\n"), f + ":1: time -1 is outside (0, 2^32) s");
  EXPECT_EQ(posesError(""), f + ": no poses in the file");
}
