// Decode -> message: one RO_ACCESS_REPORT of N tag reads (EPCData 64 bit, AntennaID, PeakRSSI,
// ChannelIndex, FirstSeenTimestampUTC, Impinj phase and peak RSSI) framed from the byte stream, decoded,
// assembled into a round with its AISpec end and converted to rfid_msgs::Inventory. items_per_second =
// reads per second (the target: >= 2000 reads/s).
#include "InventoryFromRound.h"
#include "rfid_llrp/ReaderMessages.h"
#include "rfid_llrp/RoundAssembler.h"

#include <benchmark/benchmark.h>

using namespace rfid_llrp;

static void BM_DecodeReportToInventory(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  RoAccessReport report;
  for (int i = 0; i < n; ++i) {
    TagReport t;
    t.epc = {0xE2, 0x00, 0x34, 0x11, 0x00, 0x00, static_cast<std::uint8_t>(i >> 8), static_cast<std::uint8_t>(i)};
    t.epc_bits = 64;
    t.antenna_id = static_cast<std::uint16_t>(1 + i % 2);
    t.has_peak_rssi = true;
    t.peak_rssi_dbm = -60;
    t.channel_index = static_cast<std::uint16_t>(1 + i % 4);
    t.has_first_seen_utc = true;
    t.first_seen_utc_us = 1000000000ull + static_cast<std::uint64_t>(i) * 1000;
    t.has_impinj_phase = true;
    t.impinj_phase = static_cast<std::uint16_t>(i % 4096);
    t.has_impinj_rssi = true;
    t.impinj_rssi_dbm100 = -6050;
    report.tags.push_back(t);
  }
  const std::vector<std::uint8_t> bytes = encodeRoAccessReport(1, report);
  FrequencyInformation f;
  f.fixed_khz = {865700, 866300, 866900, 867500};
  const std::vector<AntennaFrame> antennas = {{1, "rfid_antenna_bottom"}, {2, "rfid_antenna_top"}};
  RoundAssembler assembler(f, 1, 0.3);
  MessageFramer framer;
  RoAccessReport decoded;
  std::vector<Round> rounds;
  rfid_msgs::Inventory inv;
  std::uint64_t end = 2000000000ull;
  for (auto _ : state) {
    framer.append(bytes.data(), bytes.size());
    Message m;
    framer.next(m);
    decodeRoAccessReport(m, decoded);
    rounds.clear();
    assembler.onReport(decoded, 0.0, rounds);
    assembler.onAiSpecEnd(end++, true, 0.0, rounds);
    std::size_t unknown = 0, empty = 0;
    toInventory(rounds.at(0), antennas, "base_link", "llrp_reader", 30.0f, 0.0, inv, unknown, empty);
    benchmark::DoNotOptimize(inv.reads.data());
  }
  state.SetItemsProcessed(state.iterations() * n);
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes.size()));
}
BENCHMARK(BM_DecodeReportToInventory)->Arg(1)->Arg(30)->Arg(300);

BENCHMARK_MAIN();
