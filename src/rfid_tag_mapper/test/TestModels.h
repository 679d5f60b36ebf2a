// Small antenna models built in memory for the tests: every number in them is chosen so that the expected
// weights can be computed by hand.
#pragma once

#include <memory>
#include <vector>

#include <rfid_sensor_model/AntennaModel.h>

namespace rfid_tag_mapper::test {

// 3D detection model over x in [0, 4), y in [-2, 2), z in [-2, 2) with 1 m cells; p(d) = p_inside for
// cells with x < 2 (the near half) and p_far elsewhere.
inline std::shared_ptr<rfid_sensor_model::AntennaModel> nearFarModel(float p_near, float p_far,
                                                                    bool combined = false) {
  rfid_sensor_model::AntennaGrid grid;
  grid.min_corner = Eigen::Vector3d(0.0, -2.0, -2.0);
  grid.cell_size = Eigen::Vector3d(1.0, 1.0, 1.0);
  grid.cells = Eigen::Vector3i(4, 4, 4);
  std::vector<float> p(64), mean, sd;
  for (int c = 0; c < 64; ++c) p[c] = (c % 4) < 2 ? p_near : p_far;
  if (combined) {
    mean.assign(64, -60.0f);
    sd.assign(64, 2.0f);
    for (int c = 0; c < 64; ++c) mean[c] = (c % 4) < 2 ? -50.0f : -70.0f;
  }
  return std::make_shared<rfid_sensor_model::AntennaModel>(
      rfid_sensor_model::ModelDims::k3D,
      combined ? rfid_sensor_model::ModelType::kCombined : rfid_sensor_model::ModelType::kDetection, grid, p,
      mean, sd);
}

// 3D detection model in which p(d) falls with height: z in [-2, -1): 0.1, [-1, 0): 0.4, [0, 1): 0.8,
// [1, 2): 0.2 (x in [0, 4), y in [-2, 2)).
inline std::shared_ptr<rfid_sensor_model::AntennaModel> heightModel() {
  rfid_sensor_model::AntennaGrid grid;
  grid.min_corner = Eigen::Vector3d(0.0, -2.0, -2.0);
  grid.cell_size = Eigen::Vector3d(1.0, 1.0, 1.0);
  grid.cells = Eigen::Vector3i(4, 4, 4);
  const float by_z[4] = {0.1f, 0.4f, 0.8f, 0.2f};
  std::vector<float> p(64);
  for (int c = 0; c < 64; ++c) p[c] = by_z[c / 16];
  return std::make_shared<rfid_sensor_model::AntennaModel>(rfid_sensor_model::ModelDims::k3D,
                                                           rfid_sensor_model::ModelType::kDetection, grid, p,
                                                           std::vector<float>{}, std::vector<float>{});
}

// 3D detection model with 0.5 m cells over x in [0, 4), y, z in [-2, 2): p(d) = 0.9 in the column
// x in [1, 1.5), y in [0, 0.5), z in [-1, 0.5), 0 (the floor) elsewhere.
inline std::shared_ptr<rfid_sensor_model::AntennaModel> spotModel() {
  rfid_sensor_model::AntennaGrid grid;
  grid.min_corner = Eigen::Vector3d(0.0, -2.0, -2.0);
  grid.cell_size = Eigen::Vector3d(0.5, 0.5, 0.5);
  grid.cells = Eigen::Vector3i(8, 8, 8);
  std::vector<float> p(512, 0.0f);
  for (int iz = 2; iz <= 4; ++iz) p[2 + 8 * (4 + 8 * iz)] = 0.9f;
  return std::make_shared<rfid_sensor_model::AntennaModel>(rfid_sensor_model::ModelDims::k3D,
                                                           rfid_sensor_model::ModelType::kDetection, grid, p,
                                                           std::vector<float>{}, std::vector<float>{});
}

}  // namespace rfid_tag_mapper::test