// For the libFuzzer targets of every package (fuzz/*.cpp): the loaders read files by path, so a fuzz
// input is written to a per-process file and the loader is run on that file, exactly as a user's file
// would be. A loader may only refuse an input with std::runtime_error or std::invalid_argument whose
// message names the file ("<file>[:<line>]: <problem>", as every loader promises); any other
// exception, a refusal that does not name the file (e.g. a yaml-cpp exception escaping unwrapped), a crash
// or a sanitizer report is a finding: it aborts, and libFuzzer keeps the input.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace rfid_core {

class FuzzInputFile {
 public:
  explicit FuzzInputFile(const char* extension)
      : path_(std::string("/tmp/rfid_fuzz_") + std::to_string(::getpid()) + extension) {}
  ~FuzzInputFile() { std::remove(path_.c_str()); }

  // Writes the input; returns the path to load.
  const std::string& write(const std::uint8_t* data, std::size_t size) {
    std::FILE* f = std::fopen(path_.c_str(), "wb");
    if (!f) throw std::logic_error("fuzz harness: cannot write " + path_);
    if (size > 0 && std::fwrite(data, 1, size, f) != size) throw std::logic_error("fuzz harness: short write");
    std::fclose(f);
    return path_;
  }

 private:
  std::string path_;
};

// Aborts unless a refusal's message names the file.
inline void requireFileInMessage(const std::string& path, const char* what) {
  if (std::string(what).find(path) == std::string::npos) {
    std::fprintf(stderr, "refusal without the file's name: %s\n", what);
    std::abort();
  }
}

// Runs `load(path)` on the input; the refusals a loader is allowed are swallowed, everything else escapes.
template <class Load>
void fuzzLoader(const char* extension, const std::uint8_t* data, std::size_t size, Load&& load) {
  static FuzzInputFile file(extension);
  const std::string& path = file.write(data, size);
  try {
    load(path);
  } catch (const std::runtime_error& e) {
    requireFileInMessage(path, e.what());
  } catch (const std::invalid_argument& e) {
    requireFileInMessage(path, e.what());
  }
}

}  // namespace rfid_core
