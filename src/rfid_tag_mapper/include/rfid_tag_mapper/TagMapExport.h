// What users take out of a tag map: a CSV table and look-ups by EPC or by box.
//   CSV: epc,x,y,z,sd_xy,sd_z,detections,first_seen,last_seen (header line first, one tag per line, m and s;
//   sd_xy = sqrt of the larger eigenvalue of the x/y covariance block: the sd along the worst horizontal
//   direction; first_seen / last_seen empty when unknown).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "rfid_tag_mapper/TagMapper.h"

namespace rfid_tag_mapper {

double horizontalSd(const Eigen::Matrix3d& covariance);  // sd_xy above
std::string tagMapToCsv(const std::vector<TagEstimate>& tags);
// Written atomically (temporary file, fsync, rename). Throws std::runtime_error naming the file.
void saveTagMapCsv(const std::string& path, const std::vector<TagEstimate>& tags);

// The tag with this EPC (compared after upper-casing), or nullptr.
const TagEstimate* findTag(const std::vector<TagEstimate>& tags, const std::string& epc);
// Tags whose estimated position lies in [lo, hi] (inclusive, every axis), in the input's order.
std::vector<TagEstimate> tagsInBox(const std::vector<TagEstimate>& tags, const Eigen::Vector3d& lo,
                                   const Eigen::Vector3d& hi);

}  // namespace rfid_tag_mapper
