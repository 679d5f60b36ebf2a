// Reading a node's private parameters with a default and a range check (library rfid_core_ros), for the
// nodes of every package, the simulator's included.
// A bad value stops the node with a message naming the parameter, its value and what is allowed
// (ROS_FATAL, then ParamError), instead of running with a silently clamped or defaulted value.
#pragma once

#include <ros/ros.h>

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace rfid_core {

class ParamError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

[[noreturn]] inline void failParam(const ros::NodeHandle& nh, const std::string& name, const std::string& what) {
  const std::string message = "parameter " + nh.resolveName(name) + ": " + what;
  ROS_FATAL_STREAM(message);
  throw ParamError(message);
}

// The parameter's value or `default_value` if it is not set; a value of the wrong type is an error
// (ros::NodeHandle::param would silently use the default).
template <class T>
T readParam(const ros::NodeHandle& nh, const std::string& name, const T& default_value) {
  if (!nh.hasParam(name)) return default_value;
  T value;
  if (!nh.getParam(name, value)) failParam(nh, name, "has the wrong type");
  return value;
}

// As above, and the value (also the default) must lie in [min, max].
template <class T>
T readParam(const ros::NodeHandle& nh, const std::string& name, const T& default_value, const T& min,
            const T& max) {
  const T value = readParam<T>(nh, name, default_value);
  if (!(value >= min && value <= max)) {  // written so that NaN fails
    std::ostringstream s;
    s << "value " << value << " is outside the allowed range [" << min << ", " << max << "]";
    failParam(nh, name, s.str());
  }
  return value;
}

// A string parameter that must be one of `allowed`.
inline std::string readParamChoice(const ros::NodeHandle& nh, const std::string& name,
                                   const std::string& default_value, const std::vector<std::string>& allowed) {
  const std::string value = readParam<std::string>(nh, name, default_value);
  for (const auto& a : allowed) {
    if (value == a) return value;
  }
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  failParam(nh, name, "value '" + value + "' is not one of: " + list);
}

// A string that must be set (required) or, if set, must not be empty.
inline std::string readParamName(const ros::NodeHandle& nh, const std::string& name, bool required,
                                 const std::string& default_value, const std::string& what) {
  if (required && !nh.hasParam(name)) failParam(nh, name, "is required (" + what + ")");
  const std::string value = readParam<std::string>(nh, name, default_value);
  if (nh.hasParam(name) && value.empty()) failParam(nh, name, "must not be empty (" + what + ")");
  return value;
}

// The main() of a node: runs `run(nh, pnh)`; a parameter error (already reported with ROS_FATAL) exits 2,
// any other error is reported and exits 1.
template <class Run>
int runNode(int argc, char** argv, const char* name, Run run) {
  ros::init(argc, argv, name);
  ros::NodeHandle nh, pnh("~");
  try {
    return run(nh, pnh);
  } catch (const ParamError&) {
    return 2;
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM(name << ": " << e.what());
    return 1;
  }
}

}  // namespace rfid_core
