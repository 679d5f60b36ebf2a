#include "rfid_tag_mapper/TagMapMergerConfig.h"

#include <sstream>

namespace rfid_tag_mapper {

namespace {
const char* const kOwner = "tag_map_merger";
// cloud_sd_bad must lie this far above cloud_sd_good (the colour ramp between them has a width).
constexpr double kMinSdRamp = 1e-3;
}  // namespace

rfid_core::ParameterTable TagMapMergerConfig::table() {
  rfid_core::ParameterTable t(kOwner);
  t.add("shards", shards, 1, 1000, "shard mappers (rfid_tag_mapper with shard_count = shards, shard_index i)");
  t.addText("shard_topic", shard_topic, true, "topic of shard i's map ({i} = the index; required when shards > 1)");
  t.addText("map_frame", map_frame, false, "frame of the merged map (shard maps in another frame are counted: frame_mismatches)");
  t.add("publish_rate", publish_rate, 0.01, 100.0, "Hz (wall); rfid/tag_map, rfid/tag_cloud, rfid/tag_markers");
  t.addText("zones_file", zones_file, true,
            "zones YAML (zones: [{name, min: [x, y, z], max: [x, y, z]}]) for tags per zone; \"\" = none");
  t.add("stale_after", stale_after, 0.0, 1e9, "s; the summary counts tags not detected for longer than this");
  t.addText("marker_frame", marker_frame, true, "markers are drawn for the tags nearest this frame (the robot)");
  t.add("marker_nearest", marker_nearest, 0, 100000, "tags nearest marker_frame that get a sphere, an ellipsoid and a label");
  t.addTexts("marker_epcs", marker_epcs, "EPCs that always get markers (a selection)");
  t.add("marker_sigma", marker_sigma, 0.1, 10.0, "covariance ellipsoids span +- this many standard deviations");
  t.add("cloud_sd_good", cloud_sd_good, 0.0, 100.0, "m; tag cloud colour green at sd_xy <= this");
  t.add("cloud_sd_bad", cloud_sd_bad, kMinSdRamp, 1000.0,
        "m; red at sd_xy >= this (yellow half way); at least cloud_sd_good + 0.001");
  t.add("diagnostics_period", diagnostics_period, 0.05, 60.0, "s (wall); between /diagnostics updates (the site summary)");
  return t;
}

void TagMapMergerConfig::validate() const {
  TagMapMergerConfig copy = *this;
  copy.table().validate();
  if (shards > 1 && shard_topic.find("{i}") == std::string::npos) {
    throw rfid_core::ParameterError(kOwner, "shard_topic", "must contain {i} (the shard index) when shards > 1");
  }
  if (!(cloud_sd_bad >= cloud_sd_good + kMinSdRamp)) {
    std::ostringstream s;
    s << "value " << cloud_sd_bad << " is outside the allowed range [cloud_sd_good + " << kMinSdRamp << ", 1000] = ["
      << cloud_sd_good + kMinSdRamp << ", 1000]";
    throw rfid_core::ParameterError(kOwner, "cloud_sd_bad", s.str());
  }
}

}  // namespace rfid_tag_mapper
