// Gain pattern of a UHF patch antenna relative to its boresight (antenna frame: x = boresight).
// Parametric form of 3GPP TR 36.814 (Table A.2.1.1-2): A(θ) = −min(12 (θ/θ3dB)², A_m) in azimuth and
// in elevation, combined as −min(−(A_az + A_el), A_m). It has the right −3 dB beamwidth, a smooth roll-off
// and a back lobe limited by the front-to-back ratio A_m.
#pragma once

#include <Eigen/Core>

namespace rfid_sim_reader {

class PatchAntennaPattern {
 public:
  PatchAntennaPattern(double azimuth_beamwidth_rad, double elevation_beamwidth_rad, double front_to_back_db);
  // Relative gain in dB (≤ 0) towards `direction` (antenna frame, any length > 0).
  double relativeGainDb(const Eigen::Vector3d& direction) const;

 private:
  double az_bw_;
  double el_bw_;
  double fbr_;
};

}  // namespace rfid_sim_reader
