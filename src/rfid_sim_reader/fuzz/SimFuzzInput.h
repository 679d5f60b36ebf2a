// For the simulator's libFuzzer targets (rfid_sim_reader may not depend on rfid_sensor_model, so this is
// its own harness). The loaders read files by path: each input is written to a per-process file and
// loaded from there, as a user's file would be. The only allowed refusal is ConfigError, and its message
// must start with the file's path (file, then line and problem); any other exception, a message that
// does not name the file, a crash or a sanitizer report is a finding (abort).
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "rfid_sim_reader/ConfigError.h"

namespace rfid_sim_reader {

template <class Load>
void fuzzSimLoader(const std::uint8_t* data, std::size_t size, Load&& load) {
  static const std::string path = "/tmp/rfid_sim_fuzz_" + std::to_string(::getpid()) + ".yaml";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  try {
    load(path);
  } catch (const ConfigError& e) {
    if (std::string(e.what()).rfind(path + ":", 0) != 0) {
      std::fprintf(stderr, "refusal without the file's name: %s\n", e.what());
      std::abort();
    }
  }
}

}  // namespace rfid_sim_reader
