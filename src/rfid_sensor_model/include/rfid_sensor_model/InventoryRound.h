// ROS-free mirror of rfid_msgs/Inventory: what every estimator core consumes. The node wrappers and the
// offline twins convert messages to this type (rfid_sensor_model/ros/InventoryConversion.h).
#pragma once

#include <string>
#include <vector>

namespace rfid_sensor_model {

struct TagReadData {
  std::string epc;        // upper-case hex
  std::string antenna;    // antenna frame id
  double rssi = 0.0;      // dBm, NaN if none
  double phase = 0.0;     // rad, NaN if none
  double frequency = 0.0; // Hz, 0 if unknown
  double stamp = 0.0;     // s (ROS time as seconds); the round's stamp if the read has none
};

struct InventoryRound {
  double stamp = 0.0;                // s, end of the round
  std::string base_frame;            // header.frame_id
  std::string reader;
  std::vector<std::string> antennas; // queried in this round
  std::vector<TagReadData> reads;
};

}  // namespace rfid_sensor_model
