// Tag map files for users: merge shard maps, export CSV, look up a tag or a box, print a site summary.
//   tag_map_tool --map a.yaml[,b.yaml,...] [--out merged.yaml] [--csv map.csv] [--epc E | --box x0,y0,z0,x1,y1,z1]
//                [--zones zones.yaml] [--now t --stale T]
// Several --map files are the maps of shards (each with its own share of the tags): their union is the map.
#include <cmath>
#include <iostream>
#include <string>

#include <rfid_core/CommandLine.h>

#include "rfid_tag_mapper/SiteZones.h"
#include "rfid_tag_mapper/TagMapExport.h"
#include "rfid_tag_mapper/TagMapFile.h"
#include "rfid_tag_mapper/TagMapMerger.h"

using namespace rfid_tag_mapper;

int main(int argc, char** argv) {
  rfid_core::CommandLine cl("tag_map_tool", "merges, exports and queries tag map files");
  cl.option("map", "comma-separated tag map YAMLs (several: shard maps, merged)", "", true);
  cl.option("out", "write the merged map YAML here", "");
  cl.option("csv", "write the map as CSV: epc,x,y,z,sd_xy,sd_z,detections,first_seen,last_seen ('-': stdout)", "");
  cl.option("epc", "print the tag with this EPC as CSV (exit status 3 when absent)", "");
  cl.option("box", "print the tags inside x0,y0,z0,x1,y1,z1 (m, inclusive) as CSV", "");
  cl.option("zones", "zones YAML for the summary's tags per zone", "");
  cl.option("now", "time (s) for 'not seen for --stale s'; default: the newest last_seen in the maps", "");
  cl.option("stale", "s: the summary counts tags not detected for longer than this", "600");
  cl.flag("summary", "print the site summary (tags, per zone, not seen recently)");
  try {
    if (!cl.parse(argc, argv)) {
      std::cout << cl.help();
      return 0;
    }
    const auto files = cl.getList("map");
    if (files.empty()) throw rfid_core::CommandLineError("--map needs at least one file");
    TagMapMerger merger(static_cast<int>(files.size()));
    std::string frame = "map";
    double newest = -1.0;
    for (std::size_t i = 0; i < files.size(); ++i) {
      auto tags = loadTagMap(files[i], &frame);
      for (const auto& t : tags) newest = std::max(newest, t.last_seen);
      merger.setShardMap(static_cast<int>(i), std::move(tags), 0.0);
    }
    const auto& map = merger.merged();
    if (merger.duplicateEpcs() > 0) {
      std::cerr << "tag_map_tool: " << merger.duplicateEpcs()
                << " EPCs are in more than one map; kept the report with the later last_seen\n";
    }
    if (!cl.get("out").empty()) saveTagMap(cl.get("out"), map, frame);
    if (cl.get("csv") == "-") {
      std::cout << tagMapToCsv(map);
    } else if (!cl.get("csv").empty()) {
      saveTagMapCsv(cl.get("csv"), map);
    }
    if (!cl.get("epc").empty()) {
      const TagEstimate* t = findTag(map, cl.get("epc"));
      if (t == nullptr) {
        std::cerr << "tag_map_tool: no tag " << cl.get("epc") << " in " << map.size() << " tags\n";
        return 3;
      }
      std::cout << tagMapToCsv({*t});
    }
    if (!cl.get("box").empty()) {
      const auto b = cl.getDoubles("box", 6);
      const auto found = tagsInBox(map, Eigen::Vector3d(b[0], b[1], b[2]), Eigen::Vector3d(b[3], b[4], b[5]));
      std::cout << tagMapToCsv(found);
      std::cerr << "tag_map_tool: " << found.size() << " of " << map.size() << " tags in the box\n";
    }
    if (cl.given("summary")) {
      const SiteZones zones = cl.get("zones").empty() ? SiteZones() : SiteZones::load(cl.get("zones"));
      const double now = cl.get("now").empty() ? newest : cl.getDouble("now", 0.0, 1e12);
      const SiteSummary s = merger.summarize(zones, now, cl.getDouble("stale", 0.0, 1e12));
      std::cout << "tags: " << s.tags << "\nconverged: " << s.converged << "\nmoved: " << s.moved
                << "\nnot_seen_for_" << cl.get("stale") << "_s: " << s.not_seen_recently
                << "\nlast_seen_unknown: " << s.last_seen_unknown << "\n";
      for (const auto& [name, n] : s.per_zone) std::cout << "zone " << name << ": " << n << "\n";
      if (!zones.zones().empty()) std::cout << "outside_zones: " << s.outside_zones << "\n";
    }
  } catch (const rfid_core::CommandLineError& e) {
    std::cerr << e.what() << "\n" << cl.help();
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "tag_map_tool: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
