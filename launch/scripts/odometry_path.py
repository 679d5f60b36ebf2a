#!/usr/bin/python3
"""Turns a nav_msgs/Odometry (or, with ~type pose, geometry_msgs/PoseWithCovarianceStamped) stream into a
nav_msgs/Path for rviz: ground truth, raw odometry, the floor estimators' trails.

Parameters: ~type (odometry | pose), ~frame_id ("" = the messages' frame; e.g. odom_origin draws raw odometry where it started in
the map), ~min_distance (m between kept poses, 0.02), ~max_poses (20000), ~rate (Hz of publishing, 2).
Topics: odometry (in, remap), path (out, remap). A time jump back (a bag restarting) clears the path.
"""
import math

import rospy
from geometry_msgs.msg import PoseStamped
from geometry_msgs.msg import PoseWithCovarianceStamped
from nav_msgs.msg import Odometry, Path


def main():
    rospy.init_node("odometry_path")
    frame_id = rospy.get_param("~frame_id", "")
    min_distance = float(rospy.get_param("~min_distance", 0.02))
    max_poses = int(rospy.get_param("~max_poses", 20000))
    rate = float(rospy.get_param("~rate", 2.0))
    kind = rospy.get_param("~type", "odometry")
    if kind not in ("odometry", "pose"):
        rospy.logfatal("odometry_path: ~type must be odometry or pose, got '%s'", kind)
        raise SystemExit(2)
    if min_distance < 0.0 or max_poses < 2 or rate <= 0.0:
        rospy.logfatal("odometry_path: need ~min_distance >= 0, ~max_poses >= 2, ~rate > 0")
        raise SystemExit(2)
    path = Path()
    pub = rospy.Publisher("path", Path, queue_size=1, latch=True)

    def on_odometry(msg):
        if path.poses and msg.header.stamp < path.poses[-1].header.stamp:
            del path.poses[:]
        p = msg.pose.pose.position
        if path.poses:
            q = path.poses[-1].pose.position
            if math.hypot(p.x - q.x, p.y - q.y) < min_distance:
                return
        ps = PoseStamped()
        ps.header.stamp = msg.header.stamp
        ps.header.frame_id = frame_id or msg.header.frame_id
        ps.pose = msg.pose.pose
        path.header = ps.header
        path.poses.append(ps)
        if len(path.poses) > max_poses:
            del path.poses[: len(path.poses) - max_poses]

    rospy.Subscriber("odometry", Odometry if kind == "odometry" else PoseWithCovarianceStamped, on_odometry,
                     queue_size=200)
    r = rospy.Rate(rate)
    last = None
    while not rospy.is_shutdown():
        if path.poses and path.poses[-1] is not last:
            last = path.poses[-1]
            pub.publish(path)
        try:
            r.sleep()
        except rospy.ROSTimeMovedBackwardsException:
            pass


if __name__ == "__main__":
    try:
        main()
    except rospy.ROSInterruptException:
        pass
