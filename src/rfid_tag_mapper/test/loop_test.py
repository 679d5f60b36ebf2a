#!/usr/bin/python3
"""rostest: `rosbag play --clock --loop` of the first 15 s of the Liu fixture at 5x, i.e. the clock jumps
back every 3 s of wall time. The node must reset at every restart of the bag (a clock jump in its
diagnostics), keep mapping in every loop (rounds processed and detections applied grow between jumps, few
reads go without a pose) and keep publishing its map."""
import os
import sys
import threading
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from rfid_msgs.msg import Inventory, TagMap

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import node_probe  # noqa: E402

JUMPS = 3


class LoopTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.status, self.maps, self.received = None, 0, 0
        rospy.Subscriber("diagnostics", DiagnosticArray, self.on_diag, queue_size=10)
        rospy.Subscriber("rfid/tag_map", TagMap, self.on_map, queue_size=10)
        rospy.Subscriber("rfid/inventory", Inventory, self.on_inventory, queue_size=100)

    def on_diag(self, msg):
        s = node_probe.mapper_status(msg)
        if s is not None:
            with self.lock:
                self.status = s

    def on_map(self, msg):
        with self.lock:
            self.maps += 1

    def on_inventory(self, msg):
        with self.lock:
            self.received += 1

    def snapshot(self):
        with self.lock:
            return dict(self.status) if self.status else None, self.maps, self.received

    def test_every_loop_is_mapped(self):
        end = time.monotonic() + 60.0
        seen = []  # (jumps, rounds processed, detections applied, maps) at each new jump count
        while time.monotonic() < end:
            s, maps, _ = self.snapshot()
            if s is not None:
                jumps = int(s["time_jumps_clock"])
                if not seen or jumps > seen[-1][0]:
                    seen.append((jumps, int(s["rounds_processed"]), int(s["detections_applied"]), maps))
                    print("clock jumps %d: rounds %s, detections %s, no_pose %s, maps %d" %
                          (jumps, s["rounds_processed"], s["detections_applied"], s["dropped_no_pose"], maps))
                    sys.stdout.flush()
                if jumps >= JUMPS + 1:
                    break
            time.sleep(0.1)
        self.assertGreaterEqual(len(seen), JUMPS + 1, "the node did not report %d clock jumps: %s" % (JUMPS, seen))
        # Between two restarts of the bag (one loop, ~28 inventories) the node keeps mapping and publishing.
        for (j0, r0, d0, m0), (j1, r1, d1, m1) in zip(seen[1:], seen[2:]):
            self.assertGreaterEqual(r1 - r0, 10, "loop %d -> %d: rounds %d -> %d" % (j0, j1, r0, r1))
            self.assertGreater(d1 - d0, 0)
            self.assertGreater(m1 - m0, 0)
        s, _, received = self.snapshot()
        self.assertGreaterEqual(int(s["pose_resets"]), JUMPS)
        # Reads without a pose: only around the restarts (tf of the new loop not yet there).
        self.assertLess(int(s["dropped_no_pose"]), 0.2 * int(s["reads_processed"]))
        print("at the end: %d inventories on the topic; %s" % (received, s))


if __name__ == "__main__":
    rospy.init_node("loop_test")
    rostest.rosrun("rfid_tag_mapper", "loop_test", LoopTest, sys.argv)
