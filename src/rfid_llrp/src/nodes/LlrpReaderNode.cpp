#include "LlrpReaderNode.h"

#include <rfid_msgs/Inventory.h>

#include <algorithm>

#include "rfid_core/ros/ParameterReading.h"
#include "rfid_llrp/LlrpReaderConfig.h"

namespace rfid_llrp {

using rfid_sensor_model::ReaderClockCheck;

LlrpReaderNode::LlrpReaderNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  LlrpReaderConfig settings;
  rfid_core::readConfig(pnh, settings);
  const LlrpClientConfig c = settings.clientConfig();
  for (std::size_t i = 0; i < settings.antenna_ports.size(); ++i) {
    antennas_.push_back({static_cast<std::uint16_t>(settings.antenna_ports[i]), settings.antenna_frames[i]});
  }
  reader_clock_ = settings.clock == "reader";
  const double skew = settings.max_clock_skew;
  const int reanchor = settings.clock_reanchor_rounds;
  base_frame_ = settings.base_frame;
  reader_ = settings.reader;
  const std::string output = settings.output_topic;
  const double diagnostics_period = settings.diagnostics_period;
  config_ = c;

  clock_check_ = std::make_unique<ReaderClockCheck>(skew, reanchor);
  diagnostics_ = std::make_unique<rfid_core::NodeDiagnostics>(
      nh, pnh, reader_, "llrp reader", [this](diagnostic_updater::DiagnosticStatusWrapper& s) { fillStatus(s); },
      diagnostics_period);
  for (const char* kind : {"round_from_past", "round_from_future", "no_clock", "unknown_antenna_port", "empty_epc",
                           "reads_of_unfinished_round", "rounds_while_disconnected", "malformed_message"}) {
    diagnostics_->declare(kind);
  }
  pub_ = nh.advertise<rfid_msgs::Inventory>(output, 100);

  LlrpClientCallbacks cb;
  cb.round = [this](Round&& r, double arrival) { onRound(std::move(r), arrival); };
  cb.connected = [this](const ReaderCapabilities& caps, double tx_dbm, bool impinj) {
    tx_power_ = static_cast<float>(tx_dbm);
    impinj_ = impinj;
    ROS_INFO_STREAM("llrp_reader: session with " << config_.host << ":" << config_.port << " (manufacturer "
                    << caps.manufacturer << ", model " << caps.model << ", firmware '" << caps.firmware << "', "
                    << caps.max_antennas << " antennas, tx power " << tx_dbm << " dBm, Impinj extensions "
                    << (impinj ? "on" : "off") << ")");
  };
  cb.disconnected = [this](const std::string& reason, std::size_t lost) {
    ROS_WARN_STREAM("llrp_reader: connection lost (" << reason << "); reconnecting");
    if (lost > 0) diagnostics_->drop("reads_of_unfinished_round", reason, lost);
    std::lock_guard<std::mutex> lock(mutex_);
    after_reconnect_ = true;
  };
  cb.refusal = [this](const std::string& request, const LlrpStatus& s) {
    ROS_ERROR_STREAM("llrp_reader: the reader refused " << request << ": " << s.text());
    std::lock_guard<std::mutex> lock(mutex_);
    last_refusal_ = request + ": " + s.text();
  };
  cb.problem = [this](const std::string& what) {
    if (what.rfind("undecodable", 0) == 0) {
      diagnostics_->drop("malformed_message", what);
    } else {
      ROS_WARN_STREAM_THROTTLE(10.0, "llrp_reader: " << what);
    }
  };
  cb.info = [](const std::string& what) { ROS_INFO_STREAM("llrp_reader: " << what); };
  client_ = std::make_unique<LlrpClient>(config_, cb, [] { return ros::Time::now().toSec(); });
  thread_ = std::thread([this] { client_->run(stop_); });
  ROS_INFO_STREAM("llrp_reader: " << config_.host << ":" << config_.port << ", " << antennas_.size()
                  << " antennas, rounds of " << config_.round_duration_s << " s -> " << output
                  << ", clock " << (reader_clock_ ? "reader" : "offset"));
}

LlrpReaderNode::~LlrpReaderNode() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();  // STOP_ROSPEC, DELETE_ROSPEC, CLOSE_CONNECTION
}

void LlrpReaderNode::onRound(Round&& r, double arrival) {
  if (arrival <= 0.0) {
    diagnostics_->drop("no_clock", "ROS time is 0 (use_sim_time without /clock?)");
    return;
  }
  const double reader_time = 1e-6 * static_cast<double>(r.end_us);
  double offset = 0.0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // A new session may be a rebooted reader with a new clock (uptime from 0): learn the offset anew
    // from its first round instead of dropping clock_reanchor_rounds rounds.
    if (after_reconnect_) clock_check_->reset();
    const ReaderClockCheck::Result c = clock_check_->check(arrival, reader_time);
    if (c != ReaderClockCheck::Result::kOk) {
      const bool past = c == ReaderClockCheck::Result::kFromPast;
      diagnostics_->drop(past ? "round_from_past" : "round_from_future",
                         "round end " + std::to_string(reader_time) + " s (reader clock) arrived at " +
                             std::to_string(arrival) + " s, off the usual offset by more than max_clock_skew");
      return;
    }
    offset = reader_clock_ ? 0.0 : clock_check_->offset();
    // Rounds lost while the connection was down: the gap to the last round in round periods.
    if (after_reconnect_ && have_last_ && period_ > 0.0) {
      const double gap = reader_time - last_end_;
      const long missed = std::lround(gap / period_) - 1;
      if (missed > 0) {
        lost_rounds_ += static_cast<std::uint64_t>(missed);
        diagnostics_->drop("rounds_while_disconnected",
                           std::to_string(missed) + " rounds (" + std::to_string(gap) + " s without rounds)",
                           static_cast<std::uint64_t>(missed));
      }
    } else if (have_last_) {
      const double p = reader_time - last_end_;
      if (p > 0.0) period_ = period_ == 0.0 ? p : 0.9 * period_ + 0.1 * p;
    }
    after_reconnect_ = false;
    have_last_ = true;
    last_end_ = reader_time;
  }
  rfid_msgs::Inventory inv;
  std::size_t unknown = 0, empty = 0;
  toInventory(r, antennas_, base_frame_, reader_, tx_power_, offset, inv, unknown, empty);
  if (unknown > 0) diagnostics_->drop("unknown_antenna_port", "reads from a port not in antenna_ports", unknown);
  if (empty > 0) diagnostics_->drop("empty_epc", "EPCData of 0 bits", empty);
  ++published_;
  reads_ += inv.reads.size();
  pub_.publish(inv);
}

void LlrpReaderNode::fillStatus(diagnostic_updater::DiagnosticStatusWrapper& s) {
  const LlrpClientCounters& c = client_->counters();
  const bool up = client_->connected();
  if (!up) s.summary(diagnostic_msgs::DiagnosticStatus::WARN, "not connected to " + config_.host);
  if (c.refusals > 0 && up) {
    s.summary(diagnostic_msgs::DiagnosticStatus::WARN, "connected; the reader refused " +
                                                          std::to_string(c.refusals.load()) + " requests");
  }
  s.add("connected", up);
  s.add("host", config_.host + ":" + std::to_string(config_.port));
  s.add("impinj_extensions", impinj_.load());
  s.add("sessions", c.connections.load());
  s.add("reconnects", c.disconnects.load());
  s.add("connection_failures", c.connection_failures.load());
  s.add("refusals", c.refusals.load());
  s.add("reader_exceptions", c.reader_exceptions.load());
  s.add("keepalives", c.keepalives.load());
  s.add("reports", c.reports.load());
  s.add("rospec_restarts", c.rospec_restarts.load());
  s.add("rounds_published", published_.load());
  s.add("reads_published", reads_.load());
  std::lock_guard<std::mutex> lock(mutex_);
  s.add("rounds_lost_while_disconnected", lost_rounds_);
  s.add("round_period_s", period_);
  s.add("reader_clock_offset_s", clock_check_->offset());
  s.add("reader_clock_reanchors", clock_check_->reanchors());
  s.add("last_refusal", last_refusal_);
}

}  // namespace rfid_llrp
