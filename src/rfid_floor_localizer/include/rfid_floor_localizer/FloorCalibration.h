// The floor estimators' noise from a calibration drive: odometry and floor polls recorded while the robot
// drives straight lines over the tag floor, with the floor map and nothing else (no ground truth, no
// estimator). The tags are the measuring tape:
// - a *pass* is a run of polls that read one tag; its chord (antenna travel from the first to the last
//   read) gives the detection radius, its missing interior polls the detection probability;
// - two passes over the same tag in opposite directions are shifted against each other by twice the
//   speed × the read's latency (the pose at the stamp is ahead of the pose at the read);
// - along a straight stretch (lines well off the grid's rows, columns and diagonals: a path a few degrees
//   off a row reads that row's tags only, and then the chords cannot tell it from its mirror image), the
//   map distance between two passes' tags (projected on the stretch's line
//   through its tags) against the odometry's distance between the two pass centres is the odometry error
//   over that stretch; its spread against Eq. 5's prediction gives the scale of the rows σ_x and σ_y of α;
// - the angle between two stretches in the map against the odometry's gives that of the row σ_θ.
// Every fitted value comes with the statistic it was taken from; what the drive does not excite keeps the
// base configuration's value and says why.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "rfid_floor_localizer/FloorLocalizerConfig.h"
#include "rfid_floor_localizer/FloorMap.h"

namespace rfid_floor_localizer {

struct FloorCalibrationParams {
  int max_missed_polls = 2;          // a pass goes on through at most this many polls without its tag
  double radius_quantile = 0.8;      // chord quantile q: for offsets uniform on the disc, c_q = 2r sqrt(1 - (1-q)^2)
  double straight_cross_track = 0.01;  // m; odometry farther off a stretch's chord ends the stretch
  double straight_heading = 0.03;    // rad; the robot turning by more ends a stretch
  double min_stretch_length = 1.0;   // m of a stretch used for the motion noise
  int min_stretch_passes = 4;        // passes (distinct tags) on such a stretch
  double collinear_spread = 0.25;    // tags off their line by less (sd, × radius): one grid line, dropped
  double min_pair_distance = 0.5;    // m between the two passes of a distance residual
  double max_pair_distance = 3.0;    // m: longer baselines carry more odometry error against the same pass noise
  double opposite_cos = -0.9;        // cos of the angle between two passes' velocities to count as opposite
  double max_opposite_gap = 30.0;    // s between two opposite passes over the same tag
  int min_samples = 20;              // fewer statistics than this: the parameter is not fitted
};

// One fitted (or kept) parameter: its value and where it came from, for the output file.
struct FloorCalibrationValue {
  bool fitted = false;
  std::string source;  // the statistic, or why the base value was kept
};

struct FloorCalibrationResult {
  FloorLocalizerConfig config;  // the base configuration with the fitted values in
  FloorCalibrationValue radius, detection_probability, latency, alpha_x, alpha_y, alpha_theta;
  // Raw statistics of the drive (for the report).
  double poll_period = 0.0;     // s, median
  std::size_t polls = 0, passes = 0, stretches = 0, distance_pairs = 0, angle_pairs = 0, opposite_pairs = 0;
  std::size_t collinear_stretches = 0;  // dropped: their tags lie on one grid line
  double row_scale_x = 1.0, row_scale_y = 1.0, row_scale_theta = 1.0;  // fitted factor on α's rows
  double odometry_scale_x = 0.0, odometry_scale_y = 0.0;  // mean residual per metre (systematic odometry scale)
  double detection_noise_sd = 0.0;  // m, the fitted intercept of the distance residuals (pass-centre noise)
  // The fitted keys as a parameter file that loadFloorLocalizerConfig (and the node) accept on top of
  // the base configuration, each with its source as a comment.
  std::string yaml(const std::string& drive_name) const;
  std::string summary() const;
};

class FloorCalibration {
 public:
  // `map` must outlive the calibration; `base` gives the antenna offset, the detection area and every
  // value the drive cannot fit.
  FloorCalibration(const FloorMap& map, const FloorLocalizerConfig& base, const FloorCalibrationParams& params = {});

  // Inputs in any order (they are sorted by stamp in fit()). Non-finite values are refused
  // (std::invalid_argument); UIDs not on the map are ignored (counted).
  void addOdometry(double stamp, const PoseVector& odom_pose);
  void addPoll(double stamp, const std::vector<std::string>& uids);

  // Throws std::runtime_error when the drive is unusable (fewer than two odometry samples or no pass).
  FloorCalibrationResult fit() const;

  std::size_t unknownUids() const { return unknown_uids_; }

 private:
  struct Odometry {
    double stamp;
    PoseVector pose;
  };
  struct Poll {
    double stamp;
    std::vector<std::size_t> tags;  // indices into map_.tags()
  };

  const FloorMap& map_;
  FloorLocalizerConfig base_;
  FloorCalibrationParams params_;
  std::vector<Odometry> odometry_;
  std::vector<Poll> polls_;
  std::size_t unknown_uids_ = 0;
};

// Least squares with non-negative unknowns, min |A x - b|² s.t. x ≥ 0, for a handful of unknowns (every
// active set is tried). Exposed for the tests.
Eigen::VectorXd nonNegativeLeastSquares(const Eigen::MatrixXd& a, const Eigen::VectorXd& b);

}  // namespace rfid_floor_localizer
