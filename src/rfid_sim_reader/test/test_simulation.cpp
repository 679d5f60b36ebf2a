#include "rfid_sim_reader/DataPaths.h"
#include "rfid_sim_reader/Simulation.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rfid_sim_reader;

namespace {
struct Recorder : SimulationSink {
  std::vector<SimInventory> inventories;
  std::vector<SimFloorRead> floor;
  std::vector<OdometrySample> samples;
  std::vector<double> stamps;
  void odometry(const OdometrySample& o) override { samples.push_back(o), stamps.push_back(o.stamp); }
  void amcl(const AmclSample& a) override { stamps.push_back(a.stamp); }
  void mapToOdom(const MapToOdomSample& m) override { stamps.push_back(m.stamp); }
  void inventory(const SimInventory& i) override { inventories.push_back(i), stamps.push_back(i.stamp); }
  void floorRead(const SimFloorRead& r) override { floor.push_back(r), stamps.push_back(r.stamp); }
};

Scenario shortLiu() {
  Scenario s = loadScenario(resolveScenario("liu_b110"));
  s.min_inventories = 150;
  return s;
}
}  // namespace

TEST(Simulation, DeterministicForASeedAndDifferentForAnother) {
  const World world = loadWorld(resolveWorld("liu_lab"));
  const Scenario s = shortLiu();
  Recorder a, b, c;
  Simulation(world, s, 5).run(a);
  Simulation(world, s, 5).run(b);
  Simulation(world, s, 6).run(c);
  ASSERT_EQ(a.inventories.size(), 150u);
  ASSERT_EQ(a.inventories.size(), b.inventories.size());
  std::size_t reads = 0, differ = 0;
  for (std::size_t i = 0; i < a.inventories.size(); ++i) {
    ASSERT_EQ(a.inventories[i].reads.size(), b.inventories[i].reads.size());
    for (std::size_t k = 0; k < a.inventories[i].reads.size(); ++k) {
      EXPECT_EQ(a.inventories[i].reads[k].epc, b.inventories[i].reads[k].epc);
      EXPECT_EQ(a.inventories[i].reads[k].rssi_dbm, b.inventories[i].reads[k].rssi_dbm);
    }
    reads += a.inventories[i].reads.size();
    differ += a.inventories[i].reads.size() != c.inventories[i].reads.size();
  }
  EXPECT_GT(reads, 150u * 5);  // the lab is seen: > 5 reads per round
  EXPECT_GT(differ, 20u);
  EXPECT_EQ(a.samples.back().odom.x, b.samples.back().odom.x);
  EXPECT_NE(a.samples.back().odom.x, c.samples.back().odom.x);
  // The true path does not depend on the seed (the run's end does: it stops after 150 rounds).
  ASSERT_GT(c.samples.size(), 3000u);
  EXPECT_EQ(a.samples[3000].truth.x, c.samples[3000].truth.x);
  EXPECT_EQ(a.samples[3000].truth.theta, c.samples[3000].truth.theta);
}

TEST(Simulation, SamplesAreReleasedInTimeOrderAndRespectTheSpeedLimit) {
  const World world = loadWorld(resolveWorld("liu_lab"));
  Recorder r;
  const SimulationSummary sum = Simulation(world, shortLiu(), 1).run(r);
  for (std::size_t i = 1; i < r.stamps.size(); ++i) ASSERT_LE(r.stamps[i - 1], r.stamps[i]);
  for (const auto& o : r.samples) ASSERT_LE(o.true_twist.vx, 0.2 + 1e-12);
  EXPECT_NEAR(sum.distance / (sum.end - sum.start), 0.17, 0.04);  // mostly at 0.2 m/s, slower in turns
}

TEST(Simulation, MecanumFloorScenarioProducesPollsAndReads) {
  const World world = loadWorld(resolveWorld("navifloor"));
  const Scenario s = loadScenario(resolveScenario("navifloor_square_cw5"));
  Recorder r;
  const SimulationSummary sum = Simulation(world, s, 2).run(r);
  // A 4 m square at 0.3 m/s polled every 30 ms; about half of the floor lies inside some tag's circle.
  EXPECT_NEAR(sum.distance, 16.0, 0.3);
  EXPECT_NEAR(static_cast<double>(sum.floor_detections) / sum.floor_polls, 0.5, 0.1);
  EXPECT_NEAR(r.samples.back().truth.x, 2.0, 0.06);  // ends where it started
  EXPECT_NEAR(r.samples.back().truth.y, 1.5, 0.06);
  EXPECT_NE(r.samples.back().coupling_error, 0.0);
}
