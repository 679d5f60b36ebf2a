// Reading a node's private parameters through its ParameterTable (library rfid_core_ros): the node, its
// offline twin (--config, flags) and the config file all go through the table's one parser per type and
// its one range per parameter. A bad value stops the node with ROS_FATAL naming the parameter, the value
// and what is allowed (ParamError, exit code 2 in runNode).
#pragma once

#include <ros/ros.h>
#include <xmlrpcpp/XmlRpcValue.h>
#include <yaml-cpp/yaml.h>

#include <cstring>
#include <iostream>
#include <set>
#include <cstdlib>
#include <sstream>
#include <string>

#include "rfid_core/ParameterTable.h"
#include "rfid_core/ros/ParamCheck.h"

namespace rfid_core {

// An XmlRpc value as the YAML node it was loaded from (rosparam and roslaunch load YAML into XmlRpc), so
// that one parser reads both. Doubles keep all 17 digits.
inline YAML::Node toYaml(XmlRpc::XmlRpcValue& v) {
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return YAML::Node(static_cast<bool>(v) ? "true" : "false");
    case XmlRpc::XmlRpcValue::TypeInt:
      return YAML::Node(std::to_string(static_cast<int>(v)));
    case XmlRpc::XmlRpcValue::TypeDouble: {
      // The shortest of 15 or 17 digits that reads back as the same double: 0.9 stays "0.9" in messages.
      const double d = static_cast<double>(v);
      std::ostringstream s;
      s.precision(15);
      s << d;
      if (std::strtod(s.str().c_str(), nullptr) != d) {
        s.str("");
        s.precision(17);
        s << d;
      }
      return YAML::Node(s.str());
    }
    case XmlRpc::XmlRpcValue::TypeString:
      return YAML::Node(static_cast<std::string>(v));
    case XmlRpc::XmlRpcValue::TypeArray: {
      YAML::Node n(YAML::NodeType::Sequence);
      for (int i = 0; i < v.size(); ++i) n.push_back(toYaml(v[i]));
      return n;
    }
    case XmlRpc::XmlRpcValue::TypeStruct: {
      YAML::Node n(YAML::NodeType::Map);
      for (auto& kv : v) n[kv.first] = toYaml(kv.second);
      return n;
    }
    default:
      return YAML::Node();  // a value YAML cannot hold (base64, date): refused by every parser as wrong type
  }
}

// Reads every parameter of `table` that is set in `pnh`'s namespace, then validates the whole table.
inline void readParameters(const ros::NodeHandle& pnh, const ParameterTable& table) {
  for (const ParameterEntry& e : table.entries()) {
    if (!pnh.hasParam(e.name)) continue;
    XmlRpc::XmlRpcValue value;
    pnh.getParam(e.name, value);
    e.set(toYaml(value), [&pnh, &e](const std::string& problem) {
      failParam(pnh, e.name, problem + (e.doc.empty() ? "" : " (" + e.doc + ")"));
    });
  }
  try {
    table.validate();
  } catch (const ParameterError& ex) {
    failParam(pnh, ex.name(), ex.problem());
  }
}

// readParameters(pnh, config.table()), then config.validate() (the checks across parameters): a refusal
// stops the node naming the parameter.
template <class Config>
void readConfig(const ros::NodeHandle& pnh, Config& config) {
  readParameters(pnh, config.table());
  try {
    config.validate();
  } catch (const ParameterError& ex) {
    failParam(pnh, ex.name(), ex.problem());
  } catch (const std::invalid_argument& ex) {
    failParam(pnh, "", ex.what());
  }
}

// `<node> --print-parameters` prints the node's table as YAML (what scripts/param_tables.py renders into
// the README) and returns true; the caller exits without starting ROS.
inline bool printParametersIfAsked(int argc, char** argv, const ParameterTable& table) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--print-parameters") == 0) {
      YAML::Emitter out;
      table.print(out);
      std::cout << out.c_str() << std::endl;
      return true;
    }
  }
  return false;
}

}  // namespace rfid_core
