// For gtests of every package: a fresh temporary directory per test binary run (removed by the OS tmp cleaning).
#pragma once

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

namespace rfid_core_test {

inline const std::string& tempDir() {
  static const std::string dir = [] {
    std::string pattern = "/tmp/rfid_test_XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    return pattern;
  }();
  return dir;
}

inline std::string tempPath(const std::string& name) { return tempDir() + "/" + name; }

inline void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

inline std::string readText(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace rfid_core_test
