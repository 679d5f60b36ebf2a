// Learns the odometry noise of the robot that recorded a training run, from its odometry poses against its
// true poses at the inventory stamps (one step = one round, as the trajectory filter steps), in the form of
// the filter's motion model (OdometryNoise): heading std per step = a·|Δθ| + b·d, position std per axis =
// c·d + e·|Δθ|, with Δθ, d the increment's turn and length (the filter takes them from the odometry; the
// fit from the truth, whose turn does not contain the error being fitted).
//
// Heading: a and b maximise the Gaussian likelihood of the heading error accumulated over windows of 1, 2,
// 4, … up to `horizon_steps` steps (each window length weighs the same), with the window's variance the sum
// of its steps' variances. Long windows see the systematic part of the error (wheel-radius and gauge
// errors turn every step the same way), which a fit of single steps would miss; the horizon is how far
// back the filter's corrections reach. Position: c and e from the single steps' translation errors in the
// robot frame of the true pose (the heading's effect on the position is the heading model's part).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "rfid_sensor_model/FingerprintModel.h"

namespace rfid_sensor_model {

class OdometryNoiseLearner {
 public:
  // (x, y, θ) of the truth and of the odometry at the same stamp, in time order within a sequence.
  void add(const Eigen::Vector3d& truth, const Eigen::Vector3d& odometry);
  // The next add() starts a new run (another bag): no step spans the two.
  void startSequence();
  std::size_t steps() const;

  // Throws std::runtime_error with fewer than 10 steps; horizon_steps in [1, 1e6].
  OdometryNoise learn(int horizon_steps) const;

 private:
  struct Step {
    double turn = 0.0, length = 0.0;  // true increment |Δθ|, d
    double heading_error = 0.0;       // true Δθ - odometry Δθ
    double along = 0.0, across = 0.0;  // translation error in the robot frame
  };
  std::vector<std::vector<Step>> sequences_;
  bool have_last_ = false;
  Eigen::Vector3d last_truth_, last_odometry_;
};

}  // namespace rfid_sensor_model
