#include "rfid_sim_reader/ParameterTable.h"

#include "rfid_sim_reader/ConfigError.h"
#include "rfid_sim_reader/YamlMap.h"

#include <cmath>
#include <sstream>

namespace rfid_sim_reader {

void ParameterTable::add(const std::string& name, double& value, double min, double max, const std::string& doc) {
  entries_.push_back({name, &value, min, max, doc});
}

ParameterEntry* ParameterTable::find(const std::string& name) {
  for (auto& e : entries_)
    if (e.name == name) return &e;
  return nullptr;
}

void ParameterTable::read(YamlMap& map) const {
  for (const auto& e : entries_) {
    if (!map.has(e.name)) continue;
    const double v = map.number(e.name);
    if (!(v >= e.min && v <= e.max)) {
      std::ostringstream msg;
      msg << owner_ << " parameter '" << e.name << "' = " << v << " is outside the allowed range [" << e.min << ", "
          << e.max << "] (" << e.doc << ")";
      map.fail(map.node()[e.name], msg.str());
    }
    *e.value = v;
  }
}

void ParameterTable::validate() const {
  for (const auto& e : entries_) {
    const double v = *e.value;
    if (!std::isfinite(v) || v < e.min || v > e.max) {
      std::ostringstream msg;
      msg << owner_ << " parameter '" << e.name << "' = " << v << " is outside the allowed range [" << e.min << ", "
          << e.max << "] (" << e.doc << ")";
      throw ConfigError(msg.str());
    }
  }
}

}  // namespace rfid_sim_reader
