#include "rfid_sensor_model/ros/CsvBagImport.h"

#include <geometry_msgs/TransformStamped.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>

#include "rfid_core/CsvPoseLog.h"
#include "rfid_sensor_model/CsvReadLog.h"
#include "rfid_sensor_model/ros/InventoryBagWriter.h"

namespace rfid_sensor_model {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> items;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, separator)) {
    item = trim(item);
    if (!item.empty()) items.push_back(item);
  }
  return items;
}

geometry_msgs::TransformStamped transform(const std::string& parent, const std::string& child, double stamp,
                                          double x, double y, double z, double roll, double pitch, double yaw) {
  geometry_msgs::TransformStamped t;
  t.header.frame_id = parent;
  t.header.stamp = ros::Time(stamp);
  t.child_frame_id = child;
  t.transform.translation.x = x;
  t.transform.translation.y = y;
  t.transform.translation.z = z;
  // Z-Y-X (yaw, pitch, roll) as in URDF / tf2::Quaternion::setRPY.
  const double cr = std::cos(roll / 2), sr = std::sin(roll / 2), cp = std::cos(pitch / 2),
               sp = std::sin(pitch / 2), cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
  t.transform.rotation.w = cr * cp * cy + sr * sp * sy;
  t.transform.rotation.x = sr * cp * cy - cr * sp * sy;
  t.transform.rotation.y = cr * sp * cy + sr * cp * sy;
  t.transform.rotation.z = cr * cp * sy - sr * sp * cy;
  return t;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> parseAntennaFrameMap(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> map;
  for (const auto& item : split(text, ',')) {
    const auto eq = item.find('=');
    const std::string name = eq == std::string::npos ? "" : trim(item.substr(0, eq));
    const std::string frame = eq == std::string::npos ? "" : trim(item.substr(eq + 1));
    if (name.empty() || frame.empty()) {
      throw std::invalid_argument("antenna frame map item '" + item + "' is not <name>=<frame>");
    }
    for (const auto& m : map) {
      if (m.first == name) throw std::invalid_argument("antenna '" + name + "' mapped twice");
    }
    map.emplace_back(name, frame);
  }
  return map;
}

std::vector<AntennaMountSpec> parseAntennaMounts(const std::string& text) {
  std::vector<AntennaMountSpec> mounts;
  for (const auto& item : split(text, ';')) {
    const auto colon = item.find(':');
    AntennaMountSpec m;
    m.frame = colon == std::string::npos ? "" : trim(item.substr(0, colon));
    const std::vector<std::string> numbers =
        colon == std::string::npos ? std::vector<std::string>() : split(item.substr(colon + 1), ',');
    if (m.frame.empty() || (numbers.size() != 4 && numbers.size() != 6)) {
      throw std::invalid_argument("antenna tf '" + item + "' is not <frame>:x,y,z,yaw or <frame>:x,y,z,roll,pitch,yaw");
    }
    double v[6] = {0, 0, 0, 0, 0, 0};
    for (std::size_t i = 0; i < numbers.size(); ++i) {
      char* end = nullptr;
      v[i] = std::strtod(numbers[i].c_str(), &end);
      if (*end != '\0' || !std::isfinite(v[i])) {
        throw std::invalid_argument("antenna tf '" + item + "': '" + numbers[i] + "' is not a finite number");
      }
    }
    m.x = v[0];
    m.y = v[1];
    m.z = v[2];
    if (numbers.size() == 4) {
      m.yaw = v[3];
    } else {
      m.roll = v[3];
      m.pitch = v[4];
      m.yaw = v[5];
    }
    for (const auto& o : mounts) {
      if (o.frame == m.frame) throw std::invalid_argument("antenna tf for '" + m.frame + "' given twice");
    }
    mounts.push_back(m);
  }
  return mounts;
}

CsvBagImportReport importCsvBag(const CsvBagImportOptions& options) {
  const CsvReadLog reads = CsvReadLog::read(options.reads);
  const rfid_core::CsvPoseLog poses = rfid_core::CsvPoseLog::read(options.poses);
  if (options.map_frame.empty() || options.grouper.base_frame.empty()) {
    throw std::runtime_error("the map and base frames must not be empty");
  }

  // Antenna names -> frames; the rounds query every frame.
  std::map<std::string, std::string> frame_of;
  CsvBagImportReport report;
  if (options.antenna_frames.empty()) {
    for (const auto& a : reads.antennas()) frame_of[a] = a;
    report.frames = reads.antennas();
  } else {
    for (const auto& [name, frame] : options.antenna_frames) {
      frame_of[name] = frame;
      if (std::find(report.frames.begin(), report.frames.end(), frame) == report.frames.end()) {
        report.frames.push_back(frame);
      }
    }
    for (const auto& r : reads.reads()) {
      if (frame_of.count(r.antenna) == 0) {
        throw std::runtime_error(options.reads + ":" + std::to_string(r.line) + ": antenna '" + r.antenna +
                                 "' is not in the antenna frame map (--antenna-frames)");
      }
    }
  }
  for (const auto& frame : report.frames) {
    const bool mounted = std::any_of(options.antenna_tfs.begin(), options.antenna_tfs.end(),
                                     [&](const AntennaMountSpec& m) { return m.frame == frame; });
    if (!mounted) throw std::runtime_error("antenna frame '" + frame + "' has no mount (--antenna-tf " + frame + ":x,y,z,yaw)");
  }
  for (const auto& m : options.antenna_tfs) {
    if (std::find(report.frames.begin(), report.frames.end(), m.frame) == report.frames.end()) {
      throw std::runtime_error("--antenna-tf names frame '" + m.frame + "', which no read uses");
    }
  }

  InventoryGrouperParams grouper = options.grouper;
  grouper.antennas = report.frames;
  InventoryBagWriter out(options.out, options.inventory_topic, grouper);

  const double first = std::min(reads.reads().front().stamp, poses.poses().front().stamp);
  tf2_msgs::TFMessage statics;
  for (const auto& m : options.antenna_tfs) {
    statics.transforms.push_back(
        transform(options.grouper.base_frame, m.frame, first, m.x, m.y, m.z, m.roll, m.pitch, m.yaw));
  }
  out.bag().write("/tf_static", ros::Time(first), statics);

  // Merge both logs in time order; at equal stamps the pose goes first (a read's tf is then available).
  const auto& rs = reads.reads();
  const auto& ps = poses.poses();
  std::size_t i = 0, j = 0;
  while (i < rs.size() || j < ps.size()) {
    if (j < ps.size() && (i >= rs.size() || ps[j].stamp <= rs[i].stamp)) {
      const rfid_core::CsvPose& p = ps[j++];
      out.advanceTo(p.stamp);
      tf2_msgs::TFMessage tf;
      tf.transforms.push_back(
          transform(options.map_frame, options.grouper.base_frame, p.stamp, p.x, p.y, 0.0, 0.0, 0.0, p.yaw));
      out.bag().write("/tf", ros::Time(p.stamp), tf);
      continue;
    }
    const CsvRead& r = rs[i++];
    TagReadData d;
    d.epc = r.epc;
    d.antenna = frame_of.at(r.antenna);
    d.rssi = r.rssi;
    d.phase = r.phase;
    d.frequency = r.frequency;
    d.stamp = r.stamp;
    if (r.stamp < ps.front().stamp || r.stamp > ps.back().stamp) ++report.reads_outside_poses;
    out.addRead(d);
  }
  out.commit();
  report.reads = static_cast<long long>(rs.size());
  report.poses = static_cast<long long>(ps.size());
  report.rounds = out.rounds();
  report.late_reads = out.lateReads();
  return report;
}

}  // namespace rfid_sensor_model
