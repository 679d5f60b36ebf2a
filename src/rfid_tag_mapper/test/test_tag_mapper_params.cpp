// rfid_tag_mapper and tag_map_merger started with a bad parameter stop at start-up with exit code 2 and a
// message naming the parameter and what is allowed (the test starts the nodes itself against rostest's
// master); --print-parameters prints the table without a master.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <string>

#include "rfid_core/TestNodeRun.h"

namespace {

struct Case {
  std::string args, message;
};

void expectRefused(const std::string& binary, const Case& c) {
  const rfid_core_test::NodeRun r = rfid_core_test::runNode(binary, c.args);
  EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
  EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
}

}  // namespace

TEST(TagMapperParams, RefusedAtStartUp) {
  const Case cases[] = {
      {"__name:=no_model", "parameter /no_model/model_file: is required"},
      {"__name:=delta _model_file:=m.yaml _kld/delta:=0.75",  // 0.75: exact in binary (ROS doubles print 17 digits)
       "parameter /delta/kld/delta: value 0.75 is outside the allowed range [1e-09, 0.5]"},
      {"__name:=source _model_file:=m.yaml _pose_source:=gps", "parameter /source/pose_source: value 'gps' is not one of: tf, amcl"},
      {"__name:=dims _model_file:=m.yaml _dims:=4", "parameter /dims/dims: value '4' is not one of: 3, 2"},
      {"__name:=count _model_file:=m.yaml _particles:=2.5", "parameter /count/particles: must be an integer, got '2.5'"},
      {"__name:=frame _model_file:=m.yaml _map_frame:=''", "parameter /frame/map_frame: must not be empty"},
      {"__name:=shard _model_file:=m.yaml _shard_count:=2 _shard_index:=2",
       "parameter /shard/shard_index: value 2 is outside the allowed range [0, shard_count - 1] = [0, 1]"},
      {"__name:=heights _model_file:=m.yaml _z_min:=2.0 _z_max:=1.0", "parameter /heights/z_max: value 1 is below z_min = 2"},
  };
  for (const Case& c : cases) expectRefused(TAG_MAPPER, c);
}

TEST(TagMapMergerParams, RefusedAtStartUp) {
  const Case cases[] = {
      {"__name:=topic _shards:=2 _shard_topic:=rfid/tag_map",
       "parameter /topic/shard_topic: must contain {i} (the shard index) when shards > 1"},
      {"__name:=ramp _cloud_sd_bad:=0.4",
       "parameter /ramp/cloud_sd_bad: value 0.4 is outside the allowed range [cloud_sd_good + 0.001, 1000] = [0.501, 1000]"},
      {"__name:=shards _shards:=0", "parameter /shards/shards: value 0 is outside the allowed range [1, 1000]"},
  };
  for (const Case& c : cases) expectRefused(TAG_MAP_MERGER, c);
}

TEST(TagMapperParams, PrintsTheTable) {
  const rfid_core_test::NodeRun r = rfid_core_test::runNode(TAG_MAPPER, "--print-parameters");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("name: kld/delta"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("range: \"[1e-09, 0.5]\""), std::string::npos) << r.output;
  const rfid_core_test::NodeRun m = rfid_core_test::runNode(TAG_MAP_MERGER, "--print-parameters");
  EXPECT_EQ(m.exit_code, 0) << m.output;
  EXPECT_NE(m.output.find("name: cloud_sd_bad"), std::string::npos) << m.output;
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_tag_mapper_params");
  return RUN_ALL_TESTS();
}
