#include "SimHfReaderNode.h"

#include "MessageConversion.h"
#include "rfid_sim_reader/Simulation.h"

namespace rfid_sim_reader {

SimHfReaderNode::SimHfReaderNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
    : in_(nh, pnh, readRunConfig(pnh), SimReaderInputs::Reader::kHf) {
  reader_ = std::make_unique<HfReader>(in_.scenario.hf, in_.world, environmentSeed(in_.world, in_.scenario), in_.seed);
  pub_ = nh.advertise<rfid_msgs::Inventory>("rfid/floor_reads", 50);
  mount_ = in_.scenario.hf_antenna;
}

int SimHfReaderNode::run() {
  ros::Rate rate(500.0);
  while (ros::ok()) {
    ros::spinOnce();
    rate.sleep();
    if (!have_mount_) have_mount_ = lookupMount(in_.tf, "base_link", mount_.frame, mount_.pose);
    if (!have_mount_) {
      ROS_WARN_THROTTLE(5.0, "sim_hf_reader: waiting for tf base_link -> %s", mount_.frame.c_str());
      continue;
    }
    if (!in_.truth.ready()) continue;
    const PoseHistory& history = in_.truth.history();
    if (next_poll_ < 0.0) next_poll_ = history.newest();
    while (history.newest() >= next_poll_) {
      const SimFloorRead r = reader_->poll(next_poll_, history.at(next_poll_).isometry() * mount_.pose,
                                           history.at(next_poll_ - in_.scenario.hf.read_time_s).isometry() * mount_.pose);
      pending_.push_back(r);
      if (r.duplicate) {
        SimFloorRead copy = r;
        copy.stamp += 0.001;
        pending_.push_back(copy);
      }
      next_poll_ += in_.scenario.hf.poll_period_s;
    }
    const double now = ros::Time::now().toSec();
    while (!pending_.empty() && pending_.front().stamp <= now) {
      pub_.publish(toFloorReads(pending_.front(), in_.scenario.hf.model, mount_.frame, "base_link"));
      pending_.pop_front();
    }
  }
  return 0;
}

}  // namespace rfid_sim_reader
