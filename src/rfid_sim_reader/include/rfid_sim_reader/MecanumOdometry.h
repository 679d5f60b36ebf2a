// Odometry of the Mecanum robot of Heß & Röhrig (Sect. 5.3): the true motion in the robot frame equals
// the odometry plus independent Gaussian noise ε (Eq. 4) whose standard deviations are the α matrix
// times the absolute increments (Δx_R, Δy_R, Δθ_R, Δφ_e) (Eq. 5); the coupling error φ_e of the four
// wheels is measured by the encoders and published. The α relation is applied per odometry sample, as in
// the paper. Per-run systematic scale errors (roller slip) come on top (set their sigmas to 0 for the
// pure Eq. 4-7 model).
#pragma once

#include "rfid_core/ParameterTable.h"
#include "rfid_sim_reader/BodyIncrement.h"
#include "rfid_sim_reader/Random.h"

#include <Eigen/Core>

namespace rfid_sim_reader {

struct MecanumNoise {
  // Rows σ_x, σ_y, σ_θ; columns Δx_R, Δy_R, Δθ_R, Δφ_e. Not given numerically in the paper ("identified
  // by experiments"); chosen so that lateral motion slips more than longitudinal.
  Eigen::Matrix<double, 3, 4> alpha = (Eigen::Matrix<double, 3, 4>() << 0.05, 0.01, 0.01, 0.005,  //
                                       0.01, 0.08, 0.01, 0.005,                                    //
                                       0.01, 0.02, 0.05, 0.002)
                                          .finished();
  double coupling_per_distance = 0.2;  // rad/m: std of Δφ_e per metre moved (wheel-speed mismatch)
  // Per-run systematic scale errors (fractions): roller slip makes Mecanum dead reckoning drift, more
  // sideways than forwards (chosen; beyond Eqs. 4-7, which describe only the random part).
  double scale_x_sigma = 0.01;
  double scale_y_sigma = 0.03;
  double scale_yaw_sigma = 0.02;

  rfid_core::ParameterTable table();  // alpha_<row>_<col> with row in {x, y, theta}, col in {x, y, theta, phi}
};

struct MecanumMeasurement {
  BodyIncrement odometry;       // what the encoders report
  double coupling_delta = 0.0;  // Δφ_e of this step, rad
};

class MecanumOdometry {
 public:
  MecanumOdometry(const MecanumNoise& noise, std::uint64_t seed);
  MecanumMeasurement measure(const BodyIncrement& truth);
  double couplingError() const { return coupling_error_; }  // cumulative φ_e

 private:
  MecanumNoise noise_;
  Random rng_;
  Eigen::Vector3d scale_;
  double coupling_error_ = 0.0;
};

}  // namespace rfid_sim_reader
