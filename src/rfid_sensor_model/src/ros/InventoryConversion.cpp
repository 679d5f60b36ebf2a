#include "rfid_sensor_model/ros/InventoryConversion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rfid_sensor_model/TagWorld.h"

namespace rfid_sensor_model {

namespace {
bool finiteOrNaN(double v) { return std::isfinite(v) || std::isnan(v); }
}  // namespace

bool toInventoryRound(const rfid_msgs::Inventory& msg, InventoryRound& out, std::string* error) {
  auto fail = [&](const std::string& what) {
    if (error != nullptr) *error = "inventory at " + std::to_string(msg.header.stamp.toSec()) + ": " + what;
    return false;
  };
  if (msg.header.stamp.isZero()) return fail("header.stamp is zero");
  if (msg.antennas.empty()) return fail("no antennas queried (antennas is empty)");
  for (std::size_t i = 0; i < msg.antennas.size(); ++i) {
    if (msg.antennas[i].empty()) return fail("antennas[" + std::to_string(i) + "] is empty");
    if (std::find(msg.antennas.begin(), msg.antennas.begin() + i, msg.antennas[i]) != msg.antennas.begin() + i) {
      return fail("antenna '" + msg.antennas[i] + "' listed twice");
    }
  }
  InventoryRound round;
  round.stamp = msg.header.stamp.toSec();
  round.base_frame = msg.header.frame_id;
  round.reader = msg.reader;
  round.antennas = msg.antennas;
  round.reads.reserve(msg.reads.size());
  for (std::size_t i = 0; i < msg.reads.size(); ++i) {
    const rfid_msgs::TagRead& r = msg.reads[i];
    const std::string where = "reads[" + std::to_string(i) + "]";
    TagReadData d;
    if (!normalizeEpc(r.epc, d.epc)) return fail(where + ".epc '" + r.epc + "' is not a non-empty hex string");
    if (std::find(msg.antennas.begin(), msg.antennas.end(), r.antenna) == msg.antennas.end()) {
      return fail(where + ".antenna '" + r.antenna + "' is not among the queried antennas");
    }
    if (!finiteOrNaN(r.rssi)) return fail(where + ".rssi is infinite");
    if (!finiteOrNaN(r.phase)) return fail(where + ".phase is infinite");
    if (!std::isfinite(r.frequency) || r.frequency < 0.0) return fail(where + ".frequency must be finite and >= 0");
    d.antenna = r.antenna;
    d.rssi = r.rssi;
    d.phase = r.phase;
    d.frequency = r.frequency;
    d.stamp = r.stamp.isZero() ? round.stamp : r.stamp.toSec();
    round.reads.push_back(std::move(d));
  }
  out = std::move(round);
  return true;
}

InventoryRound toInventoryRound(const rfid_msgs::Inventory& msg) {
  InventoryRound round;
  std::string error;
  if (!toInventoryRound(msg, round, &error)) throw std::invalid_argument(error);
  return round;
}

rfid_msgs::Inventory toInventoryMsg(const InventoryRound& round) {
  rfid_msgs::Inventory msg;
  msg.header.stamp.fromSec(round.stamp);
  msg.header.frame_id = round.base_frame;
  msg.reader = round.reader;
  msg.antennas = round.antennas;
  msg.tx_power = std::nanf("");
  msg.reads.reserve(round.reads.size());
  for (const auto& d : round.reads) {
    rfid_msgs::TagRead r;
    r.epc = d.epc;
    r.antenna = d.antenna;
    r.rssi = static_cast<float>(d.rssi);
    r.phase = static_cast<float>(d.phase);
    r.frequency = d.frequency;
    r.stamp.fromSec(d.stamp);
    msg.reads.push_back(std::move(r));
  }
  return msg;
}

}  // namespace rfid_sensor_model
