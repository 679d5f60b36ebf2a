// Spatially correlated shadowing (multipath, absorption) of one tag's link as a deterministic function
// of the antenna position: the sum of random Fourier features approximates a Gaussian random field with
// squared-exponential correlation exp(−|Δp|²/(2ℓ²)) and standard deviation σ (Rahimi & Recht 2007). One
// field per tag, seeded from the environment seed and the EPC, so the robot sees the same value when it
// returns to a place, in every run in the same world. Optionally the field also depends on where the
// antenna points (its boresight unit vector b, correlation exp(−|Δb|²/(2ℓ_b²)), |Δb| ≈ the heading change
// in rad): on a real robot the multipath a tag sees changes when the antenna turns in place.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace rfid_sim_reader {

class ShadowingField {
 public:
  // angle_correlation_rad <= 0: the field ignores the antenna's direction.
  ShadowingField(double sigma_db, double correlation_length_m, int components, double angle_correlation_rad = 0.0);
  // Adds one tag's field; returns its index.
  std::size_t addTag(std::uint64_t seed);
  double valueDb(std::size_t tag, const Eigen::Vector3d& antenna_position,
                 const Eigen::Vector3d& antenna_boresight = Eigen::Vector3d::UnitX()) const;
  double sigmaDb() const { return sigma_; }

 private:
  double sigma_;
  double length_;
  int components_;
  double angle_length_;
  double amplitude_;
  std::vector<Eigen::Vector4d> waves_;  // (kx, ky, kz, phase) per component, tags one after the other
  std::vector<Eigen::Vector3d> direction_waves_;  // wave vector over the boresight (if angle_length_ > 0)
};

}  // namespace rfid_sim_reader
