#!/usr/bin/python3
"""rostest: the tag mapper under sim time that starts at 0 and jumps back (rosbag play --loop).

/use_sim_time is true and this test is the only /clock publisher. (1) Before any /clock the node runs:
diagnostics arrive with clock_valid false and a WARN summary, the map is published, and rounds sent then
are processed (their poses come from static tf; the stalled clock does not hold them forever).
(2) With the clock at 1000 s and running, rounds are processed; a round stamped 100 s ahead of the clock
and one 100 s behind are dropped and counted (future_round, stale_round). (3) The clock and the stamps jump
back to 500 s: the node warns on /rosout, counts both jumps, resets its pose buffers and keeps processing
and publishing; every round sent is processed or counted. (4) The clock stops (end of a bag) while a round
still waits for a pose that never comes: save_map includes it.
"""
import os
import sys
import tempfile
import threading
import time
import unittest

import rospy
import rostest
import yaml
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from rfid_msgs.msg import Inventory, TagMap
from rfid_msgs.srv import SaveMap
from rosgraph_msgs.msg import Clock, Log
from tf2_msgs.msg import TFMessage

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import node_probe  # noqa: E402

EPCS = ["E2000017221101441890%04X" % i for i in range(5)]


class TimeTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.status, self.level, self.maps, self.warnings = None, None, 0, []
        rospy.Subscriber("diagnostics", DiagnosticArray, self.on_diag, queue_size=10)
        rospy.Subscriber("rfid/tag_map", TagMap, self.on_map, queue_size=10)
        rospy.Subscriber("rosout", Log, self.on_log, queue_size=100)
        self.clock_pub = rospy.Publisher("clock", Clock, queue_size=10)
        self.inv_pub = rospy.Publisher("rfid/inventory", Inventory, queue_size=100)
        tf = node_probe.static_tf()
        self.tf_pub = rospy.Publisher("tf_static", TFMessage, queue_size=1, latch=True)
        self.tf_pub.publish(tf)

    def on_diag(self, msg):
        for s in msg.status:
            if s.name.endswith("tag mapper"):
                with self.lock:
                    self.status = {kv.key: kv.value for kv in s.values}
                    self.level = s.level

    def on_map(self, msg):
        with self.lock:
            self.maps += 1

    def on_log(self, msg):
        if msg.name == "/rfid_tag_mapper" and msg.level >= Log.WARN:
            with self.lock:
                self.warnings.append(msg.msg)

    def get(self, key):
        with self.lock:
            return None if self.status is None else self.status.get(key)

    def wait_for(self, what, cond, timeout=20.0):
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            with self.lock:
                if cond():
                    return
            time.sleep(0.05)
        with self.lock:
            self.fail("timed out waiting for %s; diagnostics %s" % (what, self.status))

    def run_clock(self, start, seconds, rounds_per_s=10, extra=None):
        """Publishes /clock from `start` at real speed with inventories stamped at the clock."""
        t = start
        step = 1.0 / rounds_per_s
        sent = 0
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            stamp = rospy.Time.from_sec(t)
            self.clock_pub.publish(Clock(clock=stamp))
            self.inv_pub.publish(node_probe.inventory(stamp, EPCS, 1))
            sent += 1
            if extra is not None and sent == 15:
                for offset in extra:
                    self.inv_pub.publish(node_probe.inventory(rospy.Time.from_sec(t + offset), EPCS, 1))
            time.sleep(step)
            t += step
        return sent

    def test_clock_zero_and_jump_back(self):
        # (1) clock 0: the node is alive and says so.
        self.wait_for("diagnostics before any /clock", lambda: self.status is not None)
        self.assertEqual(self.get("clock_valid"), "false")
        with self.lock:
            self.assertEqual(self.level, DiagnosticStatus.WARN)
        self.wait_for("a map before any /clock", lambda: self.maps > 0)
        while self.inv_pub.get_num_connections() == 0:
            time.sleep(0.05)
        for i in range(5):
            self.inv_pub.publish(node_probe.inventory(rospy.Time.from_sec(100.0 + 0.1 * i), EPCS, 1))
        self.wait_for("rounds sent at clock 0 to be processed", lambda: self.status.get("rounds_processed") == "5")

        # (2) the clock runs from 1000 s; one round 100 s ahead of it and one 100 s behind are dropped.
        sent = self.run_clock(1000.0, 3.0, extra=(100.0, -100.0))
        self.wait_for("the running clock", lambda: self.status.get("clock_valid") == "true")
        self.wait_for("rounds at 1000 s", lambda: int(self.status["rounds_processed"]) == 5 + sent)
        self.assertEqual(self.get("dropped_future_round"), "1")
        self.assertEqual(self.get("dropped_stale_round"), "1")
        self.assertEqual(self.get("time_jumps_clock"), "0")
        maps_before = self.maps

        # (3) back to 500 s, as `rosbag play --loop` does at the end of the bag.
        sent_after = self.run_clock(500.0, 3.0)
        self.wait_for("the jump to be counted", lambda: self.status.get("time_jumps_clock") == "1" and
                      self.status.get("time_jumps_stamps") == "1")
        # /clock and the inventories come on different connections: the first rounds of the new time line
        # may reach the node while its clock still says ~1003 s; they are dropped as stale (counted), not lost.
        total = 5 + sent + sent_after
        self.wait_for("rounds after the jump", lambda: int(self.status["rounds_processed"]) +
                      int(self.status["dropped_stale_round"]) - 1 == total)
        self.assertGreaterEqual(int(self.get("rounds_processed")), total - 3)
        self.assertGreaterEqual(int(self.get("pose_resets")), 1)
        self.assertEqual(self.get("dropped_no_pose"), "0")
        self.assertEqual(self.get("tags"), str(len(EPCS)))
        self.wait_for("maps after the jump", lambda: self.maps >= maps_before + 3)
        self.wait_for("a warning about the jump", lambda: any("jumped back" in w for w in self.warnings))

        # (4) The bag ends: the clock stops at the stamp of a last round that lists an antenna without tf, so
        # its poses are never all there and tf_wait never runs out. save_map must still include it: it is
        # processed once the clock has stood still for stalled_clock_wait (its top/bottom reads are applied,
        # the 5 reads of the antenna without tf are counted as no_pose), not left waiting forever.
        processed_before = int(self.get("rounds_processed"))
        last = rospy.Time.from_sec(503.0)
        self.clock_pub.publish(Clock(clock=last))
        self.inv_pub.publish(node_probe.inventory(last, EPCS, 1, antennas=("rfid_antenna_top", "rfid_antenna_bottom",
                                                                            "rfid_antenna_side")))
        time.sleep(0.3)  # the round and the service call travel on different connections: let the round arrive first
        path = os.path.join(tempfile.mkdtemp(), "end_of_bag.yaml")
        rospy.wait_for_service("/rfid_tag_mapper/save_map", 10.0)
        res = rospy.ServiceProxy("/rfid_tag_mapper/save_map", SaveMap)(path)
        self.assertTrue(res.success, res.message)
        with open(path) as f:
            saved = yaml.safe_load(f)
        self.wait_for("the last round to be counted", lambda: self.status.get("dropped_no_pose") == "5")
        self.assertEqual(int(self.get("rounds_processed")), processed_before + 1)
        # Every processed round brought 5 tags x 2 antennas with tf = 10 detections; the saved map has the last
        # round's too.
        self.assertEqual(sum(t["detections"] for t in saved["tags"]), 10 * (processed_before + 1))
        print("at the end: %s" % self.status)


if __name__ == "__main__":
    rospy.init_node("time_test")
    rostest.rosrun("rfid_tag_mapper", "time_test", TimeTest, sys.argv)
