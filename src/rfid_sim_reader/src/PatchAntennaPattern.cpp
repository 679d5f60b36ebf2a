#include "rfid_sim_reader/PatchAntennaPattern.h"

#include <algorithm>
#include <cmath>

namespace rfid_sim_reader {

PatchAntennaPattern::PatchAntennaPattern(double azimuth_beamwidth_rad, double elevation_beamwidth_rad,
                                         double front_to_back_db)
    : az_bw_(azimuth_beamwidth_rad), el_bw_(elevation_beamwidth_rad), fbr_(front_to_back_db) {}

double PatchAntennaPattern::relativeGainDb(const Eigen::Vector3d& d) const {
  const double az = std::atan2(d.y(), d.x());
  const double el = std::atan2(d.z(), std::hypot(d.x(), d.y()));
  const double a_az = std::min(12.0 * (az / az_bw_) * (az / az_bw_), fbr_);
  const double a_el = std::min(12.0 * (el / el_bw_) * (el / el_bw_), fbr_);
  return -std::min(a_az + a_el, fbr_);
}

}  // namespace rfid_sim_reader
