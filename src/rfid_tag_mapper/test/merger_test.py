#!/usr/bin/python3
"""rostest: tag_map_merger's union of 2 live shard mappers equals one mapper's map, tag for tag.

tag_map_merger.test plays 60 s of the Liu fixture into a single mapper (rfid/single/tag_map) and two shards
(rfid/shard_{0,1}/tag_map). Once the clock has stopped (the bag ended) and the maps have settled, every tag
of the single map must be in the merged /rfid/tag_map with the same position, covariance and detections
(1e-9), and nothing else; each shard must hold some, not all, of the tags. Then ~query_tags by EPC and by
a box, and the site summary on /diagnostics (tags, shards_reporting).
"""
import threading
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Point
from rfid_msgs.msg import TagMap
from rfid_msgs.srv import QueryTags
from rosgraph_msgs.msg import Clock


class MergerTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.maps = {}
        self.clock, self.clock_wall = None, time.time()
        self.summary = None
        for name, topic in [("single", "rfid/single/tag_map"), ("merged", "rfid/tag_map"),
                            ("shard_0", "rfid/shard_0/tag_map"), ("shard_1", "rfid/shard_1/tag_map")]:
            rospy.Subscriber(topic, TagMap, self.on_map, callback_args=name, queue_size=2)
        rospy.Subscriber("clock", Clock, self.on_clock, queue_size=10)
        rospy.Subscriber("diagnostics", DiagnosticArray, self.on_diag, queue_size=10)

    def on_map(self, msg, name):
        with self.lock:
            self.maps[name] = msg

    def on_clock(self, msg):
        with self.lock:
            if self.clock != msg.clock:
                self.clock, self.clock_wall = msg.clock, time.time()

    def on_diag(self, msg):
        for s in msg.status:
            if s.name.endswith("site map"):
                with self.lock:
                    self.summary = {kv.key: kv.value for kv in s.values}

    def settled(self):
        with self.lock:
            if self.clock is None or time.time() - self.clock_wall < 3.0 or len(self.maps) < 4:
                return False
            single, merged = self.maps["single"], self.maps["merged"]
            return (len(single.tags) > 0 and single.header.stamp == merged.header.stamp and
                    len(single.tags) == len(merged.tags))

    def test_union_equals_single_map(self):
        deadline = time.time() + 70.0
        while not self.settled() and time.time() < deadline and not rospy.is_shutdown():
            time.sleep(0.2)
        time.sleep(1.0)  # one more publication of every map after the last round
        self.assertTrue(self.settled(), "maps did not settle: %s" % {k: len(m.tags) for k, m in self.maps.items()})
        with self.lock:
            single = {t.epc: t for t in self.maps["single"].tags}
            merged = {t.epc: t for t in self.maps["merged"].tags}
            shards = [len(self.maps["shard_0"].tags), len(self.maps["shard_1"].tags)]
        self.assertGreaterEqual(len(single), 20)
        self.assertEqual(sorted(single), sorted(merged))
        self.assertEqual(sum(shards), len(single))
        self.assertTrue(all(0 < n < len(single) for n in shards), shards)
        for epc, a in single.items():
            b = merged[epc]
            for u, v in [(a.position.x, b.position.x), (a.position.y, b.position.y), (a.position.z, b.position.z)]:
                self.assertAlmostEqual(u, v, delta=1e-9, msg=epc)
            for u, v in zip(a.covariance, b.covariance):
                self.assertAlmostEqual(u, v, delta=1e-9, msg=epc)
            self.assertEqual(a.detections, b.detections, epc)
            self.assertEqual(a.last_seen, b.last_seen, epc)
            self.assertGreater(a.last_seen, 0.0, epc)

        rospy.wait_for_service("tag_map_merger/query_tags", 10.0)
        query = rospy.ServiceProxy("tag_map_merger/query_tags", QueryTags)
        epc = sorted(single)[0]
        found = query(epc=epc.lower(), box_min=Point(), box_max=Point())
        self.assertEqual([t.epc for t in found.tags], [epc])
        t = single[epc]
        box = query(epc="", box_min=Point(t.position.x - 1e-6, t.position.y - 1e-6, t.position.z - 1e-6),
                    box_max=Point(t.position.x + 1e-6, t.position.y + 1e-6, t.position.z + 1e-6))
        self.assertIn(epc, [x.epc for x in box.tags])
        everything = query(epc="", box_min=Point(-1e6, -1e6, -1e6), box_max=Point(1e6, 1e6, 1e6))
        self.assertEqual(len(everything.tags), len(single))

        deadline = time.time() + 5.0
        while time.time() < deadline:
            with self.lock:
                if self.summary is not None and int(self.summary.get("tags", "0")) == len(single):
                    break
            time.sleep(0.2)
        with self.lock:
            self.assertIsNotNone(self.summary)
            self.assertEqual(int(self.summary["tags"]), len(single))
            self.assertEqual(self.summary["shards_reporting"], "2")
            self.assertEqual(self.summary["duplicate_epcs"], "0")


if __name__ == "__main__":
    rospy.init_node("merger_test")
    rostest.rosrun("rfid_tag_mapper", "tag_map_merger_union", MergerTest)
