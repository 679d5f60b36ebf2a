// A refused world, scenario or parameter: the message names the file, the line and the problem.
#pragma once

#include <stdexcept>
#include <string>

namespace rfid_core {

class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace rfid_core
