// Reading the simulator nodes' private parameters strictly (library rfid_sim_reader_ros). The simulator may
// not depend on rfid_sensor_model, so this is its own helper: a value of the wrong type or outside its range
// stops the node with ROS_FATAL naming the parameter, the value and what is allowed (NodeParamError, exit
// code 2 in the nodes), instead of ros::NodeHandle::param silently falling back to the default.
#pragma once

#include <ros/ros.h>

#include <sstream>
#include <stdexcept>
#include <string>

namespace rfid_sim_reader {

class NodeParamError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

[[noreturn]] inline void failNodeParam(const ros::NodeHandle& pnh, const std::string& name, const std::string& what) {
  const std::string message = "parameter " + pnh.resolveName(name) + ": " + what;
  ROS_FATAL_STREAM(message);
  throw NodeParamError(message);
}

// The value, or `fallback` if it is not set; a value of another type is an error.
template <class T>
T nodeParam(const ros::NodeHandle& pnh, const std::string& name, const T& fallback) {
  if (!pnh.hasParam(name)) return fallback;
  T value;
  if (!pnh.getParam(name, value)) failNodeParam(pnh, name, "has the wrong type");
  return value;
}

// As above; the value must lie in [min, max].
template <class T>
T nodeParam(const ros::NodeHandle& pnh, const std::string& name, const T& fallback, const T& min, const T& max) {
  const T value = nodeParam<T>(pnh, name, fallback);
  if (!(value >= min && value <= max)) {
    std::ostringstream s;
    s << "value " << value << " is outside the allowed range [" << min << ", " << max << "]";
    failNodeParam(pnh, name, s.str());
  }
  return value;
}

// A string that must be set (required) or, if set, must not be empty.
inline std::string nodeParamName(const ros::NodeHandle& pnh, const std::string& name, bool required,
                                 const std::string& fallback, const std::string& what) {
  if (required && !pnh.hasParam(name)) failNodeParam(pnh, name, "is required (" + what + ")");
  const std::string value = nodeParam<std::string>(pnh, name, fallback);
  if (pnh.hasParam(name) && value.empty()) failNodeParam(pnh, name, "must not be empty (" + what + ")");
  return value;
}

// The main() of every simulator node: runs `run(nh, pnh)`; a parameter error (already reported with
// ROS_FATAL) exits 2, any other error is reported and exits 1.
template <class Run>
int runSimNode(int argc, char** argv, const char* name, Run run) {
  ros::init(argc, argv, name);
  ros::NodeHandle nh, pnh("~");
  try {
    return run(nh, pnh);
  } catch (const NodeParamError&) {
    return 2;
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM(name << ": " << e.what());
    return 1;
  }
}

}  // namespace rfid_sim_reader
