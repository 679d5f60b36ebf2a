#include "SimUhfReaderNode.h"

#include "MessageConversion.h"
#include "rfid_sim_reader/Simulation.h"

namespace rfid_sim_reader {

SimUhfReaderNode::SimUhfReaderNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
    : in_(nh, pnh, readRunConfig(pnh), SimReaderInputs::Reader::kUhf) {
  reader_ = std::make_unique<UhfReader>(in_.scenario.uhf, in_.world, environmentSeed(in_.world, in_.scenario), in_.seed);
  pub_ = nh.advertise<rfid_msgs::Inventory>("rfid/inventory", 20);
  rounds_ = std::make_unique<UhfRoundLoop>(in_.scenario, *reader_);
  ROS_INFO("sim_uhf_reader: %s, %zu antennas, %zu tags, seed %lu", in_.scenario.uhf.model.c_str(),
           rounds_->mounts().size(), in_.world.tags.size(), static_cast<unsigned long>(in_.seed));
}

int SimUhfReaderNode::run() {
  ros::Rate rate(200.0);
  while (ros::ok()) {
    ros::spinOnce();
    rate.sleep();
    if (!rounds_->ready(in_.tf, in_.truth)) {
      ROS_WARN_THROTTLE(5.0, "sim_uhf_reader: waiting for tf base_link -> antenna frames and the true pose");
      continue;
    }
    rounds_->run(in_.truth, [&](const SimInventory& inv) {
      pub_.publish(toInventory(inv, in_.scenario.uhf.model, rounds_->mounts(), "base_link"));
    });
  }
  return 0;
}

}  // namespace rfid_sim_reader
