#include "rfid_sensor_model/ros/MercuryBagConversion.h"

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <std_msgs/String.h>

#include <stdexcept>

#include "rfid_sensor_model/MercuryReadParser.h"
#include "rfid_sensor_model/ReaderClockCheck.h"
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
  ReaderClockCheck clock(options.max_clock_skew, options.clock_reanchor_reads);
  const auto& antennas = options.grouper.antennas;
  MercuryBagConversionReport report;
  for (const char* kind : {"malformed_string", "bad_rssi", "unknown_antenna_port", "read_from_past",
                           "read_from_future"}) {
    report.drops.declare(kind);
  }
  auto drop = [&](const char* kind) {
    report.drops.add(kind);
    ++report.bad_strings;
  };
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
    // The node's checks in the node's order (src/nodes/InventoryAdapterNode.cpp).
    MercuryRead r;
    MercuryReadProblem problem = MercuryReadProblem::kNone;
    if (!parseMercuryRead(msg->data, r, nullptr, &problem)) {
      drop(problem == MercuryReadProblem::kBadRssi ? "bad_rssi" : "malformed_string");
      continue;
    }
    if (!(r.rssi >= options.min_rssi && r.rssi <= options.max_rssi)) {
      drop("bad_rssi");
      continue;
    }
    const double t = m.getTime().toSec();
    TagReadData d;
    if (!toTagRead(r, antennas, t, d)) {
      drop("unknown_antenna_port");
      continue;
    }
    if (options.check_reader_clock) {
      const ReaderClockCheck::Result c = clock.check(t, static_cast<double>(r.reader_ms) * 1e-3);
      if (c != ReaderClockCheck::Result::kOk) {
        drop(c == ReaderClockCheck::Result::kFromPast ? "read_from_past" : "read_from_future");
        continue;
      }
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
