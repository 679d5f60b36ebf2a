#!/usr/bin/python3
"""rostest node of llrp_agreement.test: the simulated reader publishes each round directly on ~direct_topic
(what sim_uhf_reader publishes for the seed) and serves it over LLRP, and rfid_llrp's llrp_reader turns the
LLRP messages into ~llrp_topic. Once ~rounds rounds have come both ways:
 1. every round that came both ways is the same: stamp (to the reader clock's microsecond), antennas,
    tx power, and per read EPC, antenna, RSSI, frequency, read stamp (1 us) and phase (the Impinj phase's
    resolution, 2 pi / 4096); and no direct round after the first LLRP one is missing from LLRP (but the
    last ~max_in_flight, on their way when the test stopped);
 2. the tag map of map_tags (the tag mapper's offline twin, --seed 0, its static cloud: --resample-ess 0)
    on a bag of the LLRP rounds equals the map on a bag of the direct rounds (same rounds, same tf) within
    ~tolerance (m). The direct rounds' stamps go into their bag at the protocol's resolution (1 us, what a
    reader reports), and the map is the static cloud's: resampling is discontinuous in its input, so the
    1 us that point 1 allows between the two moved tags by up to 2.7 mm with KLD alone (one run of 3) and
    by up to 2.5 cm with the default resampled cloud (one run of 3, session 10), within the filter's own
    seed-to-seed spread (6 cm sd, test_read_rate.cpp) but far above this check's 1 mm. Point 1 has already
    checked that nothing else differs.
Started by launch-prefix (launch/ is no ROS package): the placeholder executable path in argv is dropped.
"""
import bisect
import copy
import math
import os
import subprocess
import sys
import tempfile
import threading
import time
import unittest

import rosbag
import rospy
import rostest
import yaml
from rfid_msgs.msg import Inventory
from tf2_msgs.msg import TFMessage

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from check_outputs import strip_placeholder  # noqa: E402  (launch/ is no package)


def key(stamp):
    """Microseconds, from the integer seconds and nanoseconds (to_sec() of a wall-clock stamp is only good
    to ~0.2 us)."""
    return stamp.secs * 1000000 + int(round(stamp.nsecs / 1000.0))


def to_microseconds(stamp):
    us = key(stamp)
    return rospy.Time(us // 1000000, (us % 1000000) * 1000)


def at_reader_resolution(m):
    """A copy of round m with every stamp rounded to the microsecond."""
    q = copy.deepcopy(m)
    q.header.stamp = to_microseconds(q.header.stamp)
    for r in q.reads:
        r.stamp = to_microseconds(r.stamp)
    return q


def match(direct, llrp):
    """{direct key: llrp key} for the rounds that came both ways: stamps within 2 us (the reader clock's
    resolution is 1 us)."""
    keys = sorted(llrp)
    out = {}
    for k in direct:
        i = bisect.bisect_left(keys, k - 2)
        if i < len(keys) and keys[i] <= k + 2:
            out[k] = keys[i]
    return out


def same_float(a, b, tolerance=0.0):
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return abs(a - b) <= tolerance


def phase_distance(a, b):
    d = (a - b) % (2.0 * math.pi)
    return min(d, 2.0 * math.pi - d)


class LlrpAgreement(unittest.TestCase):
    def setUp(self):
        self.rounds = int(rospy.get_param("~rounds", 80))
        self.timeout = float(rospy.get_param("~timeout", 90.0))
        self.tolerance = float(rospy.get_param("~tolerance", 1e-3))
        self.model = rospy.get_param("~model")
        self.max_in_flight = int(rospy.get_param("~max_in_flight", 3))
        self.lock = threading.Lock()
        self.direct, self.llrp, self.tf, self.tf_static = {}, {}, [], []
        rospy.Subscriber(rospy.get_param("~direct_topic", "/rfid/inventory_direct"), Inventory,
                         lambda m: self.store(self.direct, m), queue_size=1000)
        rospy.Subscriber(rospy.get_param("~llrp_topic", "/rfid/inventory"), Inventory,
                         lambda m: self.store(self.llrp, m), queue_size=1000)
        rospy.Subscriber("/tf", TFMessage, lambda m: self.store_tf(self.tf, m), queue_size=10000)
        rospy.Subscriber("/tf_static", TFMessage, lambda m: self.store_tf(self.tf_static, m), queue_size=100)

    def store(self, table, m):
        with self.lock:
            table[key(m.header.stamp)] = m

    def store_tf(self, table, m):
        with self.lock:
            table.append(m)

    def compare_round(self, d, l):
        where = "round %.6f" % d.header.stamp.to_sec()
        self.assertEqual(list(d.antennas), list(l.antennas), where + ": antennas")
        self.assertTrue(same_float(d.tx_power, l.tx_power), where + ": tx power %s / %s" % (d.tx_power, l.tx_power))
        self.assertEqual(len(d.reads), len(l.reads), where + ": number of reads")
        for i, (a, b) in enumerate(zip(d.reads, l.reads)):
            w = "%s read %d (%s)" % (where, i, a.epc)
            self.assertEqual(a.epc, b.epc, w + ": EPC")
            self.assertEqual(a.antenna, b.antenna, w + ": antenna")
            self.assertTrue(same_float(a.rssi, b.rssi), w + ": RSSI %s / %s" % (a.rssi, b.rssi))
            self.assertEqual(a.frequency, b.frequency, w + ": frequency")
            self.assertLessEqual(abs((a.stamp - b.stamp).to_sec()), 1e-6, w + ": stamp")
            if math.isnan(a.phase):
                self.assertTrue(math.isnan(b.phase), w + ": phase")
            else:
                self.assertLessEqual(phase_distance(a.phase, b.phase), math.pi / 4096 + 1e-6, w + ": phase")

    def write_bag(self, path, rounds):
        with rosbag.Bag(path, "w") as bag:
            for m in self.tf_static:
                bag.write("/tf_static", m, m.transforms[0].header.stamp if m.transforms else rospy.Time(1))
            for m in self.tf:
                if m.transforms:
                    bag.write("/tf", m, m.transforms[0].header.stamp)
            for m in rounds:
                bag.write("/rfid/inventory", m, m.header.stamp)

    def map_tags(self, bag, out):
        subprocess.check_call(["rosrun", "rfid_tag_mapper", "map_tags", "--bag", bag, "--model", self.model,
                               "--out", out, "--seed", "0", "--resample-ess", "0"], stdout=subprocess.DEVNULL)
        with open(out) as f:
            return {t["epc"]: t["position"] for t in yaml.safe_load(f)["tags"]}

    def test_llrp_agrees_with_direct(self):
        start = time.time()
        while not rospy.is_shutdown() and time.time() - start < self.timeout:
            with self.lock:
                both = len(match(self.direct, self.llrp))
            if both >= self.rounds:
                break
            time.sleep(0.2)
        with self.lock:
            direct, llrp = dict(self.direct), dict(self.llrp)
        pairs = match(direct, llrp)
        common = sorted(pairs)
        rospy.loginfo("compare_llrp: %d direct rounds, %d LLRP rounds, %d both ways", len(direct), len(llrp),
                      len(common))
        self.assertGreaterEqual(len(common), self.rounds, "too few rounds came both ways")
        self.assertEqual(len(set(pairs.values())), len(llrp), "LLRP rounds that the simulator never published")
        missing = [k for k in sorted(direct) if common[0] <= k and k not in pairs]
        self.assertLessEqual(len(missing), self.max_in_flight, "direct rounds not delivered by LLRP: %s" % missing)
        if missing:  # only the newest may still be on their way
            self.assertGreater(missing[0], common[-1], "a direct round between LLRP rounds is missing: %s" % missing)
        for k in common:
            self.compare_round(direct[k], llrp[pairs[k]])
        reads = sum(len(direct[k].reads) for k in common)
        rospy.loginfo("compare_llrp: %d rounds with %d reads identical", len(common), reads)
        self.assertGreater(reads, 100, "too few reads to compare")

        work = tempfile.mkdtemp(prefix="llrp_agreement_")
        self.write_bag(os.path.join(work, "direct.bag"), [at_reader_resolution(direct[k]) for k in common])
        self.write_bag(os.path.join(work, "llrp.bag"), [llrp[pairs[k]] for k in common])
        a = self.map_tags(os.path.join(work, "direct.bag"), os.path.join(work, "direct.yaml"))
        b = self.map_tags(os.path.join(work, "llrp.bag"), os.path.join(work, "llrp.yaml"))
        self.assertGreater(len(a), 5, "the direct map has too few tags to compare")
        self.assertEqual(sorted(a), sorted(b), "the maps hold different tags")
        worst = max(math.sqrt(sum((p - q) ** 2 for p, q in zip(a[e], b[e]))) for e in a)
        rospy.loginfo("compare_llrp: maps of %d tags, largest position difference %.3g m (%s)", len(a), worst, work)
        self.assertLessEqual(worst, self.tolerance, "tag positions differ by up to %.3g m" % worst)


if __name__ == "__main__":
    strip_placeholder(sys.argv)
    rospy.init_node("compare_llrp")
    rostest.rosrun("rfid_launch", "compare_llrp", LlrpAgreement, sys.argv)
