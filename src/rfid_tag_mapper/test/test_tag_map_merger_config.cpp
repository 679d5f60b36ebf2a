// tag_map_merger's parameter table: config/tag_map_merger.yaml (written by scripts/param_tables.py from it)
// holds exactly its defaults, and the checks across parameters name the parameter.
#include <gtest/gtest.h>

#include <rfid_core/TestParameterTable.h>
#include <rfid_core/YamlMap.h>

#include "rfid_tag_mapper/TagMapMergerConfig.h"

using namespace rfid_tag_mapper;

TEST(TagMapMergerConfig, ShippedConfigEqualsTheTable) {
  TagMapMergerConfig loaded;
  rfid_core::YamlMap root = rfid_core::YamlMap::loadFile(std::string(RFID_TAG_MAPPER_SOURCE_DIR) + "/config/tag_map_merger.yaml");
  loaded.table().readAll(root);  // every key of the file is a parameter
  TagMapMergerConfig d;
  const rfid_core::ParameterTable defaults = d.table();
  rfid_core_test::expectValuesAreDefaults(loaded.table(), defaults);
  for (const auto& e : defaults.entries()) EXPECT_TRUE(root.has(e.name)) << e.name << " is missing from the file";
  EXPECT_NO_THROW(loaded.validate());
}

TEST(TagMapMergerConfig, ChecksAcrossParametersNameTheParameter) {
  TagMapMergerConfig c;
  c.shards = 2;
  c.shard_topic = "rfid/tag_map";  // both shards on one topic
  try {
    c.validate();
    FAIL() << "a shard topic without {i} accepted for 2 shards";
  } catch (const rfid_core::ParameterError& e) {
    EXPECT_EQ(e.name(), "shard_topic");
  }
  c.shards = 1;
  EXPECT_NO_THROW(c.validate());  // one shard needs no index
  c.cloud_sd_good = 0.5;
  c.cloud_sd_bad = 0.5;  // the colour ramp needs a width
  try {
    c.validate();
    FAIL() << "cloud_sd_bad = cloud_sd_good accepted";
  } catch (const rfid_core::ParameterError& e) {
    EXPECT_EQ(e.name(), "cloud_sd_bad");
    EXPECT_NE(e.problem().find("[0.501, 1000]"), std::string::npos) << e.problem();
  }
  c.cloud_sd_bad = 0.501;
  EXPECT_NO_THROW(c.validate());
  c.marker_nearest = 100001;
  EXPECT_THROW(c.validate(), rfid_core::ParameterError);
}
