#include "rfid_sim_reader/HfReader.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rfid_sim_reader;

namespace {
World floorGrid() {
  World w;
  w.name = "grid";
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i) {
      Tag t;
      t.epc = "F" + std::to_string(100 + 8 * j + i);
      t.position = {0.25 * i, 0.25 * j, 0.0};
      w.index_of_epc[t.epc] = w.tags.size();
      w.tags.push_back(t);
    }
  return w;
}
Eigen::Isometry3d antennaAt(double x, double y) {
  Eigen::Isometry3d a = Eigen::Isometry3d::Identity();
  a.translation() << x, y, 0.015;
  a.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();  // looking down
  return a;
}
}  // namespace

// The geometry alone: no spread, offset, tilt or transaction time (each is tested below).
HfReaderParams exactDisc() {
  HfReaderParams p = hfReaderPreset("kts_srr1356");
  p.placement_sigma_m = 0.0;
  p.detection_probability = 1.0;
  p.radius_sigma_m = 0.0;
  p.mount_offset_sigma_m = 0.0;
  p.tilt_deg = 0.0;
  p.duplicate_probability = 0.0;
  return p;
}

TEST(HfReader, DetectsExactlyInsideTheCircle) {
  const World w = floorGrid();
  const HfReaderParams p = exactDisc();
  HfReader reader(p, w, 1, 2);
  // Just inside and just outside R = 100 mm of tag (0.75, 0.75), in 16 directions.
  for (int k = 0; k < 16; ++k) {
    const double a = k * M_PI / 8;
    const SimFloorRead in = reader.poll(0, antennaAt(0.75 + 0.0999 * std::cos(a), 0.75 + 0.0999 * std::sin(a)));
    ASSERT_TRUE(in.detected);
    EXPECT_EQ(in.epc, w.tags[3 * 8 + 3].epc);
    EXPECT_FALSE(reader.poll(0, antennaAt(0.75 + 0.1001 * std::cos(a), 0.75 + 0.1001 * std::sin(a))).detected);
  }
  // Random positions: detected if and only if the nearest tag is within R.
  Random rng(5);
  int detected = 0;
  for (int i = 0; i < 5000; ++i) {
    const double x = rng.uniform(0.2, 1.5), y = rng.uniform(0.2, 1.5);
    const double gx = std::round(x / 0.25) * 0.25, gy = std::round(y / 0.25) * 0.25;
    const bool inside = std::hypot(x - gx, y - gy) < 0.1;
    const SimFloorRead r = reader.poll(0, antennaAt(x, y));
    ASSERT_EQ(r.detected, inside) << x << " " << y;
    detected += r.detected;
  }
  // Covered fraction of the floor: pi R^2 / (0.25 m)^2 = 0.503.
  EXPECT_NEAR(detected / 5000.0, 0.503, 0.03);
}

TEST(HfReader, LatencyAndDetectionProbabilityAsConfigured) {
  const World w = floorGrid();
  HfReaderParams p = hfReaderPreset("kts_srr1356");
  HfReader reader(p, w, 1, 2);
  int hits = 0;
  const int polls = 4000;
  for (int i = 0; i < polls; ++i) {
    const SimFloorRead r = reader.poll(10.0 + i * 0.03, antennaAt(0.5, 0.5));  // on a tag
    EXPECT_GE(r.stamp - r.sample_time, p.latency_s - p.latency_jitter_s - 1e-12);
    EXPECT_LE(r.stamp - r.sample_time, p.latency_s + p.latency_jitter_s + 1e-12);
    hits += r.detected;
  }
  EXPECT_NEAR(static_cast<double>(hits) / polls, 0.99, 0.006);
}

TEST(HfReader, PlacementNoiseIsFixedPerEnvironment) {
  const World w = floorGrid();
  HfReaderParams p = hfReaderPreset("kts_srr1356");
  HfReader a(p, w, 11, 1), b(p, w, 11, 2), c(p, w, 12, 1);
  double sum2 = 0.0;
  for (std::size_t i = 0; i < w.tags.size(); ++i) {
    EXPECT_EQ(a.truePosition(i), b.truePosition(i));  // same floor whatever the run seed
    sum2 += (a.truePosition(i) - w.tags[i].position).head<2>().squaredNorm();
  }
  EXPECT_NE(a.truePosition(0), c.truePosition(0));
  EXPECT_NEAR(std::sqrt(sum2 / (2.0 * w.tags.size())), p.placement_sigma_m, 0.0006);
}

TEST(HfReader, RadiusSpreadOffsetAndTiltMakeTheAreaNotTheNominalDisc) {
  const World w = floorGrid();
  HfReaderParams p = exactDisc();
  p.radius_sigma_m = 0.005;
  HfReader spread(p, w, 3, 1);
  // Per-tag radii: mean 100 mm, sd 5 mm over the 64 tags (fixed per environment).
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t i = 0; i < w.tags.size(); ++i) {
    sum += spread.radius(i);
    sum2 += (spread.radius(i) - 0.1) * (spread.radius(i) - 0.1);
  }
  EXPECT_NEAR(sum / w.tags.size(), 0.1, 0.0015);
  EXPECT_NEAR(std::sqrt(sum2 / w.tags.size()), 0.005, 0.0015);
  // Tilt 10 deg at 15 mm: the centre moves 15 tan(10 deg) = 2.64 mm along the heading (+x here), the
  // footprint stretches to 100 / cos(10 deg) = 101.5 mm along x.
  p = exactDisc();
  p.tilt_deg = 10.0;
  HfReader tilted(p, w, 3, 1);
  const double centre = 0.015 * std::tan(10.0 * M_PI / 180.0), half = 0.1 / std::cos(10.0 * M_PI / 180.0);
  // Tag (0.75, 0.75) is inside for antenna positions x in [0.75 - centre - half, 0.75 - centre + half].
  EXPECT_TRUE(tilted.insideField(27, antennaAt(0.75 - (half + centre) + 0.0001, 0.75)));
  EXPECT_FALSE(tilted.insideField(27, antennaAt(0.75 - (half + centre) - 0.0001, 0.75)));
  EXPECT_TRUE(tilted.insideField(27, antennaAt(0.75 + (half - centre) - 0.0001, 0.75)));
  EXPECT_FALSE(tilted.insideField(27, antennaAt(0.75 + (half - centre) + 0.0001, 0.75)));
  // Across the heading the radius stays 100 mm.
  EXPECT_TRUE(tilted.insideField(27, antennaAt(0.75 - centre, 0.75 + 0.0999)));
  EXPECT_FALSE(tilted.insideField(27, antennaAt(0.75 - centre, 0.75 + 0.1001)));
}

TEST(HfReader, MissesGrowWithSpeedThroughTheTransactionTime) {
  // Crossing tag (0.75, 0.75) through its centre along x: with read time T the tag must be inside at the
  // poll and T earlier, so the detected chord is 2R - vT long. Polls every 1 mm of travel.
  const World w = floorGrid();
  HfReaderParams p = exactDisc();
  p.read_time_s = 0.015;
  HfReader reader(p, w, 1, 1);
  for (double v : {0.0, 1.0, 4.0}) {
    int hits = 0;
    for (int k = 0; k <= 400; ++k) {
      const double x = 0.55 + 0.001 * k;  // tag 27 (0.75, 0.75) is the nearest for x in (0.625, 0.875)
      const SimFloorRead r = reader.poll(0, antennaAt(x, 0.75), antennaAt(x - v * p.read_time_s, 0.75));
      hits += r.detected && r.epc == w.tags[27].epc;
    }
    const double chord = 0.2 - v * p.read_time_s;  // 200, 185, 140 mm
    EXPECT_NEAR(hits * 0.001, chord, 0.0015) << v;
  }
}

TEST(HfReader, DuplicatesAtTheConfiguredRate) {
  const World w = floorGrid();
  HfReaderParams p = exactDisc();
  p.duplicate_probability = 0.05;
  HfReader reader(p, w, 1, 2);
  int duplicates = 0;
  for (int i = 0; i < 4000; ++i) duplicates += reader.poll(i * 0.03, antennaAt(0.5, 0.5)).duplicate;
  // Binomial(4000, 0.05): 200 +- 14.
  EXPECT_NEAR(duplicates / 4000.0, 0.05, 0.011);
}
