// For this package's fuzz targets: FuzzInputFile.h's fuzzLoader accepts any std::runtime_error /
// std::invalid_argument as a refusal; these targets also require the message to start with the file's
// path, as every loader promises ("<file>[:<line>]: <problem>"). A refusal that does not name the file
// (e.g. a yaml-cpp exception escaping unwrapped) aborts, so libFuzzer keeps the input.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace rfid_sensor_model {

template <class Load>
auto requireFileInRefusals(Load load) {
  return [load](const std::string& path) {
    try {
      load(path);
    } catch (const std::exception& e) {
      if (std::string(e.what()).rfind(path + ":", 0) != 0) {
        std::fprintf(stderr, "refusal without the file's name: %s\n", e.what());
        std::abort();
      }
      throw;
    }
  };
}

}  // namespace rfid_sensor_model
