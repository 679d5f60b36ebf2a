#include "rfid_sim_reader/SimLlrpReader.h"

#include "rfid_llrp/LlrpTypes.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace rfid_sim_reader {

using namespace rfid_llrp;

namespace {
double steadyNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
// Response type of a request the reader knows but does not support (LLRP: request + 10 in these ranges).
int responseOf(std::uint16_t type) {
  if ((type >= 1 && type <= 3) || (type >= 20 && type <= 26) || (type >= 40 && type <= 44)) return type + 10;
  return -1;
}
}  // namespace

SimLlrpReader::SimLlrpReader(SimLlrpReaderConfig config, std::function<double()> clock)
    : config_(std::move(config)), clock_(std::move(clock)) {
  resetConfig();
}

SimLlrpReader::~SimLlrpReader() {
  dropClient();
  if (listen_fd_ >= 0) ::close(listen_fd_);
}

void SimLlrpReader::listen() {
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
  const int one = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(config_.port);
  if (::inet_pton(AF_INET, config_.bind_address.c_str(), &a.sin_addr) != 1) {
    throw std::runtime_error("bad bind address " + config_.bind_address);
  }
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof(a)) < 0 || ::listen(listen_fd_, 4) < 0) {
    throw std::runtime_error("cannot listen on " + config_.bind_address + ":" + std::to_string(config_.port) + ": " +
                             std::strerror(errno));
  }
}

std::uint64_t SimLlrpReader::nowUs() const {
  const double t = clock_();
  return t > 0.0 ? static_cast<std::uint64_t>(std::llround(t * 1e6)) : 0;
}

void SimLlrpReader::resetConfig() {
  reader_config_ = ReaderConfig{};
  // Factory defaults: no events but the connection's, no keepalives, a report at the end of each ROSpec.
  reader_config_.report.trigger = 2;
  reader_config_.report.content = content::kAntennaId;
  rospec_ = RoSpecState{};
}

bool SimLlrpReader::eventOn(std::uint16_t type) const {
  bool on = false;
  for (const auto& e : reader_config_.events) {
    if (e.first == type) on = e.second;
  }
  return on;
}

const ReportSpec& SimLlrpReader::reportSpec() const {
  return rospec_.def.has_report ? rospec_.def.report : reader_config_.report;
}

void SimLlrpReader::send(const std::vector<std::uint8_t>& bytes) {
  if (client_ < 0) return;
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(client_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR) continue;
      dropClient();
      return;
    }
    sent += static_cast<std::size_t>(n);
  }
}

void SimLlrpReader::respond(std::uint16_t type, std::uint32_t id, std::uint16_t code, const std::string& description) {
  LlrpStatus s;
  s.code = code;
  s.description = description;
  if (code != status::kSuccess) ++refusals_;
  send(encodeStatusResponse(type, id, s));
}

void SimLlrpReader::dropClient() {
  if (client_ >= 0) ::close(client_);
  client_ = -1;
  framer_.clear();
  if (rospec_.state == 2) rospec_.state = 1;  // the inventory stops with the connection
}

ReaderCapabilities SimLlrpReader::capabilities() const {
  ReaderCapabilities c;
  c.max_antennas = config_.antennas;
  c.has_utc_clock = true;
  c.manufacturer = config_.impinj ? kImpinjVendor : 0;
  c.model = config_.model;
  c.firmware = config_.firmware;
  for (std::uint16_t a = 1; a <= config_.antennas; ++a) c.antennas.push_back(a);
  // LLRP CommunicationsStandard: 1 = US FCC Part 15 (hopping), 2 = ETSI 302 208 (fixed channels).
  c.country_code = config_.hopping ? 840 : 276;  // ISO 3166: United States / Germany
  c.communications_standard = config_.hopping ? 1 : 2;
  std::uint16_t index = 1;
  for (double p = config_.min_tx_dbm; p <= config_.max_tx_dbm + 1e-9; p += 0.25) {
    c.transmit_power.push_back({index++, static_cast<std::int16_t>(std::lround(p * 100.0))});
  }
  c.frequency.hopping = config_.hopping;
  std::vector<std::uint32_t> khz;
  for (double f : config_.channels_hz) khz.push_back(static_cast<std::uint32_t>(std::lround(f / 1e3)));
  if (config_.hopping)
    c.frequency.hop_tables.push_back({1, khz});
  else
    c.frequency.fixed_khz = khz;
  return c;
}

std::uint16_t SimLlrpReader::channelIndex(double frequency_hz) const {
  for (std::size_t i = 0; i < config_.channels_hz.size(); ++i) {
    if (std::abs(config_.channels_hz[i] - frequency_hz) < 500.0) return static_cast<std::uint16_t>(i + 1);
  }
  return 0;
}

void SimLlrpReader::accept() {
  const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
  if (fd < 0) return;
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
  ReaderEvent e;
  e.timestamp_us = nowUs();
  if (client_ >= 0) {
    // LLRP: a second client is told that a client-initiated connection exists, and closed.
    e.connection_attempt = 2;
    const std::vector<std::uint8_t> b = encodeReaderEvent(next_id_++, e);
    ::send(fd, b.data(), b.size(), MSG_NOSIGNAL);
    ::close(fd);
    ++refusals_;
    return;
  }
  client_ = fd;
  framer_.clear();
  impinj_enabled_ = false;
  keepalive_due_ = 0.0;
  ++sessions_;
  e.connection_attempt = 0;
  send(encodeReaderEvent(next_id_++, e));
}

void SimLlrpReader::spin(double timeout_s) {
  if (listen_fd_ < 0) throw std::runtime_error("SimLlrpReader: listen() first");
  pollfd p[2] = {{listen_fd_, POLLIN, 0}, {client_, POLLIN, 0}};
  const int n = ::poll(p, client_ >= 0 ? 2 : 1, static_cast<int>(timeout_s * 1000.0));
  if (n > 0 && (p[0].revents & POLLIN)) accept();
  if (n > 0 && client_ >= 0 && p[1].fd == client_ && (p[1].revents & (POLLIN | POLLHUP | POLLERR))) receive();
  if (client_ >= 0 && reader_config_.keepalive_ms > 0) {
    const double now = steadyNow();
    if (keepalive_due_ == 0.0) keepalive_due_ = now + 1e-3 * reader_config_.keepalive_ms;
    if (now >= keepalive_due_) {
      send(encodeEmpty(msg::kKeepalive, next_id_++));
      keepalive_due_ = now + 1e-3 * reader_config_.keepalive_ms;
    }
  }
}

void SimLlrpReader::receive() {
  std::uint8_t buf[65536];
  const ssize_t n = ::recv(client_, buf, sizeof(buf), 0);
  if (n <= 0) {
    dropClient();
    return;
  }
  framer_.append(buf, static_cast<std::size_t>(n));
  Message m;
  for (;;) {
    try {
      if (!framer_.next(m)) break;
    } catch (const DecodeError&) {
      dropClient();  // out of sync: a reader closes the connection
      return;
    }
    handle(m);
    if (client_ < 0) return;
  }
}

void SimLlrpReader::handle(const Message& m) {
  if (m.version != kProtocolVersion) {
    respond(msg::kErrorMessage, m.id, status::kUnsupportedVersion,
            "version " + std::to_string(m.version) + " not supported (LLRP 1.0.1 = 1)");
    return;
  }
  try {
    switch (m.type) {
      case msg::kGetReaderCapabilities: {
        ReaderCapabilities c = capabilities();
        send(encodeCapabilities(m.id, c));
        return;
      }
      case msg::kSetReaderConfig: {
        const ReaderConfig c = decodeSetReaderConfig(m);
        if (c.reset_to_factory_default) resetConfig();
        for (const auto& e : c.events) {
          bool found = false;
          for (auto& mine : reader_config_.events) {
            if (mine.first == e.first) { mine.second = e.second; found = true; }
          }
          if (!found) reader_config_.events.push_back(e);
        }
        if (c.has_report) {
          if (c.report.impinj_selector && !impinj_enabled_) {
            respond(msg::kSetReaderConfigResponse, m.id, status::kParameterError,
                    "Impinj custom parameters need IMPINJ_ENABLE_EXTENSIONS first");
            return;
          }
          reader_config_.report = c.report;
          reader_config_.has_report = true;
        }
        if (c.has_keepalive) {
          reader_config_.has_keepalive = true;
          reader_config_.keepalive_ms = c.keepalive_ms;
          keepalive_due_ = 0.0;
        }
        respond(msg::kSetReaderConfigResponse, m.id, status::kSuccess, "");
        return;
      }
      case msg::kAddRoSpec: {
        const RoSpecDefinition d = decodeAddRoSpec(m);
        if (d.id == 0) return respond(msg::kAddRoSpecResponse, m.id, status::kInvalid, "ROSpecID 0 is reserved");
        if (rospec_.present) {
          return respond(msg::kAddRoSpecResponse, m.id, status::kInvalid,
                         "ROSpec " + std::to_string(rospec_.def.id) + " exists; this reader holds one ROSpec");
        }
        if (d.current_state != 0) {
          return respond(msg::kAddRoSpecResponse, m.id, status::kFieldError, "CurrentState must be Disabled (0)");
        }
        if (d.start_trigger > 1) {
          return respond(msg::kAddRoSpecResponse, m.id, status::kUnsupportedParameter,
                         "ROSpecStartTrigger " + std::to_string(d.start_trigger) + ": only Null and Immediate");
        }
        if (d.aispecs.size() != 1) {
          return respond(msg::kAddRoSpecResponse, m.id, status::kUnsupportedParameter,
                         std::to_string(d.aispecs.size()) + " AISpecs: this reader runs exactly one per ROSpec");
        }
        for (std::uint16_t a : d.aispecs[0].antennas) {
          if (a > config_.antennas) {
            return respond(msg::kAddRoSpecResponse, m.id, status::kOutOfRange,
                           "AntennaID " + std::to_string(a) + " outside 0.." + std::to_string(config_.antennas));
          }
        }
        if (d.aispecs[0].protocol != 1) {
          return respond(msg::kAddRoSpecResponse, m.id, status::kUnsupportedParameter, "only EPCGlobal Class 1 Gen 2");
        }
        const std::size_t powers = capabilities().transmit_power.size();
        for (const AntennaSetting& s : d.aispecs[0].settings) {
          if (s.has_transmitter && (s.tx_power_index < 1 || s.tx_power_index > powers)) {
            return respond(msg::kAddRoSpecResponse, m.id, status::kOutOfRange,
                           "TransmitPower index " + std::to_string(s.tx_power_index) + " outside 1.." +
                               std::to_string(powers));
          }
          if (s.has_transmitter && !config_.channels_hz.empty() &&
              (s.channel_index < 1 || s.channel_index > config_.channels_hz.size())) {
            return respond(msg::kAddRoSpecResponse, m.id, status::kOutOfRange,
                           "ChannelIndex " + std::to_string(s.channel_index) + " outside the fixed frequency table");
          }
          if (s.impinj_search_mode >= 0 && !impinj_enabled_) {
            return respond(msg::kAddRoSpecResponse, m.id, status::kParameterError,
                           "Impinj custom parameters need IMPINJ_ENABLE_EXTENSIONS first");
          }
        }
        if (d.has_report && d.report.impinj_selector && !impinj_enabled_) {
          return respond(msg::kAddRoSpecResponse, m.id, status::kParameterError,
                         "Impinj custom parameters need IMPINJ_ENABLE_EXTENSIONS first");
        }
        rospec_.present = true;
        rospec_.state = 0;
        rospec_.def = d;
        return respond(msg::kAddRoSpecResponse, m.id, status::kSuccess, "");
      }
      case msg::kDeleteRoSpec: {
        const std::uint32_t id = decodeRoSpecCommand(m);
        if (id != 0 && !(rospec_.present && rospec_.def.id == id)) {
          return respond(msg::kDeleteRoSpecResponse, m.id, status::kInvalid, "no ROSpec " + std::to_string(id));
        }
        rospec_ = RoSpecState{};
        return respond(msg::kDeleteRoSpecResponse, m.id, status::kSuccess, "");
      }
      case msg::kEnableRoSpec: case msg::kStartRoSpec: case msg::kStopRoSpec: case msg::kDisableRoSpec: {
        const std::uint32_t id = decodeRoSpecCommand(m);
        const std::uint16_t response = static_cast<std::uint16_t>(m.type + 10);
        if (!(rospec_.present && (rospec_.def.id == id || (id == 0 && m.type == msg::kDisableRoSpec)))) {
          return respond(response, m.id, status::kInvalid, "no ROSpec " + std::to_string(id));
        }
        if (m.type == msg::kEnableRoSpec) {
          if (rospec_.state == 0) rospec_.state = rospec_.def.start_trigger == 1 ? 2 : 1;
        } else if (m.type == msg::kStartRoSpec) {
          if (rospec_.state == 0) return respond(response, m.id, status::kInvalid, "ROSpec is disabled");
          rospec_.state = 2;
        } else if (m.type == msg::kStopRoSpec) {
          if (rospec_.state != 2) return respond(response, m.id, status::kInvalid, "ROSpec is not active");
          rospec_.state = 1;
        } else {
          rospec_.state = 0;
        }
        respond(response, m.id, status::kSuccess, "");
        const bool started = rospec_.state == 2 && m.type != msg::kDisableRoSpec;
        if ((started || m.type == msg::kStopRoSpec) && eventOn(event::kRoSpec)) {
          ReaderEvent e;  // ROSpecEvent: start of ROSpec (0) or end (1)
          e.timestamp_us = nowUs();
          e.rospec_event = started ? 0 : 1;
          e.rospec_id = rospec_.def.id;
          send(encodeReaderEvent(next_id_++, e));
        }
        return;
      }
      case msg::kEnableEventsAndReports:
      case msg::kKeepaliveAck:
        return;  // nothing held back; no response defined
      case msg::kCloseConnection:
        respond(msg::kCloseConnectionResponse, m.id, status::kSuccess, "");
        dropClient();
        return;
      case msg::kCustomMessage: {
        std::uint32_t vendor = 0;
        std::uint8_t subtype = 0;
        if (config_.impinj && customMessageKind(m, vendor, subtype) && vendor == kImpinjVendor &&
            subtype == msg::kImpinjEnableExtensions) {
          impinj_enabled_ = true;
          send(encodeImpinjEnableExtensionsResponse(m.id, LlrpStatus{}));
          return;
        }
        return respond(msg::kErrorMessage, m.id, status::kUnsupportedMessage, "custom message not supported");
      }
      default: {
        const int r = responseOf(m.type);
        if (r > 0) {
          return respond(static_cast<std::uint16_t>(r), m.id, status::kUnsupportedMessage,
                         "message type " + std::to_string(m.type) + " not supported by the simulated reader");
        }
        return respond(msg::kErrorMessage, m.id, status::kUnsupportedMessage,
                       "unknown message type " + std::to_string(m.type));
      }
    }
  } catch (const DecodeError& e) {
    const int r = responseOf(m.type);
    respond(r > 0 ? static_cast<std::uint16_t>(r) : msg::kErrorMessage, m.id, status::kParameterError, e.what());
  }
}

bool SimLlrpReader::sendRound(const std::vector<SimLlrpRead>& reads, double end) {
  if (!running()) return false;
  const std::vector<std::uint16_t>& ports = roSpecAntennas();
  const ReportSpec& spec = reportSpec();
  const bool impinj = impinj_enabled_ && spec.impinj_selector;
  RoAccessReport report;
  for (const SimLlrpRead& r : reads) {
    if (!ports.empty() && ports[0] != 0) {
      bool queried = false;
      for (std::uint16_t p : ports) queried = queried || p == r.port;
      if (!queried) continue;
    }
    TagReport t;
    if (!parseEpcHex(r.epc, t.epc)) continue;
    t.epc_bits = static_cast<std::uint16_t>(8 * t.epc.size());
    if (spec.content & content::kRoSpecId) t.rospec_id = rospec_.def.id;
    if (spec.content & content::kSpecIndex) t.spec_index = 1;
    if (spec.content & content::kAntennaId) t.antenna_id = r.port;
    if ((spec.content & content::kPeakRssi) && std::isfinite(r.rssi_dbm)) {
      t.has_peak_rssi = true;
      t.peak_rssi_dbm = static_cast<std::int8_t>(std::max(-128L, std::min(127L, std::lround(r.rssi_dbm))));
    }
    if (spec.content & content::kChannelIndex) t.channel_index = channelIndex(r.frequency_hz);
    const std::uint64_t us = static_cast<std::uint64_t>(std::llround(r.stamp * 1e6));
    if (spec.content & content::kFirstSeenTimestamp) { t.has_first_seen_utc = true; t.first_seen_utc_us = us; }
    if (spec.content & content::kLastSeenTimestamp) { t.has_last_seen_utc = true; t.last_seen_utc_us = us; }
    if (spec.content & content::kTagSeenCount) t.seen_count = 1;
    if (impinj && spec.impinj_phase && std::isfinite(r.phase_rad)) {
      t.has_impinj_phase = true;
      t.impinj_phase = radToImpinjPhase(r.phase_rad);
    }
    if (impinj && spec.impinj_peak_rssi && std::isfinite(r.rssi_dbm)) {
      t.has_impinj_rssi = true;
      t.impinj_rssi_dbm100 = static_cast<std::int16_t>(std::lround(r.rssi_dbm * 100.0));
    }
    report.tags.push_back(std::move(t));
  }
  // The report at the end of the AISpec (ROReportTrigger 1) or of the ROSpec run (2), then the event.
  if (!report.tags.empty() && spec.trigger != 0) send(encodeRoAccessReport(next_id_++, report));
  if (eventOn(event::kAiSpec)) {
    ReaderEvent e;
    e.timestamp_us = static_cast<std::uint64_t>(std::llround(end * 1e6));
    e.aispec_event = 0;
    e.rospec_id = rospec_.def.id;
    e.aispec_index = 1;
    send(encodeReaderEvent(next_id_++, e));
  }
  ++rounds_sent_;
  return true;
}

}  // namespace rfid_sim_reader
