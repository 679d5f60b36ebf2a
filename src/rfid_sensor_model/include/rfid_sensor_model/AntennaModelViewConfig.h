// The antenna_model_view node's parameter table (scripts/param_tables.py renders the README and
// config/antenna_model_view.yaml from it).
#pragma once

#include <string>

#include "rfid_core/ParameterTable.h"

namespace rfid_sensor_model {

struct AntennaModelViewConfig {
  std::string model;                        // antenna model file; required
  std::string frame_id = "rfid_antenna_top";
  double min_probability = 0.05;
  std::string topic = "antenna_model";

  rfid_core::ParameterTable table() {
    rfid_core::ParameterTable t("antenna_model_view");
    t.addText("model", model, true, "antenna model file (learn_antenna_model); required");
    t.addText("frame_id", frame_id, false, "the antenna frame the cloud is drawn in");
    t.add("min_probability", min_probability, 0.0, 1.0, "cells with a lower detection probability are left out");
    t.addText("topic", topic, false, "sensor_msgs/PointCloud2 topic (latched)");
    return t;
  }
};

}  // namespace rfid_sensor_model
