#include "rfid_llrp/RoundAssembler.h"

namespace rfid_llrp {

RoundRead toRoundRead(const TagReport& t, const FrequencyInformation& frequencies, std::uint8_t hop_table_id) {
  RoundRead r;
  r.epc = epcHex(t.epc);
  r.antenna = t.antenna_id;
  if (t.has_impinj_rssi) {
    r.rssi_dbm = t.impinj_rssi_dbm100 / 100.0;
  } else if (t.has_peak_rssi) {
    r.rssi_dbm = t.peak_rssi_dbm;
  }
  if (t.has_impinj_phase) r.phase_rad = impinjPhaseToRad(t.impinj_phase);
  r.frequency_hz = frequencies.frequencyHz(t.channel_index, hop_table_id);
  if (t.has_first_seen_utc) {
    r.has_time = true;
    r.reader_time_us = t.first_seen_utc_us;
  } else if (t.has_first_seen_uptime) {
    r.has_time = true;
    r.reader_time_us = t.first_seen_uptime_us;
  }
  return r;
}

void RoundAssembler::close(std::vector<Round>& out) {
  out.push_back(std::move(open_));
  open_ = Round{};
  ended_ = false;
}

void RoundAssembler::onReport(const RoAccessReport& report, double host_now, std::vector<Round>& out) {
  (void)host_now;
  for (const TagReport& t : report.tags) {
    RoundRead r = toRoundRead(t, frequencies_, hop_table_id_);
    // A read first seen after the end of the waiting round belongs to the next round.
    if (ended_ && r.has_time && r.reader_time_us > open_.end_us) close(out);
    open_.reads.push_back(std::move(r));
  }
  if (ended_ && !report.tags.empty()) {
    event_first_seen_ = true;
    close(out);
  }
}

void RoundAssembler::onAiSpecEnd(std::uint64_t end_us, bool utc, double host_now, std::vector<Round>& out) {
  if (ended_) close(out);  // the previous round got no reads
  open_.end_us = end_us;
  open_.utc = utc;
  ended_ = true;
  ended_at_ = host_now;
  if (!open_.reads.empty()) {  // its report came first
    report_first_seen_ = true;
    close(out);
  } else if (report_first_seen_ && !event_first_seen_) {
    close(out);  // this reader reports before the event: no report is coming
  }
}

void RoundAssembler::onRoSpecStart(std::vector<Round>& out) {
  if (ended_) close(out);
}

void RoundAssembler::poll(double host_now, std::vector<Round>& out) {
  if (ended_ && host_now - ended_at_ >= grace_) close(out);
}

std::size_t RoundAssembler::reset() {
  const std::size_t n = open_.reads.size();
  open_ = Round{};
  ended_ = false;
  return n;
}

}  // namespace rfid_llrp
