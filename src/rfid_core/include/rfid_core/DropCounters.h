// What a node or filter refused to use, counted per kind ("unknown_antenna", "nan_rss", ...), so that
// bad input is visible on /diagnostics and in the exit summary instead of vanishing. ROS-free; the node
// glue (ros/NodeDiagnostics.h) publishes it.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace rfid_core {

class DropCounters {
 public:
  // Declares a kind up front so that it is reported (as 0) before anything was dropped.
  void declare(const std::string& kind);
  // Counts n drops of `kind`; returns true when these are the first of their kind, so the caller can log
  // the first occurrence in full and later ones only at a rate limit.
  bool add(const std::string& kind, std::uint64_t n = 1);
  std::uint64_t count(const std::string& kind) const;
  std::uint64_t total() const;
  // Kinds in the order they were declared or first seen, with their counts.
  const std::vector<std::pair<std::string, std::uint64_t>>& entries() const { return entries_; }
  // "kind1 n1, kind2 n2, ..." (all kinds, zeros included).
  std::string summary() const;
  void clear();

 private:
  std::vector<std::pair<std::string, std::uint64_t>> entries_;
};

}  // namespace rfid_core
