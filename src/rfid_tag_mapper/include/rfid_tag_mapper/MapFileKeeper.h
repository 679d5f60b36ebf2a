// The node's map file (map_file): torn temporary files of a crashed save are cleaned up at start, the map
// is resumed from it, and every save to it is counted for /diagnostics (autosaves, failures, last error).
// Saves go through saveTagMap (temporary file, fsync, rename), so a kill never leaves half a map. ROS-free;
// the node calls it from its timers and services under its own save lock, times are wall seconds.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "rfid_tag_mapper/TagMapper.h"

namespace rfid_tag_mapper {

class MapFileKeeper {
 public:
  struct SaveStats {
    long long saves = 0, failures = 0;
    double last_save_wall = 0.0;  // of the last successful save
    std::size_t last_save_tags = 0;
    std::string last_error;       // of the last save, "" if it succeeded
  };

  explicit MapFileKeeper(std::string map_file) : map_file_(std::move(map_file)) {}
  const std::string& mapFile() const { return map_file_; }

  // writeFileAtomically writes <map_file>.tmp.<pid>; one left behind was being written when its process
  // died, so it is never loaded. Those of dead processes are removed, anything else with that prefix is
  // only named. Returns one log line per file found.
  std::vector<std::string> removeTornTemporaryFiles() const;

  // Loads map_file into `mapper` if it exists. An unreadable file is moved aside to
  // <map_file>.unreadable.<wall_now> (autosave would overwrite it with the new, empty map) and the map starts
  // empty. Returns false on that error; resumeStatus() says what happened either way.
  bool resume(TagMapper& mapper, double wall_now);
  const std::string& resumeStatus() const { return resume_status_; }

  // Writes `tags` to `path` (map_file when empty); only saves to map_file are counted. false + message on
  // failure.
  bool save(const std::string& path, const std::vector<TagEstimate>& tags, const std::string& frame, double wall_now,
            std::string& message);
  const SaveStats& stats() const { return stats_; }

 private:
  std::string map_file_;
  std::string resume_status_;
  SaveStats stats_;
};

}  // namespace rfid_tag_mapper
