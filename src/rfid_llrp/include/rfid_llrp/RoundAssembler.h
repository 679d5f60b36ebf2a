// Cuts the reader's stream of tag reports into inventory rounds. The driver's ROSpec runs one AISpec per
// round over the configured antennas, and the reader announces the end of each run with an AISpecEvent
// (READER_EVENT_NOTIFICATION) stamped by its clock; the reads of the run come in RO_ACCESS_REPORTs sent at
// the end of the AISpec (ROReportTrigger 1, N = 0). The standard does not fix the order of the report and
// the event, so an ended round without reads waits: a report whose reads were first seen before the end
// belongs to it, one seen after opens the next round, and after `grace` seconds of host time (or at the
// next ROSpec start) the round is closed without reads (a round in which no tag answered is negative
// information, so it is published too). Once a round has shown that this reader sends the report first
// (its reads were there when its end event came) and none has shown the opposite, an end event without
// reads closes an empty round at once. ROS-free.
#pragma once

#include "rfid_llrp/ReaderMessages.h"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace rfid_llrp {

struct RoundRead {
  std::string epc;
  std::uint16_t antenna = 0;
  double rssi_dbm = std::numeric_limits<double>::quiet_NaN();   // Impinj PeakRSSI/100, else PeakRSSI; NaN if none
  double phase_rad = std::numeric_limits<double>::quiet_NaN();  // Impinj RFPhaseAngle * 2 pi / 4096; NaN if none
  double frequency_hz = 0.0;                                    // ChannelIndex via the hop / fixed table; 0 unknown
  bool has_time = false;
  std::uint64_t reader_time_us = 0;  // FirstSeenTimestampUTC (or Uptime), reader clock
};

struct Round {
  std::uint64_t end_us = 0;  // AISpecEvent timestamp: end of the round, reader clock
  bool utc = true;           // end_us is UTC (else the reader's uptime)
  std::vector<RoundRead> reads;
};

// Tag report -> read: the units and conventions of rfid_msgs/TagRead.
RoundRead toRoundRead(const TagReport& t, const FrequencyInformation& frequencies, std::uint8_t hop_table_id);

class RoundAssembler {
 public:
  RoundAssembler(FrequencyInformation frequencies = {}, std::uint8_t hop_table_id = 1, double grace = 0.3)
      : frequencies_(std::move(frequencies)), hop_table_id_(hop_table_id), grace_(grace) {}

  void onReport(const RoAccessReport& report, double host_now, std::vector<Round>& out);
  void onAiSpecEnd(std::uint64_t end_us, bool utc, double host_now, std::vector<Round>& out);
  void onRoSpecStart(std::vector<Round>& out);
  // Closes an ended round whose grace has passed.
  void poll(double host_now, std::vector<Round>& out);
  // Connection lost: the open round is dropped; returns its reads.
  std::size_t reset();

  std::size_t openReads() const { return open_.reads.size(); }

 private:
  void close(std::vector<Round>& out);
  FrequencyInformation frequencies_;
  std::uint8_t hop_table_id_;
  double grace_;
  Round open_;
  bool ended_ = false;
  double ended_at_ = 0.0;
  bool report_first_seen_ = false;  // a round's report came before its end event
  bool event_first_seen_ = false;   // a round's report came after its end event
};

}  // namespace rfid_llrp
