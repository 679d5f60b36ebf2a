#include "InventoryFromRound.h"

namespace rfid_llrp {

void toInventory(const Round& round, const std::vector<AntennaFrame>& antennas, const std::string& base_frame,
                 const std::string& reader, float tx_power_dbm, double offset_s, rfid_msgs::Inventory& out,
                 std::size_t& unknown_port, std::size_t& empty_epc) {
  unknown_port = 0;
  empty_epc = 0;
  out.header.stamp = ros::Time(1e-6 * static_cast<double>(round.end_us) + offset_s);
  out.header.frame_id = base_frame;
  out.reader = reader;
  out.tx_power = tx_power_dbm;
  out.antennas.clear();
  for (const AntennaFrame& a : antennas) out.antennas.push_back(a.frame);
  out.reads.clear();
  out.reads.reserve(round.reads.size());
  for (const RoundRead& r : round.reads) {
    if (r.epc.empty()) {
      ++empty_epc;
      continue;
    }
    const AntennaFrame* frame = nullptr;
    for (const AntennaFrame& a : antennas) {
      if (a.port == r.antenna) frame = &a;
    }
    if (!frame) {
      ++unknown_port;
      continue;
    }
    rfid_msgs::TagRead t;
    t.epc = r.epc;
    t.antenna = frame->frame;
    t.rssi = static_cast<float>(r.rssi_dbm);
    t.phase = static_cast<float>(r.phase_rad);
    t.frequency = r.frequency_hz;
    if (r.has_time) t.stamp = ros::Time(1e-6 * static_cast<double>(r.reader_time_us) + offset_s);
    out.reads.push_back(std::move(t));
  }
}

}  // namespace rfid_llrp
