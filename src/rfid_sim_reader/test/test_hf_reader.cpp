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

TEST(HfReader, DetectsExactlyInsideTheCircle) {
  const World w = floorGrid();
  HfReaderParams p = hfReaderPreset("kts_srr1356");
  p.placement_sigma_m = 0.0;
  p.detection_probability = 1.0;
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
