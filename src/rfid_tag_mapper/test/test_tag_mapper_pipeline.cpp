// The node's intake logic, now in the core (TagMapperPipeline, AmclOdometryPoses, RoundQueue,
// MapFileKeeper): hand-checkable poses, drops and scheduling decisions.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "TestModels.h"
#include "rfid_tag_mapper/AmclOdometryPoses.h"
#include "rfid_tag_mapper/MapFileKeeper.h"
#include "rfid_tag_mapper/TagMapFile.h"
#include "rfid_tag_mapper/TagMapperPipeline.h"

using namespace rfid_tag_mapper;
using rfid_sensor_model::InventoryRound;

namespace {

Eigen::Isometry3d pose(double x, double y, double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, 0.0);
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

double yawOf(const Eigen::Isometry3d& t) { return std::atan2(t.linear()(1, 0), t.linear()(0, 0)); }

InventoryRound inventory(double stamp, std::vector<double> read_stamps = {}) {
  InventoryRound r;
  r.stamp = stamp;
  r.antennas = {"top"};
  for (std::size_t i = 0; i < read_stamps.size(); ++i) {
    rfid_sensor_model::TagReadData d;
    d.epc = "E" + std::to_string(i);
    d.antenna = "top";
    d.rssi = -60.0;
    d.stamp = read_stamps[i];
    r.reads.push_back(d);
  }
  return r;
}

struct Recorder {
  std::map<std::string, std::uint64_t> drops;
  TagMapperPipeline::DropCallback callback() {
    return [this](const std::string& kind, const std::string&, std::uint64_t n) { drops[kind] += n; };
  }
};

TagMapperPipeline makePipeline(TagMapperPipelineParams pp = {}) {
  TagMapperParams mp;
  mp.filter.particles = 100;
  return TagMapperPipeline(mp, pp, test::heightModel());
}

}  // namespace

TEST(AmclOdometryPoses, InterpolatesPositionAndYaw) {
  std::deque<StampedIsometry> buf{{0.0, pose(0, 0, 0)}, {2.0, pose(2, 0, M_PI / 2)}};
  const auto mid = interpolatePose(buf, 1.0);
  ASSERT_TRUE(mid);
  EXPECT_NEAR(mid->translation().x(), 1.0, 1e-12);
  EXPECT_NEAR(yawOf(*mid), M_PI / 4, 1e-12);
  EXPECT_FALSE(interpolatePose(buf, -0.1));
  EXPECT_FALSE(interpolatePose(buf, 2.1));
}

TEST(AmclOdometryPoses, ComposesTheLastAmclUpdateWithOdometrySinceThen) {
  AmclOdometryPoses poses;
  // Odometry drives 1 m/s along its x axis; AMCL at t = 1 says the robot is at (10, 0) facing +y.
  for (int k = 0; k <= 3; ++k) poses.addOdometry(k, pose(k, 0, 0));
  poses.addAmcl(1.0, pose(10, 0, M_PI / 2));
  EXPECT_FALSE(poses.basePose(0.5));  // before the first AMCL update
  const auto at2 = poses.basePose(2.0);  // 1 m further along odometry x = +y in the map
  ASSERT_TRUE(at2);
  EXPECT_NEAR(at2->translation().x(), 10.0, 1e-12);
  EXPECT_NEAR(at2->translation().y(), 1.0, 1e-12);
  EXPECT_NEAR(yawOf(*at2), M_PI / 2, 1e-12);
  const auto at25 = poses.basePose(2.5);  // interpolated odometry
  ASSERT_TRUE(at25);
  EXPECT_NEAR(at25->translation().y(), 1.5, 1e-12);
  EXPECT_FALSE(poses.basePose(3.5));  // odometry does not reach it yet
  EXPECT_TRUE(poses.covers(3.0));
  EXPECT_FALSE(poses.covers(3.01));
  EXPECT_TRUE(poses.odometryJumpsBack(2.0));
  EXPECT_TRUE(poses.amclJumpsBack(0.5));
}

TEST(TagMapperPipeline, AmclPoseTimesTheStaticMount) {
  TagMapperPipelineParams pp;
  pp.pose_source = "amcl";
  TagMapperPipeline p = makePipeline(pp);
  p.addOdometry(0.0, pose(0, 0, 0));
  p.addOdometry(2.0, pose(2, 0, 0));
  EXPECT_FALSE(p.addAmcl(0.0, pose(5, 5, M_PI)));
  // Mount: the antenna 0.5 m ahead of base_link; asked for base_link <- top at the latest time (0).
  const auto mount = [](const std::string& target, const std::string& source, double stamp) -> std::optional<Eigen::Isometry3d> {
    if (target != "base_link" || source != "top" || stamp != 0.0) return std::nullopt;
    return pose(0.5, 0, 0);
  };
  const auto a = p.antennaPose("top", 1.0, mount);  // base at (5 - 1, 5) facing -x, antenna 0.5 m further
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->translation().x(), 3.5, 1e-12);
  EXPECT_NEAR(a->translation().y(), 5.0, 1e-12);
  EXPECT_TRUE(p.addOdometry(1.0, pose(1, 0, 0)));  // back in time: the caller resets
}

TEST(TagMapperPipeline, DropsFutureAndStaleRoundsAndReads) {
  TagMapperPipeline p = makePipeline();  // max_future 5 s, max_age 60 s
  Recorder rec;
  p.onDrop(rec.callback());
  EXPECT_FALSE(p.addRound(inventory(106.0), 100.0));
  EXPECT_FALSE(p.addRound(inventory(39.0), 100.0));
  EXPECT_TRUE(p.addRound(inventory(100.0, {100.0, 106.0, 20.0, 99.0}), 100.0));
  EXPECT_TRUE(p.addRound(inventory(3.0), 0.0));  // no clock yet: nothing is old
  EXPECT_EQ(rec.drops["future_round"], 1u);
  EXPECT_EQ(rec.drops["stale_round"], 1u);
  EXPECT_EQ(rec.drops["future_read"], 1u);
  EXPECT_EQ(rec.drops["stale_read"], 1u);
  ASSERT_EQ(p.queue().rounds(), 2u);
  const auto first = p.take();
  ASSERT_EQ(first->round.reads.size(), 2u);
  EXPECT_EQ(first->round.reads[0].stamp, 100.0);
  EXPECT_EQ(first->round.reads[1].stamp, 99.0);
}

TEST(TagMapperPipeline, FullQueueDropsTheOldestRoundButNoResetMarker) {
  TagMapperPipelineParams pp;
  pp.queue_size = 2;
  TagMapperPipeline p = makePipeline(pp);
  Recorder rec;
  p.onDrop(rec.callback());
  p.addRound(inventory(10.0), 10.0);
  p.observeClock(10.0, 0.0);
  p.observeClock(5.0, 0.0);  // the clock jumps back by 5 s > 1 s: reset marker (seq 2)
  p.addRound(inventory(5.0), 5.0);
  p.addRound(inventory(6.0), 6.0);
  EXPECT_EQ(rec.drops["queue_overflow"], 1u);
  EXPECT_EQ(p.clockJumps(), 1);
  EXPECT_EQ(p.queue().markers(), 1u);
  const auto a = p.take();
  EXPECT_TRUE(a->reset);  // round 10 went, the marker stayed
  EXPECT_EQ(p.take()->round.stamp, 5.0);
  EXPECT_EQ(p.take()->round.stamp, 6.0);
}

TEST(TagMapperPipeline, RoundWaitsForOdometryOrTfWait) {
  TagMapperPipelineParams pp;
  pp.pose_source = "amcl";  // tf_wait 0.5 s, stalled_clock_wait 1 s (wall)
  TagMapperPipeline p = makePipeline(pp);
  p.addRound(inventory(10.0), 10.0);
  const QueuedRound item = *p.queue().front();
  const auto ready = [&](double wall) {
    const bool forced = p.queue().mustProcessNow(item, false);
    return p.readyToProcess(item, forced, wall, false) || p.posesReady(item.round, nullptr);
  };
  p.addOdometry(9.9, pose(0, 0, 0));
  p.observeClock(10.3, 100.0);
  EXPECT_FALSE(ready(100.5));  // odometry at 9.9, clock 0.3 s past the stamp
  EXPECT_TRUE(ready(101.2));   // the clock stood still for 1.2 s of wall time
  p.observeClock(10.4, 101.2);
  EXPECT_FALSE(ready(101.3));
  p.addOdometry(10.0, pose(0, 0, 0));
  EXPECT_TRUE(ready(101.3));   // odometry reached the stamp
  TagMapperPipeline q = makePipeline(pp);
  q.addRound(inventory(10.0), 10.0);
  q.observeClock(10.6, 0.0);
  EXPECT_TRUE(q.readyToProcess(*q.queue().front(), false, 0.0, false));  // 0.6 s > tf_wait
  q.observeClock(2.0, 0.0);  // jump back: the marker behind the round forces it
  EXPECT_TRUE(q.queue().mustProcessNow(*q.queue().front(), false));
}

namespace {
TagMapperPipelineParams amclParams(double latency) {
  TagMapperPipelineParams pp;
  pp.pose_source = "amcl";
  pp.amcl_latency = latency;
  return pp;
}
}  // namespace

TEST(TagMapperPipeline, AmclLatencyWaitsForOdometryPastTheStamp) {
  TagMapperPipeline p = makePipeline(amclParams(0.5));
  const InventoryRound r = inventory(10.0);
  p.addOdometry(10.0, pose(0, 0, 0));
  EXPECT_FALSE(p.posesReady(r, nullptr));  // odometry at the stamp, not 0.5 s past it
  p.addOdometry(10.4, pose(0, 0, 0));
  EXPECT_FALSE(p.posesReady(r, nullptr));
  p.addOdometry(10.5, pose(0, 0, 0));
  EXPECT_TRUE(p.posesReady(r, nullptr));
}

TEST(TagMapperPipeline, AmclUpdateAfterTheRoundEndsTheWait) {
  const TagMapperPipelineParams pp = amclParams(2.0);
  TagMapperPipeline p = makePipeline(pp);
  const InventoryRound r = inventory(10.0);
  p.addAmcl(9.8, pose(0, 0, 0));
  p.addOdometry(10.1, pose(0, 0, 0));
  EXPECT_FALSE(p.posesReady(r, nullptr));  // the newest AMCL update precedes the round: one may still come
  p.addAmcl(10.0, pose(0, 0, 0));
  EXPECT_TRUE(p.posesReady(r, nullptr));  // 1.9 s before the latency bound

  // An AMCL update after the round without odometry at its stamp is not enough: the pose needs both.
  TagMapperPipeline q = makePipeline(pp);
  q.addOdometry(9.9, pose(0, 0, 0));
  q.addAmcl(10.2, pose(0, 0, 0));
  EXPECT_FALSE(q.posesReady(r, nullptr));
  q.addOdometry(10.0, pose(0, 0, 0));
  EXPECT_TRUE(q.posesReady(r, nullptr));
}

TEST(MapFileKeeper, RemovesTornFilesOfDeadProcessesOnly) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(::testing::TempDir()) / "map_file_keeper_torn";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);  // a process id that just died
  const fs::path torn = dir / ("map.yaml.tmp." + std::to_string(child));
  const fs::path other = dir / "map.yaml.tmp.notapid";
  const fs::path alive = dir / ("map.yaml.tmp." + std::to_string(getpid()));
  for (const auto& f : {torn, other, alive}) std::ofstream(f) << "tags: [";
  MapFileKeeper keeper((dir / "map.yaml").string());
  EXPECT_EQ(keeper.removeTornTemporaryFiles().size(), 3u);
  EXPECT_FALSE(fs::exists(torn));
  EXPECT_TRUE(fs::exists(other));
  EXPECT_TRUE(fs::exists(alive));
}

TEST(MapFileKeeper, ResumesCountsSavesAndMovesAnUnreadableFileAside) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(::testing::TempDir()) / "map_file_keeper_resume";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string file = (dir / "map.yaml").string();
  TagEstimate t;
  t.epc = "E1";
  t.position = Eigen::Vector3d(1.0, 2.0, 0.5);
  t.covariance = Eigen::Matrix3d::Identity() * 0.01;
  t.detections = 40;
  MapFileKeeper keeper(file);
  std::string message;
  EXPECT_TRUE(keeper.save("", {t}, "map", 7.0, message)) << message;
  EXPECT_EQ(keeper.stats().saves, 1);
  EXPECT_EQ(keeper.stats().last_save_tags, 1u);
  EXPECT_TRUE(keeper.save((dir / "copy.yaml").string(), {t}, "map", 8.0, message));
  EXPECT_EQ(keeper.stats().saves, 1);  // only saves to map_file count
  TagMapperParams mp;
  TagMapper mapper(mp);
  EXPECT_TRUE(keeper.resume(mapper, 9.0));
  EXPECT_EQ(mapper.tagCount(), 1u);
  EXPECT_EQ(keeper.resumeStatus(), "resumed 1 tags from " + file);
  std::ofstream(file) << "tags: [";  // torn
  MapFileKeeper again(file);
  TagMapper empty(mp);
  EXPECT_FALSE(again.resume(empty, 1234.0));
  EXPECT_EQ(empty.tagCount(), 0u);
  EXPECT_TRUE(fs::exists(file + ".unreadable.1234"));
  EXPECT_FALSE(fs::exists(file));
}
