// Wheel odometry of a differential-drive robot (the Scitos G5 of Liu et al., the B21 of Vorst & Zell):
// random errors whose variance grows linearly with the distance driven and the angle turned (so the
// noise does not depend on the odometry rate), plus systematic errors drawn once per run (wheel radius
// -> distance scale, wheel base -> rotation scale, unequal wheels -> curvature bias), which in practice
// dominate dead-reckoning drift (Borenstein & Feng 1996, UMBmark).
#pragma once

#include "rfid_core/ParameterTable.h"
#include "rfid_sim_reader/BodyIncrement.h"
#include "rfid_sim_reader/Random.h"

namespace rfid_sim_reader {

struct DiffDriveNoise {
  double distance_sigma = 0.01;       // m per sqrt(m): random distance error
  double heading_per_distance = 0.01; // rad per sqrt(m): random heading error while driving
  double heading_per_turn = 0.05;     // rad per sqrt(rad): random heading error while turning
  double distance_scale_sigma = 0.005;  // fraction, per-run systematic distance scale error
  double rotation_scale_sigma = 0.01;   // fraction, per-run systematic rotation scale error
  double curvature_bias_sigma = 0.002;  // rad/m, per-run systematic drift to one side

  rfid_core::ParameterTable table();
};

class DiffDriveOdometry {
 public:
  DiffDriveOdometry(const DiffDriveNoise& noise, std::uint64_t seed);
  // The odometry's measurement of one true increment (dy of a differential drive is zero).
  BodyIncrement measure(const BodyIncrement& truth);
  double distanceScale() const { return distance_scale_; }
  double rotationScale() const { return rotation_scale_; }
  double curvatureBias() const { return curvature_bias_; }

 private:
  DiffDriveNoise noise_;
  Random rng_;
  double distance_scale_;
  double rotation_scale_;
  double curvature_bias_;
};

}  // namespace rfid_sim_reader
