#include "rfid_sim_reader/Scenario.h"

#include "rfid_core/ConfigError.h"
#include "rfid_core/YamlMap.h"

#include <cmath>

namespace rfid_sim_reader {

namespace {

// Upper bound of the waypoints a generated path may have: a typo (laps: 1e9, spacing: 1e-9) is refused
// instead of exhausting memory.
constexpr int kMaxPathPoints = 1000000;

AntennaMount readMount(rfid_core::YamlMap m) {
  AntennaMount mount;
  mount.frame = m.text("frame");
  if (mount.frame.empty()) m.fail(m.node()["frame"], "frame must not be empty");
  const Eigen::Vector3d xyz = m.vector3("xyz");
  const Eigen::Vector3d rpy = m.vector3("rpy");
  mount.pose.translation() = xyz;
  mount.pose.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                         Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                         Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                            .toRotationMatrix();
  m.finish();
  return mount;
}

void readTable(rfid_core::YamlMap& parent, const std::string& key, rfid_core::ParameterTable table) {
  if (!parent.has(key)) return;
  rfid_core::YamlMap m = parent.map(key);
  table.read(m);
  m.finish();
}

}  // namespace

std::vector<Eigen::Vector2d> squarePath(const Eigen::Vector2d& origin, double side, double angle, bool clockwise,
                                        int laps) {
  // Counter-clockwise corners of the unit square, reversed for clockwise travel.
  std::vector<Eigen::Vector2d> corners = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  if (clockwise) corners = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  const Eigen::Rotation2Dd rot(angle);
  std::vector<Eigen::Vector2d> out;
  for (int lap = 0; lap < laps; ++lap)
    for (std::size_t i = 1; i <= corners.size(); ++i) out.push_back(origin + rot * (side * corners[i % 4]));
  return out;
}

std::vector<Eigen::Vector2d> lawnmowerPath(const Eigen::Vector2d& min, const Eigen::Vector2d& max, double spacing) {
  std::vector<Eigen::Vector2d> out;
  bool forward = true;
  for (double y = min.y(); y <= max.y() + 1e-9; y += spacing) {
    out.emplace_back(forward ? min.x() : max.x(), y);
    out.emplace_back(forward ? max.x() : min.x(), y);
    forward = !forward;
    if (y + spacing == y) break;  // spacing below the resolution of y: the loop would never end
  }
  return out;
}

Scenario loadScenario(const std::string& path) {
  rfid_core::YamlMap root = rfid_core::YamlMap::loadFile(path);
  Scenario s;
  s.file = path;
  s.name = root.text("name");
  root.text("description", "");
  root.text("source", "");
  s.world = root.text("world", "");
  const bool start_time_given = root.has("start_time");
  s.start_time = root.number("start_time", s.start_time);
  // ros::Time holds unsigned 32-bit seconds; the whole run must fit.
  if (!(s.start_time > 0.0 && s.start_time < 4e9))
    root.fail(root.node()["start_time"], "start_time must be in (0, 4e9) s (ROS time 0 is invalid)");
  s.max_duration = root.number("max_duration", s.max_duration);
  if (s.max_duration <= 0.0 || s.max_duration > 1e6) root.fail(root.node()["max_duration"], "max_duration must be in (0, 1e6] s");
  s.min_inventories = root.integer("min_inventories", 0);
  if (s.min_inventories < 0 || s.min_inventories > 10000000)
    root.fail(root.node()["min_inventories"], "min_inventories must be in [0, 1e7]");
  const int environment_seed = root.integer("environment_seed", 0);
  if (environment_seed < 0) root.fail(root.node()["environment_seed"], "environment_seed must be >= 0");
  s.environment_seed = static_cast<std::uint64_t>(environment_seed);

  bool has_start = false;
  {
    rfid_core::YamlMap robot = root.map("robot");
    const std::string drive = robot.text("drive");
    if (drive != "differential" && drive != "mecanum")
      robot.fail(robot.node()["drive"], "drive must be 'differential' or 'mecanum', got '" + drive + "'");
    s.mecanum = drive == "mecanum";
    s.odom_rate = robot.number("odom_rate", s.odom_rate);
    if (s.odom_rate < 1.0 || s.odom_rate > 1000.0) robot.fail(robot.node()["odom_rate"], "odom_rate must be in [1, 1000] Hz");
    has_start = robot.has("start");
    if (has_start) {
      const auto start = robot.numbers("start", 3);
      s.start = {start[0], start[1], start[2]};
    }
    s.follower.holonomic = s.mecanum ? 1.0 : 0.0;
    s.follower.heading = s.start.theta;
    readTable(robot, "follower", s.follower.table());
    if (s.mecanum)
      readTable(robot, "odometry", s.mecanum_noise.table());
    else
      readTable(robot, "odometry", s.diff_noise.table());
    robot.finish();
  }
  {
    rfid_core::YamlMap p = root.map("path");
    int kinds = 0;
    if (p.has("waypoints")) {
      ++kinds;
      const YAML::Node w = p.sequence("waypoints");
      for (std::size_t i = 0; i < w.size(); ++i) {
        const auto xy = p.numbersOf(w[i], 2, "waypoints[" + std::to_string(i) + "]");
        s.waypoints.emplace_back(xy[0], xy[1]);
      }
      if (s.waypoints.empty()) p.fail(w, "waypoints must not be empty");
    }
    if (p.has("square")) {
      ++kinds;
      rfid_core::YamlMap q = p.map("square");
      const auto o = q.numbers("origin", 2);
      const double side = q.number("side");
      if (side <= 0.0) q.fail(q.node()["side"], "side must be > 0");
      const double angle = q.number("angle_deg", 0.0) * M_PI / 180.0;
      const bool cw = q.boolean("clockwise", true);
      const int laps = q.integer("laps", 1);
      if (laps < 1 || laps > kMaxPathPoints / 4) q.fail(q.node()["laps"], "laps must be in [1, " + std::to_string(kMaxPathPoints / 4) + "]");
      q.finish();
      s.waypoints = squarePath({o[0], o[1]}, side, angle, cw, laps);
    }
    if (p.has("lawnmower")) {
      ++kinds;
      rfid_core::YamlMap q = p.map("lawnmower");
      const auto lo = q.numbers("min", 2), hi = q.numbers("max", 2);
      const double spacing = q.number("spacing");
      if (spacing <= 0.0) q.fail(q.node()["spacing"], "spacing must be > 0");
      if (!(hi[0] > lo[0] && hi[1] > lo[1])) q.fail(q.node(), "max must exceed min");
      // Bounds the lanes (and so the loop, which would never end if spacing vanished next to y).
      if (!((hi[1] - lo[1]) / spacing <= kMaxPathPoints / 2 - 1))
        q.fail(q.node()["spacing"], "spacing gives more than " + std::to_string(kMaxPathPoints / 2) + " lanes");
      q.finish();
      s.waypoints = lawnmowerPath({lo[0], lo[1]}, {hi[0], hi[1]}, spacing);
    }
    if (p.has("pose_log")) {
      ++kinds;
      std::string file = p.text("pose_log");
      if (file.empty()) p.fail(p.node()["pose_log"], "pose_log must not be empty");
      // Relative to the scenario file's folder.
      const auto slash = path.find_last_of('/');
      if (file[0] != '/' && slash != std::string::npos) file = path.substr(0, slash + 1) + file;
      s.pose_log_file = file;
      try {
        s.pose_log = PoseLog::load(file);
      } catch (const rfid_core::ConfigError& e) {
        p.fail(p.node()["pose_log"], e.what());
      }
    }
    if (kinds != 1) p.fail(p.node(), "path needs exactly one of 'waypoints', 'square', 'lawnmower', 'pose_log'");
    if (p.has("repeat")) s.follower.repeat = p.boolean("repeat", false) ? 1.0 : 0.0;
    p.finish();
  }
  if (!s.pose_log.empty()) {
    // A recorded route starts where and when it was recorded (start_time may shift it).
    if (has_start) root.fail(root.node()["robot"], "robot.start must be omitted with path.pose_log (the log's first pose is the start)");
    s.start = s.pose_log.poses().front().pose;
    s.follower.heading = s.start.theta;
    if (!start_time_given) s.start_time = s.pose_log.startTime();
    s.pose_log_offset = s.pose_log.startTime() - s.start_time;
  } else if (!has_start) {
    root.fail(root.node()["robot"], "robot.start is required (unless path.pose_log gives the route)");
  }
  if (root.has("amcl")) {
    rfid_core::YamlMap a = root.map("amcl");
    s.amcl_enabled = a.boolean("enabled", true);
    s.amcl.table().read(a);
    a.finish();
  }
  if (root.has("uhf_reader")) {
    s.has_uhf = true;
    rfid_core::YamlMap r = root.map("uhf_reader");
    const std::string preset = r.text("preset");
    try {
      s.uhf = uhfReaderPreset(preset);
    } catch (const rfid_core::ConfigError& e) {
      r.fail(r.node()["preset"], e.what());
    }
    if (r.has("parameters")) {
      rfid_core::YamlMap pm = r.map("parameters");
      s.uhf.table().read(pm);
      if (pm.has("hop_table") && pm.has("channels_hz"))
        pm.fail(pm.node()["channels_hz"], "give either hop_table or channels_hz, not both");
      if (pm.has("hop_table")) {
        const std::string table = pm.text("hop_table");
        try {
          s.uhf.selectHopTable(table);
        } catch (const rfid_core::ConfigError& e) {
          pm.fail(pm.node()["hop_table"], e.what());
        }
      }
      if (pm.has("channels_hz")) {
        s.uhf.channels_hz = pm.numbers("channels_hz", -1);
        s.uhf.hop_table = "custom";
      }
      pm.finish();
    }
    const YAML::Node ants = r.sequence("antennas");
    for (std::size_t i = 0; i < ants.size(); ++i) s.uhf_antennas.push_back(readMount(r.element(ants[i], i, "antennas")));
    if (s.uhf_antennas.empty()) r.fail(ants, "antennas must not be empty");
    if (static_cast<double>(s.uhf_antennas.size()) > s.uhf.ports)
      r.fail(ants, "the " + s.uhf.model + " has " + std::to_string(static_cast<int>(s.uhf.ports)) + " antenna ports, " +
                       std::to_string(s.uhf_antennas.size()) + " antennas given");
    for (std::size_t i = 0; i < s.uhf_antennas.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (s.uhf_antennas[i].frame == s.uhf_antennas[j].frame)
          r.fail(ants[i], "duplicate antenna frame '" + s.uhf_antennas[i].frame + "'");
    r.finish();
    try {
      s.uhf.validate();
    } catch (const rfid_core::ConfigError& e) {
      throw rfid_core::ConfigError(path + ": uhf_reader: " + e.what());
    }
  }
  if (root.has("hf_reader")) {
    s.has_hf = true;
    rfid_core::YamlMap r = root.map("hf_reader");
    const std::string preset = r.text("preset");
    try {
      s.hf = hfReaderPreset(preset);
    } catch (const rfid_core::ConfigError& e) {
      r.fail(r.node()["preset"], e.what());
    }
    readTable(r, "parameters", s.hf.table());
    s.hf_antenna = readMount(r.map("antenna"));
    r.finish();
  }
  if (!s.has_uhf && !s.has_hf) root.fail(root.node(), "a scenario needs a 'uhf_reader' or an 'hf_reader'");
  if (s.min_inventories > 0 && !s.has_uhf) root.fail(root.node()["min_inventories"], "min_inventories needs a uhf_reader");
  root.finish();
  return s;
}

}  // namespace rfid_sim_reader
