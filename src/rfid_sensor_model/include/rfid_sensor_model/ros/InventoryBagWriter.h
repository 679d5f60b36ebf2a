// Writes the rounds an InventoryGrouper completes into a new bag (library rfid_sensor_model_ros): what the
// offline converters of single-read logs share (convert_mercury_bag for Mercury strings in a bag,
// import_csv for CSV logs). The bag is written to `<out>.tmp` and renamed onto `<out>` by commit(), so a
// failed conversion never leaves a half bag under the final name.
#pragma once

#include <rosbag/bag.h>

#include <string>
#include <vector>

#include "rfid_sensor_model/InventoryGrouper.h"

namespace rfid_sensor_model {

class InventoryBagWriter {
 public:
  // Opens `<out>.tmp` (LZ4); throws std::runtime_error naming the file if that fails and
  // std::invalid_argument on bad grouper parameters.
  InventoryBagWriter(const std::string& out, const std::string& topic, const InventoryGrouperParams& grouper);
  // Removes the temporary bag unless commit() succeeded.
  ~InventoryBagWriter();
  InventoryBagWriter(const InventoryBagWriter&) = delete;
  InventoryBagWriter& operator=(const InventoryBagWriter&) = delete;

  // Groups the read; rounds it completes are written (bag time = round stamp).
  void addRead(const TagReadData& read);
  // The stream reached t: rounds that ended at or before t are written (keeps the bag in time order
  // when other messages are interleaved).
  void advanceTo(double t);
  // For the other topics.
  rosbag::Bag& bag() { return bag_; }

  // Closes the open round and the bag and renames it onto `out`; throws std::runtime_error on failure.
  void commit();

  long long rounds() const { return rounds_; }
  long long lateReads() const { return grouper_.lateReads(); }

 private:
  void writeRounds();

  std::string out_, tmp_, topic_;
  rosbag::Bag bag_;
  InventoryGrouper grouper_;
  std::vector<InventoryRound> pending_;
  long long rounds_ = 0;
  bool committed_ = false;
};

}  // namespace rfid_sensor_model
