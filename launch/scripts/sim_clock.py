#!/usr/bin/python3
"""Publishes /clock running ~speed times faster than the wall clock (with /use_sim_time true), so that a live
simulation runs faster than real time: the simulator steps in ROS time and every estimator uses header stamps.
Parameters: ~speed (> 0, default 1), ~start (s of ROS time at start, default 1000), ~rate (Hz of /clock, 200).
"""
import time

import rospy
from rosgraph_msgs.msg import Clock


def main():
    rospy.init_node("sim_clock")
    speed = float(rospy.get_param("~speed", 1.0))
    start = float(rospy.get_param("~start", 1000.0))
    rate = float(rospy.get_param("~rate", 200.0))
    if not speed > 0.0 or not start > 0.0 or not rate > 0.0:
        rospy.logfatal("sim_clock: ~speed, ~start and ~rate must be > 0")
        raise SystemExit(2)
    pub = rospy.Publisher("/clock", Clock, queue_size=10)
    wall0 = time.time()
    period = 1.0 / rate
    msg = Clock()
    while not rospy.is_shutdown():
        msg.clock = rospy.Time.from_sec(start + speed * (time.time() - wall0))
        pub.publish(msg)
        time.sleep(period)  # wall-clock sleep: rospy.sleep would wait for the clock published here


if __name__ == "__main__":
    try:
        main()
    except rospy.ROSInterruptException:
        pass
