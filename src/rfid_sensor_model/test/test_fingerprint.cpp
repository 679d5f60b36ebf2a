#include <gtest/gtest.h>

#include <cmath>

#include "rfid_sensor_model/Fingerprint.h"
#include "rfid_sensor_model/FingerprintModel.h"

using namespace rfid_sensor_model;

TEST(IdDictionary, InternsInOrderOfFirstAppearance) {
  IdDictionary d;
  EXPECT_EQ(d.intern("E200A"), 0u);
  EXPECT_EQ(d.intern("E200B"), 1u);
  EXPECT_EQ(d.intern("E200A"), 0u);
  EXPECT_EQ(d.size(), 2u);
  EXPECT_EQ(d.find("E200B"), 1);
  EXPECT_EQ(d.find("nope"), -1);
  EXPECT_EQ(d.name(1), "E200B");
}

TEST(Fingerprint, NormalizeSortsAndDeduplicates) {
  Fingerprint f;
  f.keys = {makeTagAntennaKey(5, 1), makeTagAntennaKey(2, 0), makeTagAntennaKey(5, 1), makeTagAntennaKey(2, 3)};
  f.normalize();
  ASSERT_EQ(f.keys.size(), 3u);
  EXPECT_EQ(f.keys[0], makeTagAntennaKey(2, 0));
  EXPECT_EQ(f.keys[1], makeTagAntennaKey(2, 3));
  EXPECT_EQ(f.keys[2], makeTagAntennaKey(5, 1));
}

TEST(Fingerprint, EquCountsSharedTagAntennaPairs) {
  Fingerprint a, b;
  // Tag 7 seen by antenna 0 in both; tag 8 seen by antenna 1 in a but antenna 2 in b: not equal.
  a.keys = {makeTagAntennaKey(7, 0), makeTagAntennaKey(8, 1), makeTagAntennaKey(9, 0), makeTagAntennaKey(11, 3)};
  b.keys = {makeTagAntennaKey(7, 0), makeTagAntennaKey(8, 2), makeTagAntennaKey(9, 0), makeTagAntennaKey(12, 3)};
  a.normalize();
  b.normalize();
  EXPECT_EQ(equ(a, b), 2);
  EXPECT_EQ(equ(b, a), 2);
  EXPECT_EQ(equ(a, a), 4);
  EXPECT_EQ(equ(a, Fingerprint{}), 0);
}

namespace {
// k_max = 2, step 1 m, 3 bins (d = 0, 1, 2).
FingerprintModel tinyModel() {
  return FingerprintModel(2, 1.0, 3, {0.1, 0.5, 0.9,    // k = 0
                                      0.3, 0.3, 0.1,    // k = 1
                                      0.6, 0.2, 0.0});  // k >= 2
}
}  // namespace

TEST(FingerprintModel, InterpolatesLinearlyAndClips) {
  const FingerprintModel m = tinyModel();
  EXPECT_DOUBLE_EQ(m.maxDistance(), 2.0);
  EXPECT_NEAR(m.likelihood(0, 0.0), 0.1, 1e-12);
  EXPECT_NEAR(m.likelihood(0, 0.25), 0.2, 1e-12);
  EXPECT_NEAR(m.likelihood(1, 1.5), 0.2, 1e-12);
  EXPECT_NEAR(m.likelihood(0, 7.0), 0.9, 1e-12);    // beyond the table: last column
  EXPECT_NEAR(m.likelihood(0, -1.0), 0.1, 1e-12);   // negative distance: first column
  EXPECT_NEAR(m.likelihood(5, 0.5), 0.4, 1e-12);    // k >= k_max pooled
  EXPECT_NEAR(m.likelihood(-3, 0.0), 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(m.likelihood(2, 2.0), FingerprintModel::kLikelihoodFloor);  // zero in the table
  EXPECT_NEAR(m.likelihood(2, 1.5), 0.1, 1e-12);
  // Default-constructed: the floor, never zero.
  EXPECT_DOUBLE_EQ(FingerprintModel().likelihood(0, 1.0), FingerprintModel::kLikelihoodFloor);
}

TEST(FingerprintModel, RejectsBadTables) {
  EXPECT_THROW(FingerprintModel(2, 1.0, 3, std::vector<double>(8, 0.1)), std::invalid_argument);
  EXPECT_THROW(FingerprintModel(2, 0.0, 3, std::vector<double>(9, 0.1)), std::invalid_argument);
  EXPECT_THROW(FingerprintModel(-1, 1.0, 3, {}), std::invalid_argument);
  EXPECT_THROW(FingerprintModel(0, 1.0, 1, {0.5}), std::invalid_argument);
  std::vector<double> t(9, 0.1);
  t[4] = -0.1;
  EXPECT_THROW(FingerprintModel(2, 1.0, 3, t), std::invalid_argument);
  t[4] = NAN;
  EXPECT_THROW(FingerprintModel(2, 1.0, 3, t), std::invalid_argument);
}
