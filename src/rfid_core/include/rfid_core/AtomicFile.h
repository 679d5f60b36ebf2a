// Every file the project writes (models, maps, trajectories) goes through a temporary file, fsync and a
// rename, so that a reader — or a process killed mid-write — never sees half a file: the old file stays
// complete until the new one replaces it.
#pragma once

#include <string>

namespace rfid_core {

// Writes `content` to `path.tmp.<pid>`, fsyncs it, renames it onto `path` and fsyncs the folder. Throws
// std::runtime_error naming the file and the failing step; the temporary file is removed on failure.
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace rfid_core
