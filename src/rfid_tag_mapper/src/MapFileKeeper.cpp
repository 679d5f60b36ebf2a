#include "rfid_tag_mapper/MapFileKeeper.h"

#include <signal.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "rfid_tag_mapper/TagMapFile.h"

namespace rfid_tag_mapper {

std::vector<std::string> MapFileKeeper::removeTornTemporaryFiles() const {
  std::vector<std::string> log;
  if (map_file_.empty()) return log;
  namespace fs = std::filesystem;
  const fs::path map_path(map_file_);
  const fs::path folder = map_path.has_parent_path() ? map_path.parent_path() : fs::path(".");
  const std::string prefix = map_path.filename().string() + ".tmp";
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string suffix = name.size() > prefix.size() + 1 ? name.substr(prefix.size() + 1) : "";
    const bool numeric = !suffix.empty() && std::all_of(suffix.begin(), suffix.end(), [](char c) { return c >= '0' && c <= '9'; });
    const bool dead = numeric && suffix.size() < 10 && ::kill(static_cast<pid_t>(std::stol(suffix)), 0) != 0 && errno == ESRCH;
    if (dead && fs::remove(it->path(), ec)) {
      log.push_back("removed " + it->path().string() + ", a temporary map file of a process that died while saving (not loaded)");
    } else {
      log.push_back("ignoring " + it->path().string() + " (not the map file; not loaded)");
    }
  }
  return log;
}

bool MapFileKeeper::resume(TagMapper& mapper, double wall_now) {
  if (map_file_.empty() || !std::ifstream(map_file_).good()) return true;
  try {
    const int n = mapper.load(loadTagMap(map_file_));
    resume_status_ = "resumed " + std::to_string(n) + " tags from " + map_file_;
    return true;
  } catch (const std::exception& e) {
    const std::string aside = map_file_ + ".unreadable." + std::to_string(static_cast<long long>(wall_now));
    const bool moved = std::rename(map_file_.c_str(), aside.c_str()) == 0;
    resume_status_ = std::string("cannot resume: ") + e.what() + (moved ? "; moved it to " + aside : "") + " (started empty)";
    return false;
  }
}

bool MapFileKeeper::save(const std::string& path_in, const std::vector<TagEstimate>& tags, const std::string& frame,
                         double wall_now, std::string& message) {
  const std::string& path = path_in.empty() ? map_file_ : path_in;
  if (path.empty()) {
    message = "no path given and no map_file configured";
    return false;
  }
  const bool own_file = path == map_file_;
  try {
    saveTagMap(path, tags, frame);
    message = "wrote " + std::to_string(tags.size()) + " tags to " + path;
    if (own_file) {
      stats_.last_save_wall = wall_now;
      stats_.last_save_tags = tags.size();
      ++stats_.saves;
      stats_.last_error.clear();
    }
    return true;
  } catch (const std::exception& e) {
    message = e.what();
    if (own_file) {
      ++stats_.failures;
      stats_.last_error = message;
    }
    return false;
  }
}

}  // namespace rfid_tag_mapper
