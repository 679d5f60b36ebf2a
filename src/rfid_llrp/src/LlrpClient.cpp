#include "rfid_llrp/LlrpClient.h"

#include "rfid_llrp/LlrpTypes.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>

namespace rfid_llrp {

namespace {

double steadyNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// A refusal that ends the session (the reader cannot do what the driver needs).
class SessionRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace

LlrpClient::LlrpClient(LlrpClientConfig config, LlrpClientCallbacks callbacks, Clock clock)
    : config_(std::move(config)), cb_(std::move(callbacks)), clock_(std::move(clock)) {}

std::uint16_t LlrpClient::choosePowerIndex(const std::vector<TransmitPowerEntry>& table, double dbm,
                                           double& chosen_dbm) {
  chosen_dbm = std::numeric_limits<double>::quiet_NaN();
  if (table.empty()) return 0;
  const TransmitPowerEntry* best = &table[0];
  for (const TransmitPowerEntry& e : table) {
    if (std::isnan(dbm)) {
      if (e.dbm100 > best->dbm100) best = &e;
    } else if (std::abs(e.dbm100 / 100.0 - dbm) < std::abs(best->dbm100 / 100.0 - dbm)) {
      best = &e;
    }
  }
  chosen_dbm = best->dbm100 / 100.0;
  return best->index;
}

ReaderConfig LlrpClient::readerConfig(bool impinj) const {
  ReaderConfig c;
  c.reset_to_factory_default = config_.reset_to_factory_default;
  // Only the events the driver uses (a reader may refuse states for events it does not support).
  c.events = {{event::kRoSpec, true}, {event::kAiSpec, true}, {event::kReaderException, true},
              {event::kAntenna, true}};
  c.has_report = true;
  c.report.trigger = 1;  // upon N TagReportData or end of AISpec: one report per round
  c.report.n = 0;
  c.report.content = content::kRoSpecId | content::kSpecIndex | content::kAntennaId | content::kChannelIndex |
                     content::kPeakRssi | content::kFirstSeenTimestamp | content::kLastSeenTimestamp |
                     content::kTagSeenCount;
  c.report.impinj_selector = impinj;
  c.report.impinj_phase = impinj;
  c.report.impinj_peak_rssi = impinj;
  c.has_keepalive = true;
  c.keepalive_ms = static_cast<std::uint32_t>(std::lround(config_.keepalive_s * 1000.0));
  c.has_events_and_reports = true;
  c.hold_events_and_reports = false;
  return c;
}

RoSpecDefinition LlrpClient::roSpec(const ReaderCapabilities& caps, bool impinj, double& tx_dbm) const {
  RoSpecDefinition s;
  s.id = config_.rospec_id;
  s.start_trigger = 0;  // null: START_ROSPEC starts it
  s.stop_trigger = 0;   // null: runs until STOP_ROSPEC, repeating its AISpec
  AiSpec a;
  a.antennas = config_.antennas;
  a.stop_trigger = 1;
  a.duration_ms = static_cast<std::uint32_t>(std::lround(config_.round_duration_s * 1000.0));
  a.inventory_spec_id = 1;
  const std::uint16_t power = choosePowerIndex(caps.transmit_power, config_.tx_power_dbm, tx_dbm);
  for (std::uint16_t port : config_.antennas) {
    AntennaSetting as;
    as.antenna = port;
    as.has_transmitter = power != 0;
    as.hop_table_id = caps.frequency.hop_tables.empty() ? 1 : caps.frequency.hop_tables[0].id;
    as.channel_index = 1;
    as.tx_power_index = power;
    as.session = config_.session;
    as.tag_population = static_cast<std::uint16_t>(config_.tag_population);
    as.impinj_search_mode = impinj ? config_.impinj_search_mode : -1;
    a.settings.push_back(as);
  }
  s.aispecs.push_back(a);
  s.has_report = true;
  s.report = readerConfig(impinj).report;
  return s;
}

void LlrpClient::send(const std::vector<std::uint8_t>& message) { tcp_.sendAll(message); }

bool LlrpClient::readOne(Message& m, double timeout_s) {
  if (framer_.next(m)) return true;
  rx_.clear();
  if (!tcp_.receive(rx_, timeout_s)) return false;
  last_rx_ = steadyNow();
  framer_.append(rx_.data(), rx_.size());
  return framer_.next(m);
}

void LlrpClient::flushRounds() {
  for (Round& r : ready_) {
    ++counters_.rounds;
    if (cb_.round) cb_.round(std::move(r), clock_());
  }
  ready_.clear();
}

void LlrpClient::handle(const Message& m) {
  try {
    switch (m.type) {
      case msg::kKeepalive:
        ++counters_.keepalives;
        send(encodeEmpty(msg::kKeepaliveAck, m.id));  // echoes the KEEPALIVE's message ID
        break;
      case msg::kRoAccessReport:
        decodeRoAccessReport(m, report_);
        ++counters_.reports;
        counters_.reads += report_.tags.size();
        assembler_.onReport(report_, steadyNow(), ready_);
        break;
      case msg::kReaderEventNotification: {
        const ReaderEvent e = decodeReaderEvent(m);
        if (e.connection_attempt >= 0) {
          connection_event_ = true;
          connection_status_ = e.connection_attempt;
        }
        if (e.rospec_event == 0) assembler_.onRoSpecStart(ready_);
        if (e.rospec_event == 1 && connected_ && !stopping_ && e.rospec_id == config_.rospec_id) {
          // Our ROSpec ended by itself (a reader that does not repeat the AISpecs of a ROSpec without a
          // stop trigger): start it again; the response is not waited for.
          ++counters_.rospec_restarts;
          send(encodeRoSpecCommand(msg::kStartRoSpec, nextId(), config_.rospec_id));
        }
        if (e.aispec_event == 0) assembler_.onAiSpecEnd(e.timestamp_us, e.utc, steadyNow(), ready_);
        if (!e.reader_exception.empty()) {
          ++counters_.reader_exceptions;
          if (cb_.problem) cb_.problem("reader exception: " + e.reader_exception);
        }
        if (e.antenna_event >= 0 && cb_.info) {
          cb_.info("antenna " + std::to_string(e.antenna_id) + (e.antenna_event ? " connected" : " disconnected"));
        }
        if (e.connection_close) throw std::runtime_error("the reader announced ConnectionCloseEvent");
        break;
      }
      case msg::kErrorMessage: {
        ++counters_.refusals;
        if (cb_.refusal) cb_.refusal("ERROR_MESSAGE (message ID " + std::to_string(m.id) + ")", decodeStatusResponse(m));
        break;
      }
      default: break;  // a late response or a message this client does not use
    }
  } catch (const DecodeError& e) {
    ++counters_.malformed;
    if (cb_.problem) cb_.problem(std::string("undecodable message type ") + std::to_string(m.type) + ": " + e.what());
  }
  flushRounds();
}

Message LlrpClient::await(std::uint16_t type, std::uint32_t id, const std::atomic<bool>* stop) {
  const double deadline = steadyNow() + config_.response_timeout_s;
  Message m;
  while (steadyNow() < deadline) {
    if (stop && *stop) throw SessionRefused("stopped");
    if (!readOne(m, 0.1)) continue;
    if (m.type == type && (m.id == id || type == msg::kReaderEventNotification)) return m;
    if (m.type == msg::kErrorMessage && m.id == id) return m;  // the reader did not understand the request
    handle(m);
  }
  throw std::runtime_error("no response (type " + std::to_string(type) + ", message ID " + std::to_string(id) +
                           ") within " + std::to_string(config_.response_timeout_s) + " s");
}

void LlrpClient::request(const std::vector<std::uint8_t>& message, std::uint16_t response, std::uint32_t id,
                         const char* name, bool required, const std::atomic<bool>* stop) {
  send(message);
  const Message m = await(response, id, stop);
  LlrpStatus s;
  if (m.type == msg::kCustomMessage) {
    if (!decodeImpinjEnableExtensionsResponse(m, s)) throw DecodeError(std::string(name) + ": unexpected custom response");
  } else {
    s = decodeStatusResponse(m);
  }
  if (!s.ok()) {
    ++counters_.refusals;
    if (cb_.refusal) cb_.refusal(name, s);
    if (required) throw SessionRefused(std::string(name) + " refused: " + s.text());
  }
}

void LlrpClient::session(const std::atomic<bool>& stop) {
  stopping_ = false;
  connection_event_ = false;
  connection_status_ = -1;
  // 1. The reader's ConnectionAttemptEvent.
  const double deadline = steadyNow() + config_.response_timeout_s;
  Message m;
  while (!connection_event_) {
    if (stop) return;
    if (steadyNow() > deadline) throw std::runtime_error("no ConnectionAttemptEvent within the response timeout");
    if (readOne(m, 0.1)) handle(m);
  }
  if (connection_status_ != 0) {
    LlrpStatus s;
    s.code = status::kDeviceError;
    s.description = "ConnectionAttemptEvent status " + std::to_string(connection_status_) +
                    " (1/2: another connection exists, 3: other reason)";
    ++counters_.refusals;
    if (cb_.refusal) cb_.refusal("connection", s);
    throw SessionRefused("connection refused by the reader");
  }
  // 2. Capabilities.
  std::uint32_t id = nextId();
  send(encodeGetReaderCapabilities(id, 0));
  const ReaderCapabilities caps = decodeCapabilities(await(msg::kGetReaderCapabilitiesResponse, id, &stop));
  if (!caps.status.ok()) {
    ++counters_.refusals;
    if (cb_.refusal) cb_.refusal("GET_READER_CAPABILITIES", caps.status);
    throw SessionRefused("GET_READER_CAPABILITIES refused");
  }
  for (std::uint16_t a : config_.antennas) {
    if (a == 0 || (caps.max_antennas > 0 && a > caps.max_antennas)) {
      LlrpStatus s;
      s.code = status::kOutOfRange;
      s.description = "antenna " + std::to_string(a) + " is not one of the reader's 1.." + std::to_string(caps.max_antennas);
      ++counters_.refusals;
      if (cb_.refusal) cb_.refusal("configuration", s);
      throw SessionRefused(s.description);
    }
  }
  const bool impinj = config_.impinj_extensions == "on" ||
                      (config_.impinj_extensions == "auto" && caps.manufacturer == kImpinjVendor);
  assembler_ = RoundAssembler(caps.frequency, caps.frequency.hop_tables.empty() ? 1 : caps.frequency.hop_tables[0].id,
                              config_.round_grace_s);
  // 3. Impinj extensions (phase, peak RSSI in dBm x 100, search mode).
  if (impinj) {
    id = nextId();
    request(encodeImpinjEnableExtensions(id), msg::kCustomMessage, id, "IMPINJ_ENABLE_EXTENSIONS", true, &stop);
  }
  // 4. Reader configuration.
  id = nextId();
  request(encodeSetReaderConfig(id, readerConfig(impinj)), msg::kSetReaderConfigResponse, id, "SET_READER_CONFIG",
          true, &stop);
  // 5. The ROSpec.
  id = nextId();
  request(encodeRoSpecCommand(msg::kDeleteRoSpec, id, 0), msg::kDeleteRoSpecResponse, id, "DELETE_ROSPEC (all)", false,
          &stop);
  double tx_dbm = 0.0;
  id = nextId();
  request(encodeAddRoSpec(id, roSpec(caps, impinj, tx_dbm)), msg::kAddRoSpecResponse, id, "ADD_ROSPEC", true, &stop);
  id = nextId();
  request(encodeRoSpecCommand(msg::kEnableRoSpec, id, config_.rospec_id), msg::kEnableRoSpecResponse, id,
          "ENABLE_ROSPEC", true, &stop);
  id = nextId();
  request(encodeRoSpecCommand(msg::kStartRoSpec, id, config_.rospec_id), msg::kStartRoSpecResponse, id,
          "START_ROSPEC", true, &stop);
  send(encodeEmpty(msg::kEnableEventsAndReports, nextId()));  // no response defined
  connected_ = true;
  ++counters_.connections;
  if (cb_.connected) cb_.connected(caps, tx_dbm, impinj);
  // 6. Reports until the connection is lost or stop.
  last_rx_ = steadyNow();
  while (!stop) {
    if (readOne(m, 0.05)) handle(m);
    assembler_.poll(steadyNow(), ready_);
    flushRounds();
    if (config_.keepalive_s > 0.0 && steadyNow() - last_rx_ > 3.0 * config_.keepalive_s + config_.response_timeout_s) {
      throw std::runtime_error("nothing from the reader for " + std::to_string(steadyNow() - last_rx_) +
                               " s (3 keepalive periods)");
    }
  }
  shutdownSession();
}

void LlrpClient::shutdownSession() {
  // Stop and delete our ROSpec, then close; a reader that does not answer is closed anyway.
  stopping_ = true;
  try {
    std::uint32_t id = nextId();
    request(encodeRoSpecCommand(msg::kStopRoSpec, id, config_.rospec_id), msg::kStopRoSpecResponse, id, "STOP_ROSPEC",
            false, nullptr);
    id = nextId();
    request(encodeRoSpecCommand(msg::kDeleteRoSpec, id, config_.rospec_id), msg::kDeleteRoSpecResponse, id,
            "DELETE_ROSPEC", false, nullptr);
    id = nextId();
    request(encodeEmpty(msg::kCloseConnection, id), msg::kCloseConnectionResponse, id, "CLOSE_CONNECTION", false,
            nullptr);
  } catch (const std::exception& e) {
    if (cb_.problem) cb_.problem(std::string("shutdown: ") + e.what());
  }
}

void LlrpClient::run(const std::atomic<bool>& stop) {
  double backoff = config_.reconnect_min_s;
  while (!stop) {
    framer_.clear();
    std::string reason;
    bool established = false;
    try {
      tcp_.connect(config_.host, config_.port, config_.connect_timeout_s);
      if (cb_.info) cb_.info("connected to " + config_.host + ":" + std::to_string(config_.port));
      session(stop);
      established = connected_;
    } catch (const std::exception& e) {
      reason = e.what();
      established = connected_;
    }
    tcp_.close();
    const std::size_t lost = assembler_.reset();
    if (established) {
      ++counters_.disconnects;
      counters_.reads_lost += lost;
      if (!stop && cb_.disconnected) cb_.disconnected(reason.empty() ? "closed" : reason, lost);
      backoff = config_.reconnect_min_s;
    } else if (!stop) {
      ++counters_.connection_failures;
      if (cb_.problem) cb_.problem("connection to " + config_.host + ":" + std::to_string(config_.port) + " failed: " + reason);
    }
    connected_ = false;
    if (stop) break;
    // Backoff, interruptible by stop.
    const double until = steadyNow() + backoff;
    while (!stop && steadyNow() < until) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (!established) backoff = std::min(config_.reconnect_max_s, backoff * 2.0);
  }
}

}  // namespace rfid_llrp
