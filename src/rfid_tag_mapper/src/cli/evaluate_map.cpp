// Errors of a tag map against the world's true tag positions: 2D (x/y), 3D and height, as mean +- std and
// median over the tags of the map that are in the world; and how well the map's covariances describe them:
// the share of tags whose true position lies inside the 68 % / 95 % ellipse (2D) and ellipsoid (3D, only
// when some tag has a height variance, i.e. not for a 2D map) and the mean normalised (Mahalanobis) error.
//   evaluate_map --map map.yaml --world world.yaml [--json]
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include <rfid_core/CommandLine.h>
#include <rfid_sensor_model/ErrorStatistics.h>
#include <rfid_sensor_model/TagWorld.h>

#include "rfid_tag_mapper/MapCalibration.h"
#include "rfid_tag_mapper/TagMapFile.h"

int main(int argc, char** argv) {
  rfid_core::CommandLine cl("evaluate_map", "errors of a tag map against the world's tag positions");
  cl.option("map", "tag map YAML (map_tags, the node)", "", true);
  cl.option("world", "world YAML with the true tag positions", "", true);
  cl.flag("json", "print JSON instead of a table");
  std::string map_path, world_path;
  bool json = false;
  try {
    if (!cl.parse(argc, argv)) {
      std::cout << cl.help();
      return 0;
    }
    map_path = cl.get("map");
    world_path = cl.get("world");
    json = cl.given("json");
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n" << cl.help();
    return 2;
  }
  try {
    const auto tags = rfid_tag_mapper::loadTagMap(map_path);
    const auto world = rfid_sensor_model::TagWorld::read(world_path);
    rfid_sensor_model::ErrorStatistics e2, e3, eh;
    rfid_tag_mapper::MapCalibration c2(2), c3(3);
    bool has_height_variance = false;  // a 3D map: some tag has a height variance (a 2D map has none)
    int unknown = 0;
    for (const auto& t : tags) {
      const auto* truth = world.find(t.epc);
      if (truth == nullptr) {
        ++unknown;
        continue;
      }
      const Eigen::Vector3d d = t.position - truth->position;
      e2.add(d.head<2>().norm());
      e3.add(d.norm());
      eh.add(std::abs(d.z()));
      c2.add(d, t.covariance);
      c3.add(d, t.covariance);
      if (t.covariance(2, 2) > 0.0) has_height_variance = true;
    }
    const bool report_3d = has_height_variance && c3.count() > 0;
    const int missing = static_cast<int>(world.tags().size()) - static_cast<int>(e2.count());
    const auto num = [](double v) { return std::isfinite(v) ? std::to_string(v) : std::string("null"); };
    if (json) {
      std::cout << "{\"tags\": " << e2.count() << ", \"not_in_world\": " << unknown
                << ", \"world_tags_not_mapped\": " << missing;
      for (const auto& [name, s] : {std::make_pair("2d", &e2), std::make_pair("3d", &e3), std::make_pair("height", &eh)}) {
        std::cout << ", \"" << name << "\": {\"mean\": " << num(s->mean()) << ", \"std\": " << num(s->stddev())
                  << ", \"median\": " << num(s->median()) << ", \"max\": " << num(s->max()) << "}";
      }
      const auto cal = [&](const rfid_tag_mapper::MapCalibration& c) {
        return "{\"coverage68\": " + num(c.coverage68()) + ", \"coverage95\": " + num(c.coverage95()) +
               ", \"mean_normalised_error\": " + num(c.meanNormalisedError()) +
               ", \"median_normalised_error\": " + num(c.medianNormalisedError()) +
               ", \"calibrated_mean_normalised_error\": " + num(c.calibratedMeanNormalisedError()) + "}";
      };
      std::cout << ", \"calibration_2d\": " << cal(c2)
                << ", \"calibration_3d\": " << (report_3d ? cal(c3) : std::string("null")) << "}\n";
    } else {
      std::printf("%zu tags evaluated (%d not in the world, %d world tags not mapped)\n", e2.count(), unknown, missing);
      std::printf("| error  | mean ± std (m)  | median (m) | max (m) | inside 68 %% | inside 95 %% | mean normalised error (calibrated) |\n"
                  "|---|---|---|---|---|---|---|\n");
      for (const auto& [name, s] : {std::make_pair("2D", &e2), std::make_pair("3D", &e3), std::make_pair("height", &eh)}) {
        std::printf("| %-6s | %.3f ± %.3f   | %.3f      | %.3f   |", name, s->mean(), s->stddev(), s->median(), s->max());
        const rfid_tag_mapper::MapCalibration* c = s == &e2 ? &c2 : (s == &e3 && report_3d ? &c3 : nullptr);
        if (c != nullptr) {
          std::printf(" %.1f %% | %.1f %% | %.2f (%.2f) |\n", 100.0 * c->coverage68(), 100.0 * c->coverage95(),
                      c->meanNormalisedError(), c->calibratedMeanNormalisedError());
        } else {
          std::printf(" | | |\n");
        }
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "evaluate_map: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
