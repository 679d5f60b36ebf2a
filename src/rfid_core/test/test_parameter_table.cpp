#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "rfid_core/CommandLine.h"
#include "rfid_core/ConfigError.h"
#include "rfid_core/ParameterTable.h"
#include "rfid_core/YamlMap.h"

namespace {

enum class Mode { kFast, kExact };

struct Params {
  double gain = 0.5;
  int particles = 100;
  std::uint64_t seed = 7;
  bool verbose = false;
  std::string frame = "map";
  Mode mode = Mode::kFast;
  std::vector<std::string> antennas{"left", "right"};
  std::vector<double> offset{0.0, 0.0, 0.25};
  double motion_noise = 0.1;

  rfid_core::ParameterTable table() {
    rfid_core::ParameterTable t("test");
    t.add("gain", gain, 0.0, 1.0, "fraction");
    t.add("particles", particles, 1, 1000, "count");
    t.add("seed", seed, 2147483647, "rng seed");
    t.add("verbose", verbose, "log more");
    t.addText("frame", frame, false, "tf frame");
    t.addChoice<Mode>("mode", mode, {{"fast", Mode::kFast}, {"exact", Mode::kExact}}, "update");
    t.addTexts("antennas", antennas, "frames");
    t.addReals("offset", offset, 3, -10.0, 10.0, "m");
    t.add("motion/noise", motion_noise, 0.0, 2.0, "m/m");
    return t;
  }
};

rfid_core::YamlMap yaml(const std::string& text) { return rfid_core::YamlMap(YAML::Load(text), "p.yaml", ""); }

std::string readError(Params& p, const std::string& text) {
  try {
    rfid_core::YamlMap m = yaml(text);
    p.table().readAll(m);
  } catch (const rfid_core::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ParameterTable, DefaultsAreTheStructsInitializers) {
  Params p;
  const rfid_core::ParameterTable t = p.table();
  ASSERT_EQ(t.entries().size(), 9u);
  EXPECT_EQ(t.find("gain")->default_value, "0.5");
  EXPECT_EQ(t.find("gain")->range, "[0, 1]");
  EXPECT_EQ(t.find("particles")->default_value, "100");
  EXPECT_EQ(t.find("mode")->default_value, "fast");
  EXPECT_EQ(t.find("mode")->range, "fast, exact");
  EXPECT_EQ(t.find("antennas")->default_value, "[left, right]");
  EXPECT_EQ(t.find("offset")->default_value, "[0, 0, 0.25]");
  EXPECT_EQ(t.find("motion/noise")->default_value, "0.1");
  EXPECT_NO_THROW(t.validate());
}

TEST(ParameterTable, ReadsNestedYamlAndLeavesAbsentKeys) {
  Params p;
  rfid_core::YamlMap m = yaml("gain: 0.25\nmode: exact\nseed: 42\nmotion: {noise: 0.3}\nantennas: a, b ,c\n");
  p.table().readAll(m);
  EXPECT_EQ(p.gain, 0.25);
  EXPECT_EQ(p.mode, Mode::kExact);
  EXPECT_EQ(p.seed, 42u);
  EXPECT_EQ(p.motion_noise, 0.3);
  EXPECT_EQ(p.antennas, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(p.particles, 100);  // absent: unchanged
}

TEST(ParameterTable, RefusesWithFileLineParameterAndRange) {
  Params p;
  EXPECT_EQ(readError(p, "gain: 1.5\n"), "p.yaml:1: test parameter 'gain' value 1.5 is outside the allowed range [0, 1]");
  EXPECT_EQ(readError(p, "x: 1\nparticles: 2.5\n"), "p.yaml:2: test parameter 'particles' must be an integer, got '2.5'");
  EXPECT_EQ(readError(p, "mode: slow\n"), "p.yaml:1: test parameter 'mode' value 'slow' is not one of: fast, exact");
  EXPECT_EQ(readError(p, "frame: ''\n"), "p.yaml:1: test parameter 'frame' must not be empty");
  EXPECT_EQ(readError(p, "offset: [1, 2]\n"), "p.yaml:1: test parameter 'offset' must have 3 numbers, has 2");
  EXPECT_EQ(readError(p, "verbose: maybe\n"), "p.yaml:1: test parameter 'verbose' must be true or false");
  EXPECT_EQ(readError(p, "gain: .nan\n"), "p.yaml:1: test parameter 'gain' must be a finite number, got '.nan'");
  EXPECT_EQ(readError(p, "motion: {nois: 1}\n"), "p.yaml:1: motion: unknown key 'nois' (allowed: noise)");
  EXPECT_EQ(readError(p, "gian: 1\n"), "p.yaml:1: unknown key 'gian' (allowed: gain, particles, seed, verbose, frame, mode, antennas, offset, motion)");
}

TEST(ParameterTable, ValidateNamesTheParameterAndItsRange) {
  Params p;
  p.particles = 0;
  try {
    p.table().validate();
    FAIL() << "particles = 0 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "test parameter 'particles' value 0 is outside the allowed range [1, 1000] (count)");
  }
}

TEST(ParameterTable, FlagsUseDashedNamesAndTheSameParser) {
  Params p;
  const rfid_core::ParameterTable t = p.table();
  rfid_core::CommandLine cl("prog", "test");
  t.declareFlags(cl);
  const char* argv[] = {"prog", "--motion-noise", "0.7", "--mode", "exact", "--offset", "[1, 2, 3]"};
  ASSERT_TRUE(cl.parse(7, argv));
  t.applyFlags(cl);
  EXPECT_EQ(p.motion_noise, 0.7);
  EXPECT_EQ(p.mode, Mode::kExact);
  EXPECT_EQ(p.offset, (std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_EQ(p.gain, 0.5);

  rfid_core::CommandLine bad("prog", "test");
  t.declareFlags(bad);
  const char* argv2[] = {"prog", "--gain", "2"};
  ASSERT_TRUE(bad.parse(3, argv2));
  try {
    t.applyFlags(bad);
    FAIL() << "--gain 2 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "--gain value 2 is outside the allowed range [0, 1]");
  }
  // An empty flag value is the empty text (not YAML's null): refused here because frame may not be empty.
  rfid_core::CommandLine empty("prog", "test");
  t.declareFlags(empty);
  const char* argv3[] = {"prog", "--frame", ""};
  ASSERT_TRUE(empty.parse(3, argv3));
  try {
    t.applyFlags(empty);
    FAIL() << "--frame '' was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "--frame must not be empty");
  }
}

TEST(ParameterTable, RealsRoundTripThroughTheirText) {
  Params p;
  p.gain = 0.1 + 0.2;  // 0.30000000000000004
  const rfid_core::ParameterTable t = p.table();
  EXPECT_EQ(t.find("gain")->default_value, "0.30000000000000004");
  Params q;
  const rfid_core::ParameterTable tq = q.table();
  tq.find("gain")->set(YAML::Load(t.find("gain")->default_value), [](const std::string& problem) {
    throw std::runtime_error(problem);
  });
  EXPECT_EQ(q.gain, p.gain);
}
