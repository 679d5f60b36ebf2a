#include "rfid_sensor_model/ros/MercuryBagConversion.h"

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <std_msgs/String.h>

#include <cstdio>
#include <stdexcept>

#include "rfid_sensor_model/MercuryReadParser.h"
#include "rfid_sensor_model/ros/InventoryConversion.h"

namespace rfid_sensor_model {

MercuryBagConversionReport convertMercuryBag(const MercuryBagConversionOptions& options) {
  rosbag::Bag in;
  try {
    in.open(options.in, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error(options.in + ": cannot open bag: " + e.what());
  }
  const std::string tmp = options.out + ".tmp";
  rosbag::Bag out(tmp, rosbag::bagmode::Write);
  out.setCompression(rosbag::compression::LZ4);
  InventoryGrouper grouper(options.grouper);
  const auto& antennas = options.grouper.antennas;
  MercuryBagConversionReport report;
  std::vector<InventoryRound> rounds;
  auto write_rounds = [&]() {
    for (const auto& r : rounds) out.write(options.output_topic, ros::Time(r.stamp), toInventoryMsg(r));
    report.rounds += static_cast<long long>(rounds.size());
    rounds.clear();
  };
  rosbag::View view(in);
  for (const rosbag::MessageInstance& m : view) {
    if (m.getTopic() != options.input_topic) {
      // Rounds that ended before this message go first, so the output stays in time order.
      grouper.advanceTo(m.getTime().toSec(), rounds);
      write_rounds();
      if (options.copy_other_topics) {
        out.write(m.getTopic(), m.getTime(), m, m.getConnectionHeader());
        ++report.copied;
      }
      continue;
    }
    const auto msg = m.instantiate<std_msgs::String>();
    if (!msg) throw std::runtime_error(options.in + ": " + options.input_topic + " is not std_msgs/String");
    ++report.strings;
    MercuryRead r;
    if (!parseMercuryRead(msg->data, r)) {
      ++report.bad_strings;
      continue;
    }
    TagReadData d;
    if (!toTagRead(r, antennas, m.getTime().toSec(), d)) {
      ++report.bad_strings;
      continue;
    }
    grouper.add(d, rounds);
    write_rounds();
  }
  grouper.flush(rounds);
  write_rounds();
  report.late_reads = grouper.lateReads();
  out.close();
  if (report.strings == 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(options.in + ": no messages on " + options.input_topic);
  }
  if (std::rename(tmp.c_str(), options.out.c_str()) != 0) {
    throw std::runtime_error(options.out + ": cannot rename from " + tmp);
  }
  return report;
}

}  // namespace rfid_sensor_model
