#include "rfid_sensor_model/ros/BagTfBuffer.h"

#include "rfid_core/ros/PoseConversion.h"

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include <stdexcept>
#include <vector>

namespace rfid_sensor_model {

BagTfBuffer::BagTfBuffer(const std::string& bag_path, const std::string& tf_topic,
                         const std::string& tf_static_topic) {
  rosbag::Bag bag;
  try {
    bag.open(bag_path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error(bag_path + ": cannot open bag: " + e.what());
  }
  // Two passes over memory, not over the bag: the cache must span the transforms' header stamps, which
  // are only known after reading them (a simulated clock need not match the bag's record time).
  std::vector<std::pair<geometry_msgs::TransformStamped, bool>> transforms;
  rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{tf_topic, tf_static_topic}));
  for (const rosbag::MessageInstance& m : view) {
    const auto msg = m.instantiate<tf2_msgs::TFMessage>();
    if (!msg) continue;
    const bool is_static = m.getTopic() == tf_static_topic;
    for (const auto& t : msg->transforms) {
      transforms.emplace_back(t, is_static);
      if (is_static) continue;
      if (first_.isZero() || t.header.stamp < first_) first_ = t.header.stamp;
      if (t.header.stamp > last_) last_ = t.header.stamp;
    }
  }
  if (transforms.empty()) {
    throw std::runtime_error(bag_path + ": no transforms on " + tf_topic + " or " + tf_static_topic);
  }
  const double span = (last_ - first_).toSec();
  buffer_ = std::make_unique<tf2::BufferCore>(ros::Duration(span + 10.0));
  for (const auto& [t, is_static] : transforms) {
    try {
      if (buffer_->setTransform(t, "bag", is_static)) ++count_;
    } catch (const std::exception&) {
      // setTransform reports bad transforms (NaN, self-loops) itself and returns false in tf2 0.7.
    }
  }
}

bool BagTfBuffer::lookup(const std::string& target, const std::string& source, const ros::Time& stamp,
                         Eigen::Isometry3d& out, std::string* error) const {
  try {
    const geometry_msgs::TransformStamped t = buffer_->lookupTransform(target, source, stamp);
    out = rfid_core::toIsometry(t.transform);
    return true;
  } catch (const tf2::TransformException& e) {
    if (error != nullptr) *error = e.what();
    return false;
  }
}

}  // namespace rfid_sensor_model
