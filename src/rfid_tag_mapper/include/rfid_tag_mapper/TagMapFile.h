// The tag map file (doc/CONTRACTS.md, fixed schema):
//   frame: map
//   tags: [{epc: "<hex>", position: [x, y, z], covariance: [9 numbers, row-major], detections: n}, ...]
// Written to a temporary file in the same folder, fsync'ed and renamed, so that a crash or a reader never
// sees half a map.
#pragma once

#include <string>
#include <vector>

#include "rfid_tag_mapper/TagMapper.h"

namespace rfid_tag_mapper {

std::string tagMapToYaml(const std::vector<TagEstimate>& tags, const std::string& frame = "map");
// Throws std::runtime_error naming the file on failure.
void saveTagMap(const std::string& path, const std::vector<TagEstimate>& tags, const std::string& frame = "map");
// Throws std::runtime_error naming the file and the problem (missing key, wrong size, non-finite value).
std::vector<TagEstimate> loadTagMap(const std::string& path, std::string* frame = nullptr);

}  // namespace rfid_tag_mapper
