// All of a bag's /tf and /tf_static in one tf2::BufferCore whose cache spans the whole bag (library
// rfid_sensor_model_ros): an offline twin can then look up e.g. map -> rfid_antenna_top at any stamp of
// the recording, exactly as the live node would have through a tf2_ros::Buffer.
#pragma once

#include <tf2/buffer_core.h>

#include <Eigen/Geometry>
#include <memory>
#include <string>

namespace rfid_sensor_model {

class BagTfBuffer {
 public:
  // Throws std::runtime_error naming the bag if it cannot be opened or holds no transform at all.
  explicit BagTfBuffer(const std::string& bag_path, const std::string& tf_topic = "/tf",
                       const std::string& tf_static_topic = "/tf_static");

  const tf2::BufferCore& buffer() const { return *buffer_; }
  // Header stamps of the first and last dynamic transform (both zero if there are only static ones).
  ros::Time firstStamp() const { return first_; }
  ros::Time lastStamp() const { return last_; }
  std::size_t transformCount() const { return count_; }

  // Pose of `source` in `target` at `stamp` (maps points from source to target). False, with the tf2
  // error in *error, if the transform is not available (unknown frame, extrapolation).
  bool lookup(const std::string& target, const std::string& source, const ros::Time& stamp,
              Eigen::Isometry3d& out, std::string* error = nullptr) const;

 private:
  std::unique_ptr<tf2::BufferCore> buffer_;
  ros::Time first_, last_;
  std::size_t count_ = 0;
};

}  // namespace rfid_sensor_model
