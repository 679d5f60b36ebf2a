// The parameter table is the one place of every default and range: config/tag_mapper.yaml (which the node
// loads and from which scripts/param_tables.py writes the README) must hold exactly the table's keys with its
// defaults, and its comments the table's ranges; the core's own checks must accept the whole table range.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "rfid_tag_mapper/TagMapperParameters.h"

using namespace rfid_tag_mapper;

namespace {

const std::string kConfig = std::string(RFID_TAG_MAPPER_SOURCE_DIR) + "/config/tag_mapper.yaml";

YAML::Node nodeOf(const YAML::Node& root, const std::string& name) {
  const auto dot = name.find('.');
  if (dot == std::string::npos) return root[name];
  const YAML::Node parent = root[name.substr(0, dot)];
  return parent ? parent[name.substr(dot + 1)] : YAML::Node();
}

void collectLeaves(const YAML::Node& map, const std::string& prefix, std::set<std::string>& out) {
  for (const auto& kv : map) {
    const std::string key = prefix + kv.first.Scalar();
    if (kv.second.IsMap()) {
      collectLeaves(kv.second, key + ".", out);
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

}  // namespace

TEST(TagMapperParameters, ConfigFileHoldsTheTablesKeysAndDefaults) {
  const YAML::Node root = YAML::LoadFile(kConfig);
  std::set<std::string> table_names, yaml_names;
  collectLeaves(root, "", yaml_names);
  for (const auto& e : tagMapperParameterTable()) {
    table_names.insert(e.name);
    const YAML::Node n = nodeOf(root, e.name);
    ASSERT_TRUE(n) << e.name << " is in the table but not in " << kConfig;
    const ParameterValue d = e.defaultValue();
    switch (e.type) {
      case ParameterType::kDouble: EXPECT_EQ(n.as<double>(), std::get<double>(d)) << e.name; break;
      case ParameterType::kInt: EXPECT_EQ(n.as<long long>(), std::get<long long>(d)) << e.name; break;
      case ParameterType::kBool: EXPECT_EQ(n.as<bool>(), std::get<bool>(d)) << e.name; break;
      case ParameterType::kChoice:
      case ParameterType::kString: EXPECT_EQ(n.as<std::string>(), std::get<std::string>(d)) << e.name; break;
      case ParameterType::kStringList: EXPECT_EQ(n.as<std::vector<std::string>>(), std::get<std::vector<std::string>>(d)) << e.name; break;
    }
  }
  EXPECT_EQ(yaml_names, table_names);
}

TEST(TagMapperParameters, ConfigCommentsStateTheTablesRangesOnly) {
  // A numeric range in a comment ("[0, 10]", "(0, 1]") is the table's range of that key, written once, and no
  // other comment line writes one (the README table is generated from these comments).
  const std::regex range(R"([\[(]\s*-?[0-9][0-9.e+-]*\s*,\s*-?[0-9][0-9.e+-]*\s*[\])])");
  const std::regex key_line(R"(^(\s*)([A-Za-z_][A-Za-z0-9_]*):([^#]*)(#(.*))?$)");
  std::ifstream in(kConfig);
  std::string line, parent;
  std::set<std::string> ranged;
  while (std::getline(in, line)) {
    std::smatch m;
    std::string name, comment;
    if (std::regex_match(line, m, key_line)) {
      const bool nested = !m[1].str().empty();
      std::string value = m[3].str();
      value.erase(0, value.find_first_not_of(' '));
      if (!nested && value.empty()) {
        parent = m[2].str();
        continue;
      }
      name = nested ? parent + "." + m[2].str() : m[2].str();
      comment = m[5].str();
    } else {
      const auto hash = line.find('#');
      comment = hash == std::string::npos ? "" : line.substr(hash);
    }
    std::vector<std::string> found;
    for (auto it = std::sregex_iterator(comment.begin(), comment.end(), range); it != std::sregex_iterator(); ++it) {
      found.push_back(it->str());
    }
    const ParameterEntry* e = name.empty() ? nullptr : findTagMapperParameter(name);
    if (e != nullptr && (e->type == ParameterType::kDouble || e->type == ParameterType::kInt)) {
      ASSERT_EQ(found.size(), 1u) << name << ": its comment must start with the table's range " << e->rangeText()
                                  << ": " << line;
      EXPECT_EQ(found[0], e->rangeText()) << name << ": " << line;
      EXPECT_EQ(comment.find_first_not_of(' '), comment.find(found[0])) << name << ": the range comes first: " << line;
      ranged.insert(name);
    } else {
      EXPECT_TRUE(found.empty()) << "a range outside the table: " << line;
    }
  }
  for (const auto& e : tagMapperParameterTable()) {
    if (e.type == ParameterType::kDouble || e.type == ParameterType::kInt) {
      EXPECT_EQ(ranged.count(e.name), 1u) << e.name;
    }
  }
}

TEST(TagMapperParameters, LoadingTheConfigGivesTheDefaults) {
  TagMapperParameters p;
  std::set<std::string> given;
  loadTagMapperParameters(kConfig, p, &given);
  EXPECT_EQ(given.size(), tagMapperParameterTable().size());
  for (const auto& e : tagMapperParameterTable()) EXPECT_EQ(e.get(p), e.defaultValue()) << e.name;
}

TEST(TagMapperParameters, NodeDefaultsForTheDisputedValues) {
  // Issue 19: the core, node and twin disagreed on these; the node's values (what users ran) hold everywhere.
  const TagMapperParameters p;
  EXPECT_TRUE(p.mapper.filter.compact_enabled);
  EXPECT_EQ(p.mapper.batch_rounds, 1);
  EXPECT_EQ(p.mapper.threads, 1);
  EXPECT_EQ(findTagMapperParameter("likelihood_exponent")->rangeText(), "[0.001, 1]");
  EXPECT_EQ(findTagMapperParameter("kld.delta")->rangeText(), "[1e-09, 0.5]");
  EXPECT_NO_THROW(p.validate());
}

TEST(TagMapperParameters, CoreChecksAcceptTheWholeTableRange) {
  // validate() writes the ranges once (the table); the core structs' own checks may only be looser, so a value
  // the table allows never fails later in a constructor. Each numeric parameter at its min and at its max:
  for (const auto& e : tagMapperParameterTable()) {
    if (e.type != ParameterType::kDouble && e.type != ParameterType::kInt) continue;
    for (const double bound : {e.min, e.max}) {
      TagMapperParameters p;
      if (e.name == "z_min") p.mapper.filter.z_max = 100.0;            // keep z_max >= z_min
      if (e.name == "z_max") p.mapper.filter.z_min = -100.0;
      if (e.name == "rss_min") p.mapper.rss_max = 50.0;
      if (e.name == "rss_max") p.mapper.rss_min = -200.0;
      if (e.name == "shard_index") p.mapper.shard_count = 100000;
      if (e.name == "z_levels" && bound == 1.0) continue;
      if (e.name == "rss_min" && bound == 50.0) continue;            // needs rss_max above it
      if (e.name == "rss_max" && bound == -200.0) continue;
      if (e.type == ParameterType::kDouble) {
        e.set(p, ParameterValue(bound));
      } else {
        e.set(p, ParameterValue(static_cast<long long>(bound)));
      }
      EXPECT_NO_THROW(p.validate()) << e.name << " = " << bound;
      EXPECT_NO_THROW(TagMapper mapper(p.mapper)) << e.name << " = " << bound;
    }
  }
}

TEST(TagMapperParameters, OutOfRangeNamesTheParameterAndItsRange) {
  TagMapperParameters p;
  p.mapper.kld.delta = 0.7;
  try {
    p.validate();
    FAIL() << "kld.delta 0.7 accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.name(), "kld.delta");
    EXPECT_EQ(e.detail(), "value 0.7 is outside the allowed range [1e-09, 0.5]");
  }
  TagMapperParameters q;
  q.mapper.shard_count = 3;
  q.mapper.shard_index = 3;
  try {
    q.validate();
    FAIL() << "shard_index 3 of 3 accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.name(), "shard_index");
  }
  TagMapperParameters r;
  r.pipeline.pose_source = "gps";
  EXPECT_THROW(r.validate(), ParameterError);
}

TEST(TagMapperParameters, FlagsParseEveryType) {
  TagMapperParameters p;
  setTagMapperParameter(p, *findTagMapperParameter("kld.delta"), "0.02");
  setTagMapperParameter(p, *findTagMapperParameter("particles"), "500");
  setTagMapperParameter(p, *findTagMapperParameter("compact.enabled"), "off");
  setTagMapperParameter(p, *findTagMapperParameter("dims"), "2");
  setTagMapperParameter(p, *findTagMapperParameter("antennas"), "a,b");
  EXPECT_EQ(p.mapper.kld.delta, 0.02);
  EXPECT_EQ(p.mapper.filter.particles, 500);
  EXPECT_FALSE(p.mapper.filter.compact_enabled);
  EXPECT_EQ(p.mapper.filter.dims, FilterDims::k2D);
  EXPECT_EQ(p.mapper.antennas, (std::vector<std::string>{"a", "b"}));
  EXPECT_THROW(setTagMapperParameter(p, *findTagMapperParameter("particles"), "5.5"), ParameterError);
  EXPECT_THROW(setTagMapperParameter(p, *findTagMapperParameter("kld.delta"), "0.9"), ParameterError);
  EXPECT_THROW(setTagMapperParameter(p, *findTagMapperParameter("dims"), "4"), ParameterError);
  EXPECT_THROW(setTagMapperParameter(p, *findTagMapperParameter("kld.enabled"), "maybe"), ParameterError);
}

TEST(TagMapperParameters, ParticlesFollowDimsUnlessGiven) {
  TagMapperParameters p;
  p.mapper.filter.dims = FilterDims::k2D;
  applyDependentDefaults(p, {"dims"});
  EXPECT_EQ(p.mapper.filter.particles, 1000);
  TagMapperParameters q;
  q.mapper.filter.dims = FilterDims::k2D;
  q.mapper.filter.particles = 13000;
  applyDependentDefaults(q, {"dims", "particles"});
  EXPECT_EQ(q.mapper.filter.particles, 13000);
}

TEST(TagMapperParameters, FileRefusesUnknownKeysAndBadValues) {
  TagMapperParameters p;
  EXPECT_THROW(loadTagMapperParameters(tempFile("kld:\n  delat: 0.1\n"), p), std::runtime_error);
  EXPECT_THROW(loadTagMapperParameters(tempFile("particels: 10\n"), p), std::runtime_error);
  EXPECT_THROW(loadTagMapperParameters(tempFile("particles: 2.5\n"), p), std::runtime_error);
  EXPECT_THROW(loadTagMapperParameters(tempFile("kld:\n  delta: 0.9\n"), p), std::runtime_error);
  std::set<std::string> given;
  loadTagMapperParameters(tempFile("kld:\n  delta: 0.1\npose_source: amcl\nantennas: [x]\n"), p, &given);
  EXPECT_EQ(p.mapper.kld.delta, 0.1);
  EXPECT_EQ(p.pipeline.pose_source, "amcl");
  EXPECT_EQ(p.mapper.antennas, std::vector<std::string>{"x"});
  EXPECT_EQ(given, (std::set<std::string>{"kld.delta", "pose_source", "antennas"}));
  try {
    loadTagMapperParameters(tempFile("tf_wait: 0.5\nkld:\n  delta: 0.9\n"), p);
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(":3:"), std::string::npos) << what;  // the line of the bad value
    EXPECT_NE(what.find("[1e-09, 0.5]"), std::string::npos) << what;
  }
}
