#include "rfid_sensor_model/ros/MercuryBagConversion.h"

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <std_msgs/String.h>

#include <stdexcept>

#include "rfid_sensor_model/MercuryReadParser.h"
#include "rfid_sensor_model/ros/InventoryBagWriter.h"

namespace rfid_sensor_model {

MercuryBagConversionReport convertMercuryBag(const MercuryBagConversionOptions& options) {
  rosbag::Bag in;
  try {
    in.open(options.in, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error(options.in + ": cannot open bag: " + e.what());
  }
  InventoryBagWriter out(options.out, options.output_topic, options.grouper);
  const auto& antennas = options.grouper.antennas;
  MercuryBagConversionReport report;
  rosbag::View view(in);
  for (const rosbag::MessageInstance& m : view) {
    if (m.getTopic() != options.input_topic) {
      // Rounds that ended before this message go first, so the output stays in time order.
      out.advanceTo(m.getTime().toSec());
      if (options.copy_other_topics) {
        out.bag().write(m.getTopic(), m.getTime(), m, m.getConnectionHeader());
        ++report.copied;
      }
      continue;
    }
    const auto msg = m.instantiate<std_msgs::String>();
    if (!msg) throw std::runtime_error(options.in + ": " + options.input_topic + " is not std_msgs/String");
    ++report.strings;
    MercuryRead r;
    TagReadData d;
    if (!parseMercuryRead(msg->data, r) || !toTagRead(r, antennas, m.getTime().toSec(), d)) {
      ++report.bad_strings;
      continue;
    }
    out.addRead(d);
  }
  if (report.strings == 0) throw std::runtime_error(options.in + ": no messages on " + options.input_topic);
  out.commit();
  report.rounds = out.rounds();
  report.late_reads = out.lateReads();
  return report;
}

}  // namespace rfid_sensor_model
