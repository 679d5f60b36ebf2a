// The fingerprint model's file: YAML, versioned.
//
//   format: rfid_sensor_model/fingerprint_model
//   version: 1
//   k_max: 20                  # row k_max pools every k >= k_max
//   distance_step: 0.1         # m
//   distance_bins: 301         # table columns: d = 0, step, ..., step * (bins - 1)
//   info: {source: ..., created: ..., pairs: n, bandwidth: h, keys_per_round: m}   # keys_per_round optional
//   table: [[p(Z=0|d) ...], [p(Z=1|d) ...], ...]   # k_max + 1 rows
//   prior: [p(Z=0), ..., p(Z=k_max)]                # optional, by counting
//   jaccard_bins: 20                                # optional (all four keys together): Jaccard tables,
//   jaccard_table: [[p(J row 0 | d) ...], ...]      #   jaccard_bins + 1 rows over the same distances,
//   tag_jaccard_table: [[...], ...]                 #   rows as FingerprintModel::jaccardRow()
//   odometry_noise: {rot_per_rot: a, rot_per_trans: b, trans_per_trans: c, trans_per_rot: e, steps: n,
//                    horizon_steps: h}              # optional: learned from the training run's odometry
// Files without the optional keys (written before they existed) load as before.
#pragma once

#include <string>
#include <vector>

#include "rfid_sensor_model/FingerprintModel.h"

namespace rfid_sensor_model {

constexpr int kFingerprintModelFileVersion = 1;

// Writes `path` via a temporary file and a rename. `prior` (p(Z = k), k_max + 1 values) is optional.
void saveFingerprintModel(const std::string& path, const FingerprintModel& model,
                          const std::vector<double>& prior = {});
// Throws std::runtime_error "<file>[:<line>]: <problem>" on a missing file, wrong format or version,
// unknown or missing keys, wrong sizes, negative or non-finite values.
FingerprintModel loadFingerprintModel(const std::string& path, std::vector<double>* prior = nullptr);

}  // namespace rfid_sensor_model
