#include "rfid_sensor_model/Fingerprint.h"

#include <algorithm>

namespace rfid_sensor_model {

std::uint32_t IdDictionary::intern(const std::string& name) {
  const auto [it, inserted] = ids_.try_emplace(name, static_cast<std::uint32_t>(names_.size()));
  if (inserted) names_.push_back(name);
  return it->second;
}

long IdDictionary::find(const std::string& name) const {
  const auto it = ids_.find(name);
  return it == ids_.end() ? -1 : static_cast<long>(it->second);
}

void Fingerprint::normalize() {
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
}

int equ(const Fingerprint& a, const Fingerprint& b) {
  int shared = 0;
  auto ia = a.keys.begin();
  auto ib = b.keys.begin();
  while (ia != a.keys.end() && ib != b.keys.end()) {
    if (*ia < *ib) {
      ++ia;
    } else if (*ib < *ia) {
      ++ib;
    } else {
      ++shared;
      ++ia;
      ++ib;
    }
  }
  return shared;
}

}  // namespace rfid_sensor_model
