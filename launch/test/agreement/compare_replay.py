#!/usr/bin/python3
"""rostest node of replay_agreement.test: after replay.launch has played the whole bag, the live estimator's
result must equal the offline twin's result on the same bag (same seed) within ~tolerance.

~pipeline  tag_mapping: calls /rfid_tag_mapper/save_map and compares every tag's position with the offline
           map_tags YAML (same EPC set; max position difference <= tolerance, metres).
           trajectory: compares the last /rfid/trajectory Path with estimate_trajectory's TUM at equal stamps.
           floor: compares every /rfid_floor/<e>/pose with localize_floor's <prefix>.<e>.tum at equal stamps,
           for mcpf, qekf and qefir.
~expected  offline result (YAML, TUM, or TUM prefix); ~bag the replayed bag (its end time); ~tolerance (m).
Started by launch-prefix (launch/ is no ROS package): the placeholder executable path in argv is dropped.
"""
import math
import os
import sys
import tempfile
import time
import unittest

import rosbag
import rospy
import rostest
import yaml
from geometry_msgs.msg import PoseWithCovarianceStamped
from nav_msgs.msg import Path

ESTIMATORS = ["mcpf", "qekf", "qefir"]


def strip_placeholder(argv):
    for i, a in enumerate(argv[1:], start=1):
        if not a.startswith("-") and ":=" not in a and os.path.isabs(a) and os.access(a, os.X_OK):
            del argv[i]
            break


def read_tum(path):
    """{stamp rounded to the microsecond: (x, y)}"""
    out = {}
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            v = [float(x) for x in line.split()]
            out[round(v[0], 6)] = (v[1], v[2])
    return out


def compare_poses(name, live, offline, min_common):
    common = sorted(set(live) & set(offline))
    if len(common) < min_common:
        return None, "%s: only %d common stamps (live %d, offline %d)" % (name, len(common), len(live), len(offline))
    worst = max(math.hypot(live[t][0] - offline[t][0], live[t][1] - offline[t][1]) for t in common)
    missing = sorted(set(offline) - set(live))
    first_bad = next((t for t in common if math.hypot(live[t][0] - offline[t][0], live[t][1] - offline[t][1]) > 1e-6), None)
    return worst, ("%s: %d common stamps of %d live / %d offline (offline only: %s), largest difference %.3g m, "
                   "first difference > 1 um at %s" % (name, len(common), len(live), len(offline),
                                                      "%d from %.3f to %.3f" % (len(missing), missing[0], missing[-1]) if missing else "none",
                                                      worst, first_bad))


class ReplayAgreement(unittest.TestCase):
    def setUp(self):
        self.pipeline = rospy.get_param("~pipeline")
        self.expected = rospy.get_param("~expected")
        self.tolerance = float(rospy.get_param("~tolerance", 1e-3))
        self.settle = float(rospy.get_param("~settle", 3.0))
        with rosbag.Bag(rospy.get_param("~bag")) as bag:
            self.bag_end = bag.get_end_time()
        self.path = None
        self.poses = {e: {} for e in ESTIMATORS}
        if self.pipeline == "trajectory":
            rospy.Subscriber("/rfid/trajectory", Path, self.on_path, queue_size=5)
        if self.pipeline == "floor":
            for e in ESTIMATORS:
                rospy.Subscriber("/rfid_floor/%s/pose" % e, PoseWithCovarianceStamped,
                                 lambda m, e=e: self.on_pose(e, m), queue_size=10000)

    def on_path(self, m):
        self.path = m

    def on_pose(self, estimator, m):
        p = m.pose.pose.position
        self.poses[estimator][round(m.header.stamp.to_sec(), 6)] = (p.x, p.y)

    def wait_for_bag_end(self):
        start = time.time()
        while not rospy.is_shutdown() and rospy.Time.now().to_sec() < self.bag_end - 0.05:
            self.assertLess(time.time() - start, 50.0, "the replay did not reach the bag's end (%.2f) in 50 s, "
                            "clock at %.2f" % (self.bag_end, rospy.Time.now().to_sec()))
            time.sleep(0.1)
        time.sleep(self.settle)  # wall time for the node to drain its queues

    def test_agreement(self):
        self.wait_for_bag_end()
        getattr(self, "check_" + self.pipeline)()

    def check_tag_mapping(self):
        from rfid_msgs.srv import SaveMap
        rospy.wait_for_service("/rfid_tag_mapper/save_map", 10.0)
        out = os.path.join(tempfile.mkdtemp(), "replayed_map.yaml")
        res = rospy.ServiceProxy("/rfid_tag_mapper/save_map", SaveMap)(out)
        self.assertTrue(res.success, res.message)
        with open(out) as f:
            live = {t["epc"]: t["position"] for t in yaml.safe_load(f)["tags"]}
        with open(self.expected) as f:
            offline = {t["epc"]: t["position"] for t in yaml.safe_load(f)["tags"]}
        self.assertGreater(len(offline), 5, "the offline map has too few tags to compare")
        self.assertEqual(sorted(live), sorted(offline), "the live and offline maps hold different tags")
        worst = max(math.dist(live[e], offline[e]) for e in offline)
        rospy.loginfo("compare_replay: %d tags, largest position difference %.3g m", len(offline), worst)
        self.assertLessEqual(worst, self.tolerance, "tag positions differ by up to %.3g m" % worst)

    def check_trajectory(self):
        self.assertIsNotNone(self.path, "no /rfid/trajectory received")
        live = {round(p.header.stamp.to_sec(), 6): (p.pose.position.x, p.pose.position.y) for p in self.path.poses}
        worst, text = compare_poses("trajectory", live, read_tum(self.expected), 20)
        rospy.loginfo("compare_replay: %s", text)
        self.assertIsNotNone(worst, text)
        self.assertLessEqual(worst, self.tolerance, text)

    def check_floor(self):
        failures = []
        for e in ESTIMATORS:
            worst, text = compare_poses(e, self.poses[e], read_tum("%s.%s.tum" % (self.expected, e)), 100)
            rospy.loginfo("compare_replay: %s", text)
            if worst is None or worst > self.tolerance:
                failures.append(text)
        self.assertFalse(failures, "\n".join(failures))


if __name__ == "__main__":
    strip_placeholder(sys.argv)
    rospy.init_node("compare_replay")
    rostest.rosrun("launch", "compare_replay", ReplayAgreement, sys.argv)
