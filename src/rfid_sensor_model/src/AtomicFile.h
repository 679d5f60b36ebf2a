// Internal to the rfid_sensor_model library: every file it writes goes through a temporary file and a
// rename, so that a reader (or a crash) never sees half a model.
#pragma once

#include <string>

namespace rfid_sensor_model {

// Writes `content` to `path.tmp.<pid>` and renames it onto `path`. Throws std::runtime_error naming the
// file on failure.
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace rfid_sensor_model
