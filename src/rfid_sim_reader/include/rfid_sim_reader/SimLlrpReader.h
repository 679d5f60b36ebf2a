// The simulated reader's LLRP face: a TCP server on localhost that answers an LLRP client like a reader
// (Impinj Speedway-like: ConnectionAttemptEvent, capabilities with the transmit power table and the
// scenario's channels as fixed frequency table, Impinj extensions, one ROSpec with one AISpec, reports
// with the fields the client's TagReportContentSelector asks for, AISpec end events, keepalives) and
// refuses what it does not support with the LLRPStatus a reader would send. The rounds come from the
// simulator (sendRound); the protocol is rfid_llrp's codec. ROS-free.
#pragma once

#include "rfid_llrp/ClientMessages.h"
#include "rfid_llrp/Message.h"
#include "rfid_llrp/ReaderMessages.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace rfid_sim_reader {

struct SimLlrpReaderConfig {
  std::string bind_address = "127.0.0.1";
  std::uint16_t port = 5084;
  std::uint16_t antennas = 4;                    // ports 1..antennas
  std::vector<double> channels_hz;               // the channels: a fixed frequency table (ETSI) or, with
  bool hopping = false;                          // hopping, hop table 1 (FCC: US, Part 15)
  double min_tx_dbm = 10.0, max_tx_dbm = 32.5;   // power table in 0.25 dB steps (Speedway R420 range)
  bool impinj = true;                            // manufacturer 25882 and its extensions
  std::uint32_t model = 1000;
  std::string firmware = "rfid_sim_reader";
};

// One read of a simulated round, in the simulator's units.
struct SimLlrpRead {
  std::string epc;  // hex
  std::uint16_t port = 1;
  double rssi_dbm = 0.0;  // NaN: none
  double phase_rad = 0.0; // NaN: none
  double frequency_hz = 0.0;
  double stamp = 0.0;     // s, reader clock
};

class SimLlrpReader {
 public:
  // `clock` is the reader's UTC clock in s (the node passes ROS time).
  SimLlrpReader(SimLlrpReaderConfig config, std::function<double()> clock);
  ~SimLlrpReader();
  SimLlrpReader(const SimLlrpReader&) = delete;
  SimLlrpReader& operator=(const SimLlrpReader&) = delete;

  // Binds and listens; throws std::runtime_error (port in use, ...).
  void listen();
  // Accepts connections and answers messages for at most timeout_s; sends due keepalives.
  void spin(double timeout_s);
  // A client has started our ROSpec: rounds are reported.
  bool running() const { return client_ >= 0 && rospec_.present && rospec_.state == 2; }
  // Ports of the running ROSpec's AISpec (0 = every port).
  const std::vector<std::uint16_t>& roSpecAntennas() const { return rospec_.def.aispecs[0].antennas; }
  // Reports one round (start and end in s of the reader clock) if running; reads of ports outside the
  // AISpec are left out. Returns true if it was reported.
  bool sendRound(const std::vector<SimLlrpRead>& reads, double end);
  // Closes the client connection as a crashing reader would (no ConnectionCloseEvent).
  void dropClient();

  std::uint64_t sessions() const { return sessions_; }
  std::uint64_t refusals() const { return refusals_; }
  std::uint64_t roundsSent() const { return rounds_sent_; }
  bool clientConnected() const { return client_ >= 0; }

 private:
  struct RoSpecState {
    bool present = false;
    int state = 0;  // 0 disabled, 1 inactive, 2 active
    rfid_llrp::RoSpecDefinition def;
  };
  void accept();
  void receive();
  void handle(const rfid_llrp::Message& m);
  void send(const std::vector<std::uint8_t>& bytes);
  void respond(std::uint16_t type, std::uint32_t id, std::uint16_t code, const std::string& description);
  void resetConfig();
  std::uint64_t nowUs() const;
  bool eventOn(std::uint16_t type) const;
  const rfid_llrp::ReportSpec& reportSpec() const;
  rfid_llrp::ReaderCapabilities capabilities() const;
  std::uint16_t channelIndex(double frequency_hz) const;

  SimLlrpReaderConfig config_;
  std::function<double()> clock_;
  int listen_fd_ = -1;
  int client_ = -1;
  rfid_llrp::MessageFramer framer_;
  RoSpecState rospec_;
  rfid_llrp::ReaderConfig reader_config_;
  bool impinj_enabled_ = false;
  double keepalive_due_ = 0.0;
  std::uint32_t next_id_ = 1000;
  std::uint64_t sessions_ = 0, refusals_ = 0, rounds_sent_ = 0;
};

}  // namespace rfid_sim_reader
