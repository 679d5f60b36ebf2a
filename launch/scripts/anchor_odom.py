#!/usr/bin/python3
"""Publishes the static tf map -> odom_origin: where the odometry frame's origin lies in the map, from the
first ground-truth pose and the odometry pose at the same stamp (simulator runs and their bags only).

Estimates that live in the odometry's own frame (the trajectory filter starts at the first odometry pose)
and raw odometry drawn in odom_origin then start on the ground truth in rviz, whoever owns tf map -> odom.
Parameters: ~map_frame (map), ~child_frame (odom_origin), ~max_stamp_difference (s, 0.05).
Topics in: /ground_truth/odom, /odom (remap ground_truth, odometry).
"""
import math

import rospy
import tf2_ros
from geometry_msgs.msg import TransformStamped
from nav_msgs.msg import Odometry


def yaw(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def main():
    rospy.init_node("anchor_odom")
    map_frame = rospy.get_param("~map_frame", "map")
    child_frame = rospy.get_param("~child_frame", "odom_origin")
    max_dt = float(rospy.get_param("~max_stamp_difference", 0.05))
    odometry = []  # (stamp, x, y, yaw) until the anchor is published
    state = {"done": False}
    broadcaster = tf2_ros.StaticTransformBroadcaster()

    def on_odometry(msg):
        if not state["done"] and len(odometry) < 1000:
            p = msg.pose.pose
            odometry.append((msg.header.stamp.to_sec(), p.position.x, p.position.y, yaw(p.orientation)))

    def on_truth(msg):
        if state["done"] or not odometry:
            return
        t = msg.header.stamp.to_sec()
        o = min(odometry, key=lambda e: abs(e[0] - t))
        if abs(o[0] - t) > max_dt:
            return
        p = msg.pose.pose
        tx, ty, tyaw = p.position.x, p.position.y, yaw(p.orientation)
        # map->origin = truth * odom^-1 (2D).
        a = tyaw - o[3]
        c, s = math.cos(a), math.sin(a)
        x = tx - (c * o[1] - s * o[2])
        y = ty - (s * o[1] + c * o[2])
        tr = TransformStamped()
        tr.header.stamp = msg.header.stamp
        tr.header.frame_id = map_frame
        tr.child_frame_id = child_frame
        tr.transform.translation.x = x
        tr.transform.translation.y = y
        tr.transform.rotation.z = math.sin(0.5 * a)
        tr.transform.rotation.w = math.cos(0.5 * a)
        broadcaster.sendTransform(tr)
        state["done"] = True
        rospy.loginfo("anchor_odom: %s -> %s = (%.3f, %.3f, %.3f rad)", map_frame, child_frame, x, y, a)

    rospy.Subscriber("odometry", Odometry, on_odometry, queue_size=200)
    rospy.Subscriber("ground_truth", Odometry, on_truth, queue_size=200)
    rospy.spin()


if __name__ == "__main__":
    main()
