// Test fixtures: a hand-made fingerprint model and a small synthetic world (tags on a grid, a robot
// driving a rectangle twice, a reader that sees every tag within a fixed range, odometry whose heading
// drifts), so the filter's behaviour can be checked without the simulator.
#pragma once

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "rfid_sensor_model/FingerprintModel.h"
#include "rfid_sensor_model/InventoryRound.h"
#include "rfid_core/Pose2.h"

namespace rfid_trajectory_pf::test {

using rfid_core::Pose2;

// p(Z = k | d) = exp(-d² / 2σ²) + floor for every k: sharing tags means "close", whatever k.
inline std::shared_ptr<const rfid_sensor_model::FingerprintModel> proximityModel(double sigma, int k_max = 30) {
  const double step = 0.1;
  const int bins = 101;
  std::vector<double> table;
  for (int k = 0; k <= k_max; ++k)
    for (int i = 0; i < bins; ++i) table.push_back(std::exp(-0.5 * std::pow(i * step / sigma, 2)) + 1e-3);
  // The Jaccard tables (rows = Jaccard bins) the same: the filter's default similarity needs them.
  auto model = std::make_shared<rfid_sensor_model::FingerprintModel>(k_max, step, bins, table);
  model->setJaccard(std::make_shared<rfid_sensor_model::FingerprintModel>(k_max, step, bins, table));
  model->setTagJaccard(std::make_shared<rfid_sensor_model::FingerprintModel>(k_max, step, bins, table));
  return model;
}

struct SyntheticRun {
  std::vector<double> stamps;
  std::vector<Pose2> truth;     // at every inventory
  std::vector<Pose2> odometry;  // drifting odometry at the same stamps
  std::vector<rfid_sensor_model::InventoryRound> rounds;
};

// A 16 m × 6 m rectangle driven `loops` times at 0.5 m/s, one inventory every 0.5 s, tags every 0.5 m
// on a grid, all tags within 1.5 m read by antenna "ant0" (every read dropped with probability 0.2).
// Odometry: heading drifts by `drift` rad per metre.
inline SyntheticRun makeRectangleRun(int loops, double drift, unsigned seed = 5) {
  SyntheticRun run;
  std::mt19937 rng(seed);
  std::bernoulli_distribution drop(0.2);
  const double w = 16.0, h = 6.0, v = 0.5, dt = 0.5;
  const double perimeter = 2 * (w + h);
  const int steps = static_cast<int>(loops * perimeter / (v * dt));
  Pose2 odom;
  Pose2 prev_truth;
  for (int s = 0; s <= steps; ++s) {
    const double along = std::fmod(s * v * dt, perimeter);
    Pose2 t;
    if (along < w) t = {along, 0, 0};
    else if (along < w + h) t = {w, along - w, M_PI / 2};
    else if (along < 2 * w + h) t = {w - (along - w - h), h, M_PI};
    else t = {0, h - (along - 2 * w - h), -M_PI / 2};
    if (s > 0) {
      Pose2 u = between(prev_truth, t);
      u.theta += drift * std::hypot(u.x, u.y);
      odom = compose(odom, u);
    }
    prev_truth = t;
    run.stamps.push_back(100.0 + s * dt);
    run.truth.push_back(t);
    run.odometry.push_back(odom);
    rfid_sensor_model::InventoryRound round;
    round.stamp = run.stamps.back();
    round.antennas = {"ant0"};
    for (int ix = -4; ix <= 40; ++ix)
      for (int iy = -4; iy <= 16; ++iy) {
        const double tx = 0.5 * ix, ty = 0.5 * iy;
        if (std::hypot(tx - t.x, ty - t.y) <= 1.5 && !drop(rng)) {
          rfid_sensor_model::TagReadData read;
          read.epc = "E2" + std::to_string(ix + 100) + std::to_string(iy + 100);
          read.antenna = "ant0";
          round.reads.push_back(read);
        }
      }
    run.rounds.push_back(round);
  }
  return run;
}

}  // namespace rfid_trajectory_pf::test
