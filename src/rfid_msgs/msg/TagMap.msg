# A map of tag positions. header.frame_id is the map frame ("map"); header.stamp the time of the
# newest measurement integrated.
std_msgs/Header header
TagEstimate[] tags
