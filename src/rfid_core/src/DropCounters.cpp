#include "rfid_core/DropCounters.h"

namespace rfid_core {

void DropCounters::declare(const std::string& kind) {
  for (const auto& e : entries_) {
    if (e.first == kind) return;
  }
  entries_.emplace_back(kind, 0);
}

bool DropCounters::add(const std::string& kind, std::uint64_t n) {
  // A handful of kinds per node: a linear scan beats a map and keeps the report order stable.
  for (auto& e : entries_) {
    if (e.first == kind) {
      const bool first = e.second == 0 && n > 0;
      e.second += n;
      return first;
    }
  }
  entries_.emplace_back(kind, n);
  return n > 0;
}

std::uint64_t DropCounters::count(const std::string& kind) const {
  for (const auto& e : entries_) {
    if (e.first == kind) return e.second;
  }
  return 0;
}

std::uint64_t DropCounters::total() const {
  std::uint64_t sum = 0;
  for (const auto& e : entries_) sum += e.second;
  return sum;
}

std::string DropCounters::summary() const {
  std::string s;
  for (const auto& e : entries_) {
    if (!s.empty()) s += ", ";
    s += e.first + " " + std::to_string(e.second);
  }
  return s.empty() ? "nothing dropped" : s;
}

void DropCounters::clear() {
  for (auto& e : entries_) e.second = 0;
}

}  // namespace rfid_core
