#include "rfid_sim_reader/SimRunConfig.h"

namespace rfid_sim_reader {

rfid_core::ParameterTable SimRunConfig::table() {
  rfid_core::ParameterTable t("simulator");
  addParameters(t);
  return t;
}

void SimRunConfig::addParameters(rfid_core::ParameterTable& t) {
  t.addText("scenario", scenario, false, "REQUIRED: a scenario name (scenarios/<name>.yaml) or file");
  t.addText("world", world, true, "a world name (worlds/<name>.yaml) or file; \"\" = the scenario's world");
  t.add("seed", seed, 2147483647ULL, "seed of every random draw of the run (same seed, same run)");
}

void SimRunConfig::validate() const {
  SimRunConfig copy = *this;
  copy.table().validate();
}

}  // namespace rfid_sim_reader
