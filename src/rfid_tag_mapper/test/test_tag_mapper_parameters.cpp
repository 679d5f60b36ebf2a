// The parameter table is the one place of every default and range: config/tag_mapper.yaml (which the node
// loads, written by scripts/param_tables.py from the table) must hold exactly the table's keys with its
// defaults; the core's own checks must accept the whole table range; a bad value is refused naming it.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <rfid_core/CommandLine.h>
#include <rfid_core/ConfigError.h>
#include <rfid_core/TestParameterTable.h>

#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "rfid_tag_mapper/TagMapperParameters.h"
#include "rfid_tag_mapper/PhaseTrack.h"
#include "rfid_tag_mapper/TagFilter.h"
#include "rfid_tag_mapper/KldSampler.h"

using namespace rfid_tag_mapper;

namespace {

const std::string kConfig = std::string(RFID_TAG_MAPPER_SOURCE_DIR) + "/config/tag_mapper.yaml";

void collectLeaves(const YAML::Node& map, const std::string& prefix, std::set<std::string>& out) {
  for (const auto& kv : map) {
    const std::string key = prefix + kv.first.Scalar();
    if (kv.second.IsMap()) {
      collectLeaves(kv.second, key + "/", out);
    } else {
      out.insert(key);
    }
  }
}

std::string tempFile(const std::string& text) {
  const std::string path = ::testing::TempDir() + "/tag_mapper_params_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml";
  std::ofstream(path) << text;
  return path;
}

// The table's flags as map_tags declares and applies them.
void applyFlags(TagMapperParameters& p, std::vector<std::string> args) {
  const rfid_core::ParameterTable table = p.table();
  rfid_core::CommandLine cl("test", "");
  table.declareFlags(cl);
  args.insert(args.begin(), "test");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  ASSERT_TRUE(cl.parse(static_cast<int>(argv.size()), argv.data()));
  table.applyFlags(cl);
}

// [lo, hi] of a numeric entry's range text.
std::pair<std::string, std::string> bounds(const rfid_core::ParameterEntry& e) {
  const auto comma = e.range.find(", ");
  return {e.range.substr(1, comma - 1), e.range.substr(comma + 2, e.range.size() - comma - 3)};
}

}  // namespace

TEST(TagMapperParameters, ConfigFileHoldsTheTablesKeysAndDefaults) {
  TagMapperParameters loaded;
  loadTagMapperParameters(kConfig, loaded);
  TagMapperParameters d;
  const rfid_core::ParameterTable defaults = d.table();
  rfid_core_test::expectValuesAreDefaults(loaded.table(), defaults);
  EXPECT_TRUE(loaded.outputs.model_file.empty());  // the model is per robot, not a default
  std::set<std::string> table_names, yaml_names;
  collectLeaves(YAML::LoadFile(kConfig), "", yaml_names);
  for (const auto& e : defaults.entries()) {
    if (e.name != "model_file") table_names.insert(e.name);  // commented out: per robot
  }
  EXPECT_EQ(yaml_names, table_names);
  EXPECT_NO_THROW(loaded.validate());
}

TEST(TagMapperParameters, NodeDefaultsForTheDisputedValues) {
  // Issue 19: the core, node and twin disagreed on these; the node's values (what users ran) hold everywhere.
  TagMapperParameters p;
  EXPECT_TRUE(p.mapper.filter.compact_enabled);
  EXPECT_EQ(p.mapper.batch_rounds, 1);
  EXPECT_EQ(p.mapper.threads, 1);
  const rfid_core::ParameterTable t = p.table();
  EXPECT_EQ(t.find("likelihood_exponent")->range, "[0.001, 1]");
  EXPECT_EQ(t.find("kld/delta")->range, "[1e-09, 0.5]");
  EXPECT_NO_THROW(p.validate());
}

TEST(TagMapperParameters, FlagNamesAreDistinct) {
  // map_tags declares one flag per entry (ParameterTable::flagName): two names may not share one.
  TagMapperParameters p;
  const rfid_core::ParameterTable table = p.table();
  std::set<std::string> flags;
  for (const auto& e : table.entries()) EXPECT_TRUE(flags.insert(rfid_core::ParameterTable::flagName(e.name)).second) << e.name;
}

TEST(TagMapperParameters, CoreStructsCheckThroughTheTable) {
  // The core's validate() is the table's: a value just outside a row's range is refused by the component
  // itself, naming the table's parameter (kld/delta: [1e-09, 0.5]; particles: [1, 1e7]; phase/min_baseline: [0, 10]).
  KldParams kld;
  kld.delta = 0.6;
  try {
    KldSampler sampler(kld);
    ADD_FAILURE() << "kld delta 0.6 accepted";
  } catch (const rfid_core::ParameterError& e) {
    EXPECT_EQ(e.name(), "kld/delta");
  }
  TagFilterParams filter;
  filter.particles = 0;
  try {
    TagFilter f(filter, 1);
    ADD_FAILURE() << "0 particles accepted";
  } catch (const rfid_core::ParameterError& e) {
    EXPECT_EQ(e.name(), "particles");
  }
  PhaseTrackParams track;
  track.min_baseline = 10.5;
  try {
    track.validate();
    ADD_FAILURE() << "min_baseline 10.5 accepted";
  } catch (const rfid_core::ParameterError& e) {
    EXPECT_EQ(e.name(), "phase/min_baseline");
  }
}

TEST(TagMapperParameters, CoreChecksAcceptTheWholeTableRange) {
  // validate() writes the ranges once (the table) and the core structs check through it, so a value the
  // table allows never fails later in a constructor. Each numeric parameter at its min and at its max:
  TagMapperParameters d;
  const rfid_core::ParameterTable defaults = d.table();
  int checked = 0;
  for (const auto& entry : defaults.entries()) {
    if (entry.type != "real" && entry.type != "integer") continue;
    const auto [lo, hi] = bounds(entry);
    for (const std::string& bound : {lo, hi}) {
      TagMapperParameters p;
      if (entry.name == "z_min") p.mapper.filter.z_max = 100.0;  // keep z_max >= z_min
      if (entry.name == "z_max") p.mapper.filter.z_min = -100.0;
      if (entry.name == "rss_min") p.mapper.rss_max = 50.0;
      if (entry.name == "rss_max") p.mapper.rss_min = -200.0;
      if (entry.name == "shard_index") p.mapper.shard_count = 100000;
      if (entry.name == "rss_min" && bound == "50") continue;  // needs rss_max above it
      if (entry.name == "rss_max" && bound == "-200") continue;
      const rfid_core::ParameterTable t = p.table();
      EXPECT_NO_THROW(t.find(entry.name)->set(YAML::Node(bound), [&](const std::string& problem) {
        throw std::invalid_argument(entry.name + ": " + problem);
      })) << entry.name << " = " << bound;
      EXPECT_NO_THROW(p.validate()) << entry.name << " = " << bound;
      EXPECT_NO_THROW(TagMapper mapper(p.mapper)) << entry.name << " = " << bound;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 120);  // 61 numeric parameters, two bounds each, two skipped
}

TEST(TagMapperParameters, OutOfRangeNamesTheParameterAndItsRange) {
  TagMapperParameters p;
  p.mapper.kld.delta = 0.7;
  try {
    p.validate();
    FAIL() << "kld/delta 0.7 accepted";
  } catch (const rfid_core::ParameterError& e) {
    EXPECT_EQ(e.name(), "kld/delta");
    EXPECT_EQ(e.problem().rfind("value 0.7 is outside the allowed range [1e-09, 0.5]", 0), 0u) << e.problem();
  }
  TagMapperParameters q;
  q.mapper.shard_count = 3;
  q.mapper.shard_index = 3;
  try {
    q.validate();
    FAIL() << "shard_index 3 of 3 accepted";
  } catch (const rfid_core::ParameterError& e) {
    EXPECT_EQ(e.name(), "shard_index");
  }
  TagMapperParameters r;
  r.mapper.filter.z_min = 2.0;
  r.mapper.filter.z_max = 1.0;
  try {
    r.validate();
    FAIL() << "z_max 1 below z_min 2 accepted";
  } catch (const rfid_core::ParameterError& e) {
    EXPECT_EQ(e.name(), "z_max");
    EXPECT_EQ(e.problem(), "value 1 is below z_min = 2");
  }
  TagMapperParameters s;
  s.pipeline.pose_source = "gps";
  EXPECT_THROW(s.validate(), rfid_core::ParameterError);
  TagMapperParameters u;
  u.pipeline.map_frame = "";
  EXPECT_THROW(u.validate(), rfid_core::ParameterError);
}

TEST(TagMapperParameters, FlagsParseEveryType) {
  TagMapperParameters p;
  applyFlags(p, {"--kld-delta", "0.02", "--particles", "500", "--compact-enabled", "off", "--dims", "2", "--antennas",
                 "a,b", "--phase-period", "pi", "--seed", "7"});
  EXPECT_EQ(p.mapper.kld.delta, 0.02);
  EXPECT_EQ(p.mapper.filter.particles, 500);
  EXPECT_FALSE(p.mapper.filter.compact_enabled);
  EXPECT_EQ(p.mapper.filter.dims, FilterDims::k2D);
  EXPECT_EQ(p.mapper.antennas, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(p.mapper.phase.track.period, M_PI);
  EXPECT_EQ(p.mapper.seed, 7u);
  EXPECT_THROW(applyFlags(p, {"--particles", "5.5"}), std::invalid_argument);
  EXPECT_THROW(applyFlags(p, {"--kld-delta", "0.9"}), std::invalid_argument);
  EXPECT_THROW(applyFlags(p, {"--dims", "4"}), std::invalid_argument);
  EXPECT_THROW(applyFlags(p, {"--kld-enabled", "maybe"}), std::invalid_argument);
}

TEST(TagMapperParameters, ParticlesFollowDimsUnlessGiven) {
  TagMapperParameters p;
  loadTagMapperParameters(tempFile("dims: '2'\n"), p);
  EXPECT_EQ(p.mapper.filter.particles, 1000);
  TagMapperParameters q;
  loadTagMapperParameters(tempFile("dims: '2'\nparticles: 13000\n"), q);
  EXPECT_EQ(q.mapper.filter.particles, 13000);
  // Across sources: a later source's dims keeps an earlier source's particles, and the other way round.
  TagMapperParameters r;
  loadTagMapperParameters(tempFile("particles: 5000\n"), r);
  applyFlags(r, {"--dims", "2"});
  EXPECT_EQ(r.mapper.filter.particles, 5000);
  TagMapperParameters s;
  loadTagMapperParameters(tempFile("dims: '2'\n"), s);
  applyFlags(s, {"--particles", "300"});
  EXPECT_EQ(s.mapper.filter.particles, 300);
  TagMapperParameters t;
  applyFlags(t, {"--dims", "3"});
  EXPECT_EQ(t.mapper.filter.particles, 13000);
}

TEST(TagMapperParameters, FileRefusesUnknownKeysAndBadValues) {
  TagMapperParameters p;
  EXPECT_THROW(loadTagMapperParameters(tempFile("kld:\n  delat: 0.1\n"), p), rfid_core::ConfigError);
  EXPECT_THROW(loadTagMapperParameters(tempFile("particels: 10\n"), p), rfid_core::ConfigError);
  EXPECT_THROW(loadTagMapperParameters(tempFile("particles: 2.5\n"), p), rfid_core::ConfigError);
  EXPECT_THROW(loadTagMapperParameters(tempFile("kld:\n  delta: 0.9\n"), p), rfid_core::ConfigError);
  TagMapperParameters q;
  loadTagMapperParameters(tempFile("kld:\n  delta: 0.1\npose_source: amcl\nantennas: [x]\n"), q);
  EXPECT_EQ(q.mapper.kld.delta, 0.1);
  EXPECT_EQ(q.pipeline.pose_source, "amcl");
  EXPECT_EQ(q.mapper.antennas, std::vector<std::string>{"x"});
  try {
    loadTagMapperParameters(tempFile("tf_wait: 0.5\nkld:\n  delta: 0.9\n"), q);
    FAIL() << "kld/delta 0.9 accepted";
  } catch (const rfid_core::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(":3:"), std::string::npos) << what;  // the line of the bad value
    EXPECT_NE(what.find("'kld/delta'"), std::string::npos) << what;
    EXPECT_NE(what.find("[1e-09, 0.5]"), std::string::npos) << what;
  }
}
