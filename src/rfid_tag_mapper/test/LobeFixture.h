// A moving stereo pair past tags on a line and a reader that reports every read, with a 2D lobe model:
// the fixture of test_read_rate.cpp and test_tag_map_merger.cpp (tests of the core only).
#pragma once

#include <cmath>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "rfid_tag_mapper/SplitMix64.h"
#include "rfid_tag_mapper/TagMapper.h"

namespace lobe_fixture {

// 2D combined model with 0.25 m cells over x in [-1, 5), y in [-3, 3) (antenna frame): a forward lobe,
// p(d) = 0.9 exp(-(x - 1.5)^2 / 2 - y^2 / (2 0.7^2)), RSS mean -45 dBm - 8 dB/m * range, sd 3 dB.
inline std::shared_ptr<rfid_sensor_model::AntennaModel> lobeModel() {
  rfid_sensor_model::AntennaGrid grid;
  grid.min_corner = Eigen::Vector3d(-1.0, -3.0, -1.0);
  grid.cell_size = Eigen::Vector3d(0.25, 0.25, 2.0);
  grid.cells = Eigen::Vector3i(24, 24, 1);
  std::vector<float> p(24 * 24), mean(24 * 24), sd(24 * 24, 3.0f);
  for (int iy = 0; iy < 24; ++iy) {
    for (int ix = 0; ix < 24; ++ix) {
      const double x = -1.0 + 0.25 * (ix + 0.5), y = -3.0 + 0.25 * (iy + 0.5);
      p[ix + 24 * iy] = static_cast<float>(0.9 * std::exp(-0.5 * (x - 1.5) * (x - 1.5) - 0.5 * y * y / 0.49));
      mean[ix + 24 * iy] = static_cast<float>(-45.0 - 8.0 * std::hypot(x, y));
    }
  }
  return std::make_shared<rfid_sensor_model::AntennaModel>(rfid_sensor_model::ModelDims::k2D,
                                                           rfid_sensor_model::ModelType::kCombined, grid, p, mean, sd);
}

// Antenna "side" at (x, 0, 1) looking along +y (yaw 90 deg); antenna "back" at the same place looking -y.
inline Eigen::Isometry3d antennaPose(const std::string& frame, double x) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, 0.0, 1.0);
  t.linear() = Eigen::AngleAxisd(frame == "side" ? M_PI / 2 : -M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

inline double xAt(double stamp) { return -2.0 + 0.5 * stamp; }  // 0.5 m/s along x

inline rfid_tag_mapper::TagMapper::PoseLookup poses() {
  return [](const std::string& frame, double stamp) -> std::optional<Eigen::Isometry3d> {
    if (frame != "side" && frame != "back") return std::nullopt;
    return antennaPose(frame, xAt(stamp));
  };
}

struct Tag {
  std::string epc;
  Eigen::Vector3d position;
};

// A reader reporting every read: 20 rounds/s; a tag the antenna detects in a round is read 1 + Poisson(2)
// times; RSS (integer dBm, as readers report) = the model's mean + the round's fading (sd 3 dB, shared by
// the round's reads) + 0.6 dB of read-to-read noise.
inline std::vector<rfid_sensor_model::InventoryRound> everyRead(double t0, double t1, const std::vector<Tag>& tags, std::uint64_t seed) {
  const auto model = lobeModel();
  rfid_tag_mapper::SplitMix64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 3.0);
  std::poisson_distribution<int> extra(2.0);
  std::vector<rfid_sensor_model::InventoryRound> rounds;
  for (double t = t0; t < t1; t += 0.05) {
    rfid_sensor_model::InventoryRound r;
    r.stamp = t;
    r.antennas = {"side", "back"};
    for (const auto& tag : tags) {
      for (const char* a : {"side", "back"}) {
        const int cell = model->cellIndex(antennaPose(a, xAt(t)).inverse() * tag.position);
        // This reader reads only inside the modelled lobe (outside it the model has a floor probability
        // but no RSS cell to draw from).
        if (cell < 0 || u(rng) >= model->detectionProbability(cell)) continue;
        const int reads = 1 + extra(rng);
        const double fading = noise(rng);  // the round's reads are milliseconds apart: they share the fading
        for (int k = 0; k < reads; ++k) {
          rfid_sensor_model::TagReadData d;
          d.epc = tag.epc;
          d.antenna = a;
          d.rssi = std::round(model->rssMean()[cell] + fading + 0.2 * noise(rng));
          r.reads.push_back(d);
        }
      }
    }
    rounds.push_back(std::move(r));
  }
  return rounds;
}

}  // namespace lobe_fixture
