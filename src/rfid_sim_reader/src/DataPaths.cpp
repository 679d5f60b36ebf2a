#include "rfid_sim_reader/DataPaths.h"

#include "rfid_core/ConfigError.h"
#include "rfid_sim_reader_paths.h"

#include <cstdlib>
#include <fstream>

namespace rfid_sim_reader {

namespace {
bool exists(const std::string& p) { return static_cast<bool>(std::ifstream(p)); }

std::string resolve(const std::string& arg, const std::string& folder) {
  if (exists(arg)) return arg;
  const std::string candidate = packageDataDirectory() + "/" + folder + "/" + arg + ".yaml";
  if (exists(candidate)) return candidate;
  throw rfid_core::ConfigError("'" + arg + "' is neither a file nor a shipped " + folder.substr(0, folder.size() - 1) +
                    " (looked for " + candidate + ")");
}
}  // namespace

std::string packageDataDirectory() {
  if (const char* env = std::getenv("RFID_SIM_READER_DATA")) return env;
  return RFID_SIM_READER_SOURCE_DIR;
}

std::string resolveWorld(const std::string& a) { return resolve(a, "worlds"); }
std::string resolveScenario(const std::string& a) { return resolve(a, "scenarios"); }

}  // namespace rfid_sim_reader
