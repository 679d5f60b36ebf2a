// The LLRP client: one connection to one reader at a time, the state machine of a session, and the
// reconnection with backoff. run() blocks until `stop` is set; rounds and events go to the callbacks, all
// called from run()'s thread. ROS-free (POSIX TCP).
//
// Session: connect -> READER_EVENT_NOTIFICATION with ConnectionAttemptEvent (status 0, else the reader
// refused us) -> GET_READER_CAPABILITIES (antennas, transmit power table, hop / fixed frequency table)
// -> IMPINJ_ENABLE_EXTENSIONS (Impinj readers, if enabled) -> SET_READER_CONFIG (reset to factory
// defaults, events ROSpec, AISpec, reader exception and antenna on; keepalive; ROReportSpec) -> DELETE_ROSPEC
// (all) -> ADD_ROSPEC (one AISpec per round over the configured antennas, tx power, session, search mode)
// -> ENABLE_ROSPEC -> START_ROSPEC -> ENABLE_EVENTS_AND_REPORTS -> reports and events until the connection
// is lost (reconnect after a backoff that doubles from reconnect_min to reconnect_max) or `stop` (then
// STOP_ROSPEC, DELETE_ROSPEC, CLOSE_CONNECTION). KEEPALIVEs are acknowledged; no message from the reader
// within 3 keepalive periods counts as a lost connection. Every LLRPStatus != 0 goes to `refusal`. If the
// reader ends our ROSpec by itself (ROSpecEvent end), it is started again.
#pragma once

#include "rfid_llrp/ClientMessages.h"
#include "rfid_llrp/ReaderMessages.h"
#include "rfid_llrp/RoundAssembler.h"
#include "rfid_llrp/TcpConnection.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace rfid_llrp {

struct LlrpClientConfig {
  std::string host = "localhost";
  std::uint16_t port = kDefaultPort;
  std::vector<std::uint16_t> antennas = {1};  // queried in this order in every round
  double tx_power_dbm = std::numeric_limits<double>::quiet_NaN();  // NaN: the reader's highest
  double round_duration_s = 0.5;   // AISpec stop trigger (duration) = one round
  int session = 1;                 // Gen2 session 0..3; -1: the reader's default
  int tag_population = 32;
  std::string impinj_extensions = "auto";  // auto (if the reader is Impinj), on, off
  int impinj_search_mode = 2;      // ImpinjInventorySearchMode: 0 reader selected, 1 single, 2 dual target
  bool reset_to_factory_default = true;
  double keepalive_s = 5.0;        // reader KEEPALIVE period, 0 = off
  double connect_timeout_s = 5.0;
  double response_timeout_s = 5.0;
  double reconnect_min_s = 0.5;
  double reconnect_max_s = 8.0;
  double round_grace_s = 0.3;      // RoundAssembler grace
  std::uint32_t rospec_id = 1;
};

struct LlrpClientCallbacks {
  // A finished round; `arrival` is the host time (clock()) at which its last message arrived.
  std::function<void(Round&& round, double arrival)> round;
  // Session established (capabilities of the reader, the tx power chosen in dBm).
  std::function<void(const ReaderCapabilities& caps, double tx_power_dbm, bool impinj)> connected;
  // The connection ended; `reason`, reads of the unfinished round lost.
  std::function<void(const std::string& reason, std::size_t reads_lost)> disconnected;
  // The reader refused a request (LLRPStatus != 0) or sent an ERROR_MESSAGE.
  std::function<void(const std::string& request, const LlrpStatus& status)> refusal;
  // A message that could not be decoded (skipped), a reader exception, informational events.
  std::function<void(const std::string& what)> problem;
  std::function<void(const std::string& what)> info;
};

struct LlrpClientCounters {
  std::atomic<std::uint64_t> connections{0}, connection_failures{0}, disconnects{0}, refusals{0},
      keepalives{0}, reports{0}, reads{0}, rounds{0}, malformed{0}, reader_exceptions{0}, reads_lost{0},
      rospec_restarts{0};
};

class LlrpClient {
 public:
  using Clock = std::function<double()>;  // host time in s (the node passes ROS time)
  LlrpClient(LlrpClientConfig config, LlrpClientCallbacks callbacks, Clock clock);

  void run(const std::atomic<bool>& stop);
  const LlrpClientCounters& counters() const { return counters_; }
  bool connected() const { return connected_; }

  // Nearest entry of the transmit power table to `dbm` (NaN: the highest); 0 if the table is empty.
  static std::uint16_t choosePowerIndex(const std::vector<TransmitPowerEntry>& table, double dbm, double& chosen_dbm);
  // The ROSpec this client adds (exposed for tests and the README).
  RoSpecDefinition roSpec(const ReaderCapabilities& caps, bool impinj, double& tx_dbm) const;
  ReaderConfig readerConfig(bool impinj) const;

 private:
  // One session; returns normally when `stop` was set, throws on a lost connection or a refusal.
  void session(const std::atomic<bool>& stop);
  void send(const std::vector<std::uint8_t>& message);
  // Waits for the response of `type` with message ID `id`, handling everything else meanwhile.
  Message await(std::uint16_t type, std::uint32_t id, const std::atomic<bool>* stop);
  // Sends a request and checks its LLRPStatus; a refusal throws if `required`.
  void request(const std::vector<std::uint8_t>& message, std::uint16_t response, std::uint32_t id, const char* name,
               bool required, const std::atomic<bool>* stop);
  bool readOne(Message& m, double timeout_s);
  void handle(const Message& m);
  void flushRounds();
  void shutdownSession();
  std::uint32_t nextId() { return ++message_id_; }

  LlrpClientConfig config_;
  LlrpClientCallbacks cb_;
  Clock clock_;
  LlrpClientCounters counters_;
  TcpConnection tcp_;
  MessageFramer framer_;
  std::vector<std::uint8_t> rx_;
  RoundAssembler assembler_;
  std::vector<Round> ready_;
  RoAccessReport report_;
  std::uint32_t message_id_ = 0;
  double last_rx_ = 0.0;
  std::atomic<bool> connected_{false};
  bool connection_event_ = false;
  bool stopping_ = false;  // shutdownSession: our STOP_ROSPEC ends the ROSpec, do not restart it
  int connection_status_ = -1;
};

}  // namespace rfid_llrp
