// rfid_llrp's client against the simulated LLRP reader over TCP on localhost (no ROS): the session, the
// rounds with their units, a second client refused, a reader that drops the connection and the client's
// reconnection, and the shutdown sequence.
#include "rfid_llrp/LlrpClient.h"
#include "rfid_sim_reader/ChannelHopper.h"
#include "rfid_sim_reader/SimLlrpReader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

using namespace rfid_sim_reader;
using namespace rfid_llrp;

namespace {

std::uint16_t testPort(int k) { return static_cast<std::uint16_t>(20000 + (::getpid() % 2000) * 5 + k); }

struct Harness {
  SimLlrpReaderConfig config;
  std::unique_ptr<SimLlrpReader> reader;
  std::atomic<bool> stop_reader{false}, stop_client{false};
  std::mutex mutex;  // the reader is used from the test thread and its spin thread
  std::thread reader_thread, client_thread;
  std::unique_ptr<LlrpClient> client;
  std::vector<Round> rounds;
  std::vector<std::string> refusals;
  std::atomic<int> connected{0}, disconnected{0};
  std::atomic<bool> impinj{false};
  // The reader runs once START_ROSPEC is answered; the client reports `connected` (with `impinj` and the
  // capabilities) only after that answer and ENABLE_EVENTS_AND_REPORTS: tests wait for both.

  rfid_llrp::ReaderCapabilities capabilities;  // as the client received them

  // fcc: the reader hops over the FCC table (LLRP: a hop table), else the 4 fixed ETSI channels.
  explicit Harness(std::uint16_t port, std::uint16_t antennas = 2, bool fcc = false) {
    config.port = port;
    config.antennas = antennas;
    config.channels_hz = fcc ? hopTableFrequencies("fcc") : hopTableFrequencies("etsi");
    config.hopping = fcc;
    config.max_tx_dbm = 30.0;
    reader = std::make_unique<SimLlrpReader>(config, [] { return 1000.0; });
    reader->listen();
    reader_thread = std::thread([this] {
      while (!stop_reader) {
        {
          std::lock_guard<std::mutex> lock(mutex);
          reader->spin(0.002);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(1));  // lets the test thread take the lock
      }
    });
  }
  void startClient(LlrpClientConfig c) {
    c.port = config.port;
    c.host = "127.0.0.1";
    c.reconnect_min_s = 0.05;
    c.reconnect_max_s = 0.2;
    c.response_timeout_s = 2.0;
    LlrpClientCallbacks cb;
    cb.round = [this](Round&& r, double) {
      std::lock_guard<std::mutex> lock(result_mutex);
      rounds.push_back(std::move(r));
    };
    cb.connected = [this](const ReaderCapabilities& caps, double, bool i) {
      {
        std::lock_guard<std::mutex> lock(result_mutex);
        capabilities = caps;
      }
      impinj = i;
      ++connected;
    };
    cb.disconnected = [this](const std::string&, std::size_t) { ++disconnected; };
    cb.refusal = [this](const std::string& request, const LlrpStatus& s) {
      std::lock_guard<std::mutex> lock(result_mutex);
      refusals.push_back(request + ": " + s.text());
    };
    client = std::make_unique<LlrpClient>(c, cb, [] { return 1000.5; });
    client_thread = std::thread([this] { client->run(stop_client); });
  }
  bool waitFor(const std::function<bool()>& done, double seconds = 5.0) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < until) {
      if (done()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return done();
  }
  bool sendRound(const std::vector<SimLlrpRead>& reads, double end) {
    std::lock_guard<std::mutex> lock(mutex);
    return reader->sendRound(reads, end);
  }
  bool running() {
    std::lock_guard<std::mutex> lock(mutex);
    return reader->running();
  }
  std::size_t roundCount() {
    std::lock_guard<std::mutex> lock(result_mutex);
    return rounds.size();
  }
  ~Harness() {
    stop_client = true;
    if (client_thread.joinable()) client_thread.join();
    stop_reader = true;
    if (reader_thread.joinable()) reader_thread.join();
  }
  std::mutex result_mutex;
};

}  // namespace

TEST(SimLlrpReader, SessionRoundsAndUnits) {
  Harness h(testPort(0));
  LlrpClientConfig c;
  c.antennas = {1, 2};
  c.tx_power_dbm = 30.0;
  h.startClient(c);
  ASSERT_TRUE(h.waitFor([&] { return h.connected >= 1 && h.running(); }));
  EXPECT_TRUE(h.impinj);
  // Round 1: two reads; round 2: none (negative information, still a round).
  ASSERT_TRUE(h.sendRound({{"E200341100000001", 1, -61.0, M_PI / 2.0, 866.3e6, 1000.25},
                           {"E200341100000002", 2, -72.0, 0.1, 867.5e6, 1000.4}},
                          1000.54));
  ASSERT_TRUE(h.sendRound({}, 1001.08));
  ASSERT_TRUE(h.waitFor([&] { return h.roundCount() >= 2; }));
  std::lock_guard<std::mutex> lock(h.result_mutex);
  const Round& r = h.rounds[0];
  EXPECT_EQ(r.end_us, 1000540000u);
  ASSERT_EQ(r.reads.size(), 2u);
  EXPECT_EQ(r.reads[0].epc, "E200341100000001");
  EXPECT_EQ(r.reads[0].antenna, 1);
  EXPECT_DOUBLE_EQ(r.reads[0].rssi_dbm, -61.0);
  EXPECT_DOUBLE_EQ(r.reads[0].phase_rad, M_PI / 2.0);  // 1024 of 4096
  EXPECT_NEAR(r.reads[1].phase_rad, 0.1, M_PI / 4096.0);
  EXPECT_DOUBLE_EQ(r.reads[0].frequency_hz, 866.3e6);
  EXPECT_EQ(r.reads[0].reader_time_us, 1000250000u);
  EXPECT_EQ(r.reads[1].antenna, 2);
  EXPECT_EQ(h.rounds[1].end_us, 1001080000u);
  EXPECT_TRUE(h.rounds[1].reads.empty());
  EXPECT_TRUE(h.refusals.empty());
}

TEST(SimLlrpReader, AnFccReaderReportsItsHopTableAndTheClientMapsChannelIndices) {
  Harness h(testPort(4), 2, true);
  LlrpClientConfig c;
  c.antennas = {1};
  c.tx_power_dbm = 30.0;
  h.startClient(c);
  ASSERT_TRUE(h.waitFor([&] { return h.connected >= 1 && h.running(); }));
  // 915.25 MHz is channel 26 of 902.75 + 0.5 MHz k (k = 0..49), 927.25 MHz the last (50).
  ASSERT_TRUE(h.sendRound({{"E200341100000001", 1, -61.0, 1.0, 915.25e6, 1000.25},
                           {"E200341100000002", 1, -62.0, 2.0, 927.25e6, 1000.3}},
                          1000.54));
  ASSERT_TRUE(h.waitFor([&] { return h.roundCount() >= 1; }));
  std::lock_guard<std::mutex> lock(h.result_mutex);
  EXPECT_TRUE(h.capabilities.frequency.hopping);
  EXPECT_EQ(h.capabilities.country_code, 840);
  ASSERT_EQ(h.capabilities.frequency.hop_tables.size(), 1u);
  EXPECT_EQ(h.capabilities.frequency.hop_tables[0].frequencies_khz.size(), 50u);
  EXPECT_EQ(h.capabilities.frequency.hop_tables[0].frequencies_khz[25], 915250u);
  ASSERT_EQ(h.rounds[0].reads.size(), 2u);
  EXPECT_DOUBLE_EQ(h.rounds[0].reads[0].frequency_hz, 915.25e6);
  EXPECT_DOUBLE_EQ(h.rounds[0].reads[1].frequency_hz, 927.25e6);
  EXPECT_TRUE(h.refusals.empty());
}

TEST(SimLlrpReader, ASecondClientIsRefusedAndTheFirstReconnectsAfterADrop) {
  Harness h(testPort(1));
  LlrpClientConfig c;
  c.antennas = {1};
  h.startClient(c);
  ASSERT_TRUE(h.waitFor([&] { return h.connected >= 1 && h.running(); }));
  // A second client: ConnectionAttemptEvent status 2, a refusal on its side.
  std::vector<std::string> second_refusals;
  LlrpClientConfig c2 = c;
  c2.port = h.config.port;
  c2.host = "127.0.0.1";
  c2.response_timeout_s = 1.0;
  LlrpClientCallbacks cb2;
  cb2.refusal = [&](const std::string& request, const LlrpStatus&) { second_refusals.push_back(request); };
  std::atomic<bool> stop2{false};
  LlrpClient second(c2, cb2, [] { return 0.0; });
  std::thread t([&] { second.run(stop2); });
  ASSERT_TRUE(h.waitFor([&] { return second.counters().refusals.load() >= 1; }));
  stop2 = true;
  t.join();
  ASSERT_FALSE(second_refusals.empty());
  EXPECT_EQ(second_refusals[0], "connection");
  // The reader drops the first client (a crash); the client reconnects and the inventory runs again.
  {
    std::lock_guard<std::mutex> lock(h.mutex);
    h.reader->dropClient();
  }
  ASSERT_TRUE(h.waitFor([&] { return h.connected >= 2 && h.running(); }));
  EXPECT_EQ(h.disconnected, 1);
  EXPECT_TRUE(h.sendRound({{"E200341100000003", 1, -50.0, 1.0, 865.7e6, 1002.0}}, 1002.1));
  ASSERT_TRUE(h.waitFor([&] { return h.roundCount() >= 1; }));
}

TEST(SimLlrpReader, AnAntennaTheReaderDoesNotHaveIsRefusedAndRetried) {
  Harness h(testPort(2), 1);
  LlrpClientConfig c;
  c.antennas = {1, 2};
  h.startClient(c);
  ASSERT_TRUE(h.waitFor([&] {
    std::lock_guard<std::mutex> lock(h.result_mutex);
    return h.refusals.size() >= 2;  // refused, and refused again after the backoff
  }));
  EXPECT_FALSE(h.running());
  std::lock_guard<std::mutex> lock(h.result_mutex);
  EXPECT_NE(h.refusals[0].find("A_OutOfRange"), std::string::npos) << h.refusals[0];
  EXPECT_NE(h.refusals[0].find("antenna 2"), std::string::npos) << h.refusals[0];
}

TEST(SimLlrpReader, ShutdownStopsAndDeletesTheRoSpec) {
  Harness h(testPort(3));
  LlrpClientConfig c;
  c.antennas = {1};
  h.startClient(c);
  ASSERT_TRUE(h.waitFor([&] { return h.connected >= 1 && h.running(); }));
  h.stop_client = true;
  h.client_thread.join();
  ASSERT_TRUE(h.waitFor([&] {
    std::lock_guard<std::mutex> lock(h.mutex);
    return !h.reader->clientConnected();
  }));
  EXPECT_FALSE(h.running());
  std::lock_guard<std::mutex> lock(h.mutex);
  EXPECT_EQ(h.reader->refusals(), 0u);  // STOP, DELETE and CLOSE_CONNECTION were all accepted
  // The ROSpecEvent "end" that answers our STOP_ROSPEC is not taken for a reader ending it by itself.
  EXPECT_EQ(h.client->counters().rospec_restarts.load(), 0u);
}
