// inventory_adapter: turns a driver's stream of single reads into rfid_msgs/Inventory rounds (doc/CONTRACTS.md)
// by a time window. Input format "mercury": std_msgs/String "<f>:<EPC>:<RSSI>:<phase deg>:<freq kHz>:<tsH>:<tsL>"
// (LibMercuryRFID and other Mercury API drivers). Reads are stamped with the ROS time of arrival (the
// strings carry no header; with `rosbag play --clock` that is the recording's time).
//
// Parameters (private, defaults in config/inventory_adapter.yaml): input_topic, output_topic, format,
// window, base_frame, reader, antenna_frames, emit_empty_rounds, max_empty_rounds.
#include <ros/ros.h>
#include <rfid_msgs/Inventory.h>
#include <std_msgs/String.h>

#include <vector>

#include "rfid_sensor_model/InventoryGrouper.h"
#include "rfid_sensor_model/MercuryReadParser.h"
#include "rfid_sensor_model/ros/InventoryConversion.h"
#include "rfid_sensor_model/ros/ParamCheck.h"

using namespace rfid_sensor_model;

namespace {

class InventoryAdapter {
 public:
  InventoryAdapter(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    readParamChoice(pnh, "format", "mercury", {"mercury"});
    InventoryGrouperParams p;
    p.window = readParam<double>(pnh, "window", 0.5, 0.001, 3600.0);
    p.base_frame = readParam<std::string>(pnh, "base_frame", "base_link");
    p.reader = readParam<std::string>(pnh, "reader", "thingmagic_mercury");
    p.antennas = readParam<std::vector<std::string>>(pnh, "antenna_frames", {"rfid_antenna"});
    if (p.antennas.empty()) failParam(pnh, "antenna_frames", "must name at least one antenna frame");
    for (const auto& a : p.antennas) {
      if (a.empty()) failParam(pnh, "antenna_frames", "must not contain an empty frame name");
    }
    p.emit_empty_rounds = readParam<bool>(pnh, "emit_empty_rounds", false);
    p.max_empty_rounds = readParam<int>(pnh, "max_empty_rounds", 1000, 0, 1000000);
    if (p.base_frame.empty()) failParam(pnh, "base_frame", "must not be empty");
    antennas_ = p.antennas;
    grouper_ = std::make_unique<InventoryGrouper>(p);
    const std::string input = readParam<std::string>(pnh, "input_topic", "/rfid/rfid_detect");
    const std::string output = readParam<std::string>(pnh, "output_topic", "/rfid/inventory");
    pub_ = nh.advertise<rfid_msgs::Inventory>(output, 100);
    sub_ = nh.subscribe(input, 1000, &InventoryAdapter::onString, this);
    // Closes rounds when reads stop; ROS time, so it follows a played bag's clock.
    timer_ = nh.createTimer(ros::Duration(p.window / 2.0), &InventoryAdapter::onTimer, this);
    ROS_INFO_STREAM("inventory_adapter: " << input << " (mercury strings) -> " << output << ", window " << p.window
                                          << " s, antennas " << p.antennas.size());
  }

 private:
  void onString(const std_msgs::String::ConstPtr& msg) {
    MercuryRead r;
    std::string error;
    if (!parseMercuryRead(msg->data, r, &error)) {
      ++bad_;
      ROS_WARN_STREAM_THROTTLE(5.0, "inventory_adapter: dropped unparsable read " << error << " (" << bad_
                                                                                   << " so far)");
      return;
    }
    TagReadData d;
    if (!toTagRead(r, antennas_, ros::Time::now().toSec(), d)) {
      ++bad_;
      ROS_WARN_STREAM_THROTTLE(5.0, "inventory_adapter: read from port " << r.field << " but only "
                                                                         << antennas_.size() << " antenna_frames");
      return;
    }
    std::vector<InventoryRound> rounds;
    grouper_->add(d, rounds);
    publish(rounds);
  }

  void onTimer(const ros::TimerEvent&) {
    std::vector<InventoryRound> rounds;
    grouper_->advanceTo(ros::Time::now().toSec(), rounds);
    publish(rounds);
  }

  void publish(const std::vector<InventoryRound>& rounds) {
    for (const auto& r : rounds) pub_.publish(toInventoryMsg(r));
  }

  std::vector<std::string> antennas_;
  std::unique_ptr<InventoryGrouper> grouper_;
  ros::Publisher pub_;
  ros::Subscriber sub_;
  ros::Timer timer_;
  long long bad_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "inventory_adapter");
  ros::NodeHandle nh, pnh("~");
  try {
    InventoryAdapter adapter(nh, pnh);
    ros::spin();
  } catch (const ParamError&) {
    return 2;
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("inventory_adapter: " << e.what());
    return 1;
  }
  return 0;
}
