#include "rfid_sensor_model/ros/InventoryBagWriter.h"

#include <cstdio>
#include <stdexcept>

#include "rfid_sensor_model/ros/InventoryConversion.h"

namespace rfid_sensor_model {

InventoryBagWriter::InventoryBagWriter(const std::string& out, const std::string& topic,
                                       const InventoryGrouperParams& grouper)
    : out_(out), tmp_(out + ".tmp"), topic_(topic), grouper_(grouper) {
  try {
    bag_.open(tmp_, rosbag::bagmode::Write);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error(tmp_ + ": cannot write bag: " + e.what());
  }
  bag_.setCompression(rosbag::compression::LZ4);
}

InventoryBagWriter::~InventoryBagWriter() {
  if (committed_) return;
  try {
    bag_.close();
  } catch (...) {  // a destructor must not throw; the file is removed anyway
  }
  std::remove(tmp_.c_str());
}

void InventoryBagWriter::writeRounds() {
  for (const auto& r : pending_) bag_.write(topic_, ros::Time(r.stamp), toInventoryMsg(r));
  rounds_ += static_cast<long long>(pending_.size());
  pending_.clear();
}

void InventoryBagWriter::addRead(const TagReadData& read) {
  grouper_.add(read, pending_);
  writeRounds();
}

void InventoryBagWriter::advanceTo(double t) {
  grouper_.advanceTo(t, pending_);
  writeRounds();
}

void InventoryBagWriter::commit() {
  grouper_.flush(pending_);
  writeRounds();
  bag_.close();
  if (std::rename(tmp_.c_str(), out_.c_str()) != 0) {
    std::remove(tmp_.c_str());
    throw std::runtime_error(out_ + ": cannot rename from " + tmp_);
  }
  committed_ = true;
}

}  // namespace rfid_sensor_model
