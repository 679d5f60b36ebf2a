// SimRunConfig: the one table of scenario, world and seed that the simulator's nodes and generate_dataset read.
#include <gtest/gtest.h>

#include <rfid_core/CommandLine.h>

#include "rfid_sim_reader/SimRunConfig.h"

using rfid_sim_reader::SimRunConfig;

namespace {

// Applies `--name value` pairs through the table's flags, as generate_dataset does.
SimRunConfig fromFlags(std::vector<const char*> args) {
  SimRunConfig c;
  rfid_core::ParameterTable t = c.table();
  rfid_core::CommandLine cl("prog", "test");
  t.declareFlags(cl);
  args.insert(args.begin(), "prog");
  if (!cl.parse(static_cast<int>(args.size()), args.data())) throw std::runtime_error("help");
  t.applyFlags(cl);
  return c;
}

}  // namespace

TEST(SimRunConfig, FlagsFillTheTableAndItsDefaultsStand) {
  const SimRunConfig c = fromFlags({"--scenario", "liu_b110", "--seed", "7"});
  EXPECT_EQ(c.scenario, "liu_b110");
  EXPECT_EQ(c.world, "");  // the scenario's world
  EXPECT_EQ(c.seed, 7u);
  EXPECT_NO_THROW(c.validate());
}

TEST(SimRunConfig, RefusesWhatANodeCouldNotTake) {
  // ROS integer parameters are 32-bit: a larger seed could never be replayed live.
  EXPECT_THROW(fromFlags({"--scenario", "s", "--seed", "2147483648"}), std::invalid_argument);
  EXPECT_THROW(fromFlags({"--scenario", "s", "--seed", "-1"}), std::invalid_argument);
  EXPECT_EQ(fromFlags({"--scenario", "s", "--seed", "2147483647"}).seed, 2147483647u);
  try {
    SimRunConfig{}.validate();
    FAIL() << "a run without a scenario was accepted";
  } catch (const rfid_core::ParameterError& e) {
    EXPECT_EQ(e.name(), "scenario");
  }
}
