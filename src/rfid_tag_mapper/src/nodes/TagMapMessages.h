// Tag estimates to and from rfid_msgs, and their rviz markers: shared by the mapper and the merger node.
#pragma once

#include <ros/time.h>
#include <rfid_msgs/TagEstimate.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include "rfid_tag_mapper/TagMapper.h"

namespace rfid_tag_mapper {

rfid_msgs::TagEstimate toMsg(const TagEstimate& t);
TagEstimate fromMsg(const rfid_msgs::TagEstimate& m);  // moved -> moves 1 (the message keeps no count)

// DELETEALL, then per tag a sphere (green = converged, orange = not), its covariance ellipsoid (± sigma
// standard deviations along the eigenvectors) and its EPC's last 8 digits.
visualization_msgs::MarkerArray tagMarkers(const std::vector<TagEstimate>& tags, const std::string& frame,
                                           const ros::Time& stamp, double sigma);

}  // namespace rfid_tag_mapper
