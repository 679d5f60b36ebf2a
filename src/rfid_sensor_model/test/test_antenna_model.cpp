#include <gtest/gtest.h>

#include <cmath>

#include "rfid_sensor_model/AntennaModel.h"

using namespace rfid_sensor_model;

namespace {

// 4 x 2 x 2 grid of 0.5 m cells from (0, -0.5, -0.5): x in [0, 2), y in [-0.5, 0.5), z in [-0.5, 0.5).
AntennaGrid smallGrid() {
  AntennaGrid g;
  g.min_corner = {0.0, -0.5, -0.5};
  g.cell_size = {0.5, 0.5, 0.5};
  g.cells = {4, 2, 2};
  return g;
}

std::vector<float> ramp(int n, float start, float step) {
  std::vector<float> v(n);
  for (int i = 0; i < n; ++i) v[i] = start + step * i;
  return v;
}

}  // namespace

TEST(AntennaModel, CellIndexFollowsDocumentedLayout) {
  const AntennaModel m(ModelDims::k3D, ModelType::kDetection, smallGrid(), std::vector<float>(16, 0.5f), {}, {});
  EXPECT_EQ(m.cellCount(), 16);
  EXPECT_EQ(m.cellIndex({0.1, -0.4, -0.4}), 0);
  // ix = 3, iy = 1, iz = 1 -> 3 + 4 * (1 + 2 * 1) = 15
  EXPECT_EQ(m.cellIndex({1.9, 0.4, 0.4}), 15);
  // ix = 1, iy = 0, iz = 1 -> 1 + 4 * (0 + 2) = 9
  EXPECT_EQ(m.cellIndex({0.75, -0.25, 0.25}), 9);
  EXPECT_EQ(m.cellIndex({-0.01, 0.0, 0.0}), -1);
  EXPECT_EQ(m.cellIndex({2.0, 0.0, 0.0}), -1);   // upper bound is exclusive
  EXPECT_EQ(m.cellIndex({1.0, 0.0, 0.6}), -1);
  EXPECT_EQ(m.cellIndex({NAN, 0.0, 0.0}), -1);
  EXPECT_EQ(m.cellIndex({1.0, 0.0, NAN}), -1);
  const Eigen::Vector3d c = m.cellCenter(9);
  EXPECT_NEAR(c.x(), 0.75, 1e-12);
  EXPECT_NEAR(c.y(), -0.25, 1e-12);
  EXPECT_NEAR(c.z(), 0.25, 1e-12);
  for (int i = 0; i < m.cellCount(); ++i) EXPECT_EQ(m.cellIndex(m.cellCenter(i)), i);
}

TEST(AntennaModel, TwoDimensionalModelIgnoresHeight) {
  AntennaGrid g = smallGrid();
  g.cells.z() = 1;
  const AntennaModel m(ModelDims::k2D, ModelType::kDetection, g, ramp(8, 0.1f, 0.1f), {}, {});
  EXPECT_EQ(m.cellIndex({0.75, 0.25, 100.0}), 5);
  EXPECT_EQ(m.cellIndex({0.75, 0.25, NAN}), 5);
  EXPECT_NEAR(m.detectionProbability(5), 0.6, 1e-6);
}

TEST(AntennaModel, ProbabilitiesAreFlooredAwayFromZeroAndOne) {
  std::vector<float> p(16, 0.5f);
  p[0] = 0.0f;
  p[1] = 1.0f;
  const AntennaModel m(ModelDims::k3D, ModelType::kDetection, smallGrid(), p, {}, {}, {}, 0.01);
  EXPECT_DOUBLE_EQ(m.detectionProbability(0), 0.01);
  EXPECT_DOUBLE_EQ(m.missLikelihood(0), 0.99);
  EXPECT_DOUBLE_EQ(m.detectionProbability(1), 0.99);
  EXPECT_NEAR(m.missLikelihood(1), 0.01, 1e-15);
  EXPECT_DOUBLE_EQ(m.detectionProbability(2), 0.5);
  EXPECT_DOUBLE_EQ(m.detectionProbability(-1), 0.01);  // outside the grid
  EXPECT_DOUBLE_EQ(m.detectionLikelihood(2, -50.0), 0.5);  // detection model ignores RSS
}

TEST(AntennaModel, CombinedLikelihoodIsGaussianTimesDetectionRate) {
  const AntennaModel m(ModelDims::k3D, ModelType::kCombined, smallGrid(), std::vector<float>(16, 0.75f),
                       std::vector<float>(16, -60.0f), std::vector<float>(16, 2.0f));
  // N(-60; -60, 2) = 1 / (2 sqrt(2 pi)) = 0.19947114; times 0.75.
  EXPECT_NEAR(m.detectionLikelihood(3, -60.0), 0.75 * 0.19947114020071635, 1e-9);
  // One sigma off: times exp(-1/2).
  EXPECT_NEAR(m.detectionLikelihood(3, -58.0), 0.75 * 0.19947114020071635 * std::exp(-0.5), 1e-9);
  // 20 sigma off: the density is floored at 1e-3 per dB.
  EXPECT_NEAR(m.detectionLikelihood(3, -20.0), 0.75 * 1e-3, 1e-12);
  // Without an RSS the combined model degrades to the detection rate.
  EXPECT_DOUBLE_EQ(m.detectionLikelihood(3, NAN), 0.75);
  // Outside the grid: floor p(d) times floor density.
  EXPECT_NEAR(m.detectionLikelihood(-1, -60.0), 1e-6, 1e-15);
  EXPECT_GT(m.detectionLikelihood(-1, -60.0), 0.0);
}

TEST(AntennaModel, MaxRangeUsesFarthestCornerOfCellsAboveFloor) {
  std::vector<float> p(16, 0.0f);
  // Cell ix = 2, iy = 1, iz = 0 spans x [1, 1.5], y [0, 0.5]: farthest corner (1.5, 0.5).
  p[2 + 4 * 1] = 0.3f;
  p[0] = 0.2f;  // x [0, 0.5], y [-0.5, 0]: corner (0.5, -0.5), nearer
  const AntennaModel m(ModelDims::k3D, ModelType::kDetection, smallGrid(), p, {}, {});
  EXPECT_NEAR(m.maxRange(), std::hypot(1.5, 0.5), 1e-12);
  const AntennaModel empty(ModelDims::k3D, ModelType::kDetection, smallGrid(), std::vector<float>(16, 0.0f),
                           {}, {});
  EXPECT_EQ(empty.maxRange(), 0.0);
}

TEST(AntennaModel, DefaultConstructedModelAnswersWithFloor) {
  const AntennaModel m;
  EXPECT_EQ(m.cellIndex({0.0, 0.0, 0.0}), -1);
  EXPECT_DOUBLE_EQ(m.detectionProbability(m.cellIndex({0.0, 0.0, 0.0})), m.floorProbability());
}

TEST(AntennaModel, ConstructorRejectsInconsistentInput) {
  const AntennaGrid g = smallGrid();
  const std::vector<float> ok(16, 0.5f);
  EXPECT_THROW(AntennaModel(ModelDims::k3D, ModelType::kDetection, g, std::vector<float>(15, 0.5f), {}, {}),
               std::invalid_argument);
  EXPECT_THROW(AntennaModel(ModelDims::k2D, ModelType::kDetection, g, ok, {}, {}), std::invalid_argument);
  std::vector<float> bad = ok;
  bad[3] = NAN;
  EXPECT_THROW(AntennaModel(ModelDims::k3D, ModelType::kDetection, g, bad, {}, {}), std::invalid_argument);
  bad[3] = 1.5f;
  EXPECT_THROW(AntennaModel(ModelDims::k3D, ModelType::kDetection, g, bad, {}, {}), std::invalid_argument);
  // Combined needs both RSS arrays, std > 0.
  EXPECT_THROW(AntennaModel(ModelDims::k3D, ModelType::kCombined, g, ok, {}, {}), std::invalid_argument);
  EXPECT_THROW(AntennaModel(ModelDims::k3D, ModelType::kCombined, g, ok, std::vector<float>(16, -60.0f),
                            std::vector<float>(16, 0.0f)),
               std::invalid_argument);
  AntennaGrid zero = g;
  zero.cell_size.y() = 0.0;
  EXPECT_THROW(AntennaModel(ModelDims::k3D, ModelType::kDetection, zero, ok, {}, {}), std::invalid_argument);
  EXPECT_THROW(AntennaModel(ModelDims::k3D, ModelType::kDetection, g, ok, {}, {}, {}, 0.0), std::invalid_argument);
  EXPECT_THROW(AntennaModel(ModelDims::k3D, ModelType::kDetection, g, ok, {}, {}, {}, 0.5), std::invalid_argument);
  try {
    AntennaModel(ModelDims::k3D, ModelType::kDetection, g, std::vector<float>(15, 0.5f), {}, {});
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("15"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("16"), std::string::npos) << e.what();
  }
}

#include "rfid_sensor_model/AntennaModelScore.h"

TEST(AntennaModelScore, HandComputedLogLikelihoodAndBrier) {
  std::vector<float> p(16, 0.5f);
  p[0] = 0.8f;
  const AntennaModel m(ModelDims::k3D, ModelType::kCombined, smallGrid(), p, std::vector<float>(16, -60.0f),
                       std::vector<float>(16, 2.0f));
  AntennaModelScore s(m);
  s.add({0.1, -0.4, -0.4}, true, -60.0);   // cell 0, p = 0.8: log 0.8; combined log(0.8 * 0.19947)
  s.add({0.1, -0.4, -0.4}, false, NAN);    // log 0.2
  s.add({5.0, 0.0, 0.0}, false, NAN);      // outside: p = floor, log(1 - 0.001)
  EXPECT_EQ(s.observations(), 3);
  EXPECT_EQ(s.detections(), 1);
  EXPECT_EQ(s.outsideGrid(), 1);
  EXPECT_NEAR(s.meanDetectionLogLikelihood(), (std::log(0.8) + std::log(0.2) + std::log(0.999)) / 3.0, 1e-6);
  EXPECT_NEAR(s.meanCombinedLogLikelihoodOfDetections(), std::log(0.8 * 0.19947114020071635), 1e-6);
  EXPECT_NEAR(s.brierScore(), (0.04 + 0.64 + 1e-6) / 3.0, 1e-6);
}
