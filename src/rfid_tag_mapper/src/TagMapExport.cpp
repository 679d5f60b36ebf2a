#include "rfid_tag_mapper/TagMapExport.h"

#include <rfid_core/AtomicFile.h>
#include <rfid_sensor_model/TagWorld.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>

namespace rfid_tag_mapper {

double horizontalSd(const Eigen::Matrix3d& covariance) {
  const Eigen::Matrix2d xy = covariance.topLeftCorner<2, 2>();
  // Largest eigenvalue of a symmetric 2x2 matrix in closed form.
  const double mean = 0.5 * (xy(0, 0) + xy(1, 1));
  const double half_diff = 0.5 * (xy(0, 0) - xy(1, 1));
  const double largest = mean + std::sqrt(half_diff * half_diff + xy(0, 1) * xy(1, 0));
  return std::sqrt(std::max(0.0, largest));
}

std::string tagMapToCsv(const std::vector<TagEstimate>& tags) {
  std::string out = "epc,x,y,z,sd_xy,sd_z,detections,first_seen,last_seen\n";
  char line[320];
  char first[32], last[32];
  for (const auto& t : tags) {
    first[0] = last[0] = '\0';
    if (t.first_seen >= 0.0) std::snprintf(first, sizeof first, "%.3f", t.first_seen);
    if (t.last_seen >= 0.0) std::snprintf(last, sizeof last, "%.3f", t.last_seen);
    std::snprintf(line, sizeof line, "%s,%.4f,%.4f,%.4f,%.4f,%.4f,%lld,%s,%s\n", t.epc.c_str(), t.position.x(),
                  t.position.y(), t.position.z(), horizontalSd(t.covariance),
                  std::sqrt(std::max(0.0, t.covariance(2, 2))), t.detections, first, last);
    out += line;
  }
  return out;
}

void saveTagMapCsv(const std::string& path, const std::vector<TagEstimate>& tags) {
  rfid_core::writeFileAtomically(path, tagMapToCsv(tags));
}

const TagEstimate* findTag(const std::vector<TagEstimate>& tags, const std::string& epc) {
  std::string wanted;
  if (!rfid_sensor_model::normalizeEpc(epc, wanted)) return nullptr;
  for (const auto& t : tags) {
    if (t.epc == wanted) return &t;
  }
  return nullptr;
}

std::vector<TagEstimate> tagsInBox(const std::vector<TagEstimate>& tags, const Eigen::Vector3d& lo,
                                   const Eigen::Vector3d& hi) {
  std::vector<TagEstimate> out;
  for (const auto& t : tags) {
    if ((t.position.array() >= lo.array()).all() && (t.position.array() <= hi.array()).all()) out.push_back(t);
  }
  return out;
}

}  // namespace rfid_tag_mapper
