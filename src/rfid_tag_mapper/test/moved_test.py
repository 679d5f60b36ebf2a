#!/usr/bin/python3
"""rostest: a tag that is moved is flagged `moved` in /rfid/tag_map and on /diagnostics and re-mapped.

The test drives the robot itself (tf map -> base_link along x at 1 m/s, wall time; the test antennas
face +y). Pass 1 (x 0 -> 6 m): tags A and B stand at x = 3 m, 1 m to the left of the path, and are read
while the robot is within 1 m of them. Pass 2 (x 6 -> 16 m): B has been carried to x = 13 m and is read
there; A is not read again. B must come out moved, near x = 13, A not moved; the diagnostics must name B.
"""
import math
import os
import sys
import threading
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import TransformStamped
from rfid_msgs.msg import Inventory, TagMap, TagRead
from tf2_msgs.msg import TFMessage

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import node_probe  # noqa: E402

A = "E20000172211014418900001"
B = "E20000172211014418900002"
ANTENNAS = (("rfid_antenna_top", 1.5), ("rfid_antenna_bottom", 0.5))


class MovedTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.status, self.level, self.map = None, None, None
        rospy.Subscriber("diagnostics", DiagnosticArray, self.on_diag, queue_size=10)
        rospy.Subscriber("rfid/tag_map", TagMap, self.on_map, queue_size=10)
        self.inv_pub = rospy.Publisher("rfid/inventory", Inventory, queue_size=100)
        self.tf_pub = rospy.Publisher("tf", TFMessage, queue_size=100)
        self.static_pub = rospy.Publisher("tf_static", TFMessage, queue_size=1, latch=True)
        static = TFMessage()
        for name, z in ANTENNAS:
            t = TransformStamped()
            t.header.frame_id = "base_link"
            t.child_frame_id = name
            t.transform.translation.z = z
            t.transform.rotation.z = math.sin(math.pi / 4)  # yaw 90 deg: facing +y
            t.transform.rotation.w = math.cos(math.pi / 4)
            static.transforms.append(t)
        self.static_pub.publish(static)

    def on_diag(self, msg):
        status, level = node_probe.mapper_status_level(msg)
        if status is not None:
            with self.lock:
                self.status, self.level = status, level

    def on_map(self, msg):
        with self.lock:
            self.map = {t.epc: t for t in msg.tags}

    def drive(self, x0, x1, tags):
        """Drives from x0 to x1 at 1 m/s, 20 tf messages and 10 rounds per second; `tags`: epc -> x."""
        x, step = x0, 0
        while x < x1 and not rospy.is_shutdown():
            now = rospy.Time.now()
            tf = TransformStamped()
            tf.header.stamp = now
            tf.header.frame_id = "map"
            tf.child_frame_id = "base_link"
            tf.transform.translation.x = x
            tf.transform.rotation.w = 1.0
            self.tf_pub.publish(TFMessage(transforms=[tf]))
            if step % 2 == 0:
                reads = [e for e, xt in tags.items() if abs(x - xt) < 1.0]
                inv = node_probe.inventory(now, reads, 2, antennas=tuple(a for a, _ in ANTENNAS))
                for r in inv.reads:
                    r.rssi = -50.0 - 10.0 * abs(x - tags[r.epc])
                self.inv_pub.publish(inv)
            step += 1
            x += 0.05
            time.sleep(0.05)

    def wait_for(self, what, timeout=20.0):
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            with self.lock:
                if what():
                    return True
            time.sleep(0.1)
        return False

    def test_moved_tag(self):
        time.sleep(1.0)  # connections
        self.drive(0.0, 6.0, {A: 3.0, B: 3.0})
        self.assertTrue(self.wait_for(lambda: self.map is not None and A in self.map and B in self.map))
        time.sleep(1.5)  # the map after pass 1
        with self.lock:
            self.assertFalse(self.map[A].moved)
            self.assertFalse(self.map[B].moved)
            self.assertLess(abs(self.map[B].position.x - 3.0), 1.5, self.map[B].position)
        self.drive(6.0, 16.0, {B: 13.0})
        self.assertTrue(self.wait_for(lambda: self.map[B].moved), "B never flagged moved")
        self.assertTrue(self.wait_for(lambda: self.status is not None and self.status.get("tags_moved") == "1"))
        time.sleep(1.5)
        with self.lock:
            print("A", self.map[A].position, "B", self.map[B].position, "diagnostics", self.status)
            self.assertFalse(self.map[A].moved)
            self.assertLess(abs(self.map[B].position.x - 13.0), 1.5, self.map[B].position)
            self.assertLess(abs(self.map[A].position.x - 3.0), 1.5, self.map[A].position)
            self.assertIn(B, self.status["moved_tags"])
            self.assertNotIn(A, self.status["moved_tags"])
            self.assertGreaterEqual(self.level, DiagnosticStatus.WARN)


if __name__ == "__main__":
    rospy.init_node("moved_test")
    rostest.rosrun("rfid_tag_mapper", "moved_test", MovedTest, sys.argv)
