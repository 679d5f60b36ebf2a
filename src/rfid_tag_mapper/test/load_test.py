#!/usr/bin/python3
"""rostest: a burst of 20,000 reads/s for 10 s (100 inventories/s of 200 reads) into the tag mapper node.

The node must (1) keep its memory bounded: the resident set may grow by at most RSS_BOUND during and after
the burst (see below for the budget), and its queue never holds more than queue_size rounds; (2) keep its
other outputs coming: /rfid/tag_map (2 Hz here) and /diagnostics (1 Hz) arrive throughout the burst; and
(3) account for every round: after the burst, rounds processed + rounds dropped as queue_overflow equals the
rounds sent. Poses come from static tf, so every round is ready at once and the filters are the bottleneck
(3D, a fixed 13,000 particles, no compaction: a round costs ~40 ms, so the node falls behind and drops).
"""
import os
import sys
import threading
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from rfid_msgs.msg import Inventory, TagMap
from tf2_msgs.msg import TFMessage

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import node_probe  # noqa: E402

NODE = "/rfid_tag_mapper"
EPCS = ["E2000017221101441890%04X" % i for i in range(20)]
READS_PER_TAG = 5      # per antenna and round: 20 tags x 2 antennas x 5 = 200 reads per round
BURST_RATE = 100       # rounds/s -> 20,000 reads/s
BURST_SECONDS = 10.0
# Memory budget of the burst (everything that may legitimately grow once the 20 tags exist):
#   the node's queue, queue_size = 200 rounds x 200 reads x ~150 B per deserialized TagRead (two strings
#   with heap buffers, floats, stamp)                                                       =  6 MB
#   roscpp's subscription queue, 100 serialized messages x 14.8 kB                           =  1.5 MB
#   the tags: 20 filters x 13,000 particles x 10 B, once more while KLD resamples             =  2.6 MB
#   allocator slack (glibc arenas of the worker, subscriber and timer threads), log buffers   = 10 MB
# Measured: +6.9 MB. A queue that keeps every unprocessed round instead grows with the burst: with
# queue_size 100000 the RSS went from 28.1 to 58.0 MB by the end of the burst (+30 MB, ~700 rounds x 200
# reads x ~200 B), and this test fails.
RSS_BOUND = 20e6


class LoadTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.map_times, self.diag_times, self.statuses = [], [], []
        self.status = None
        rospy.Subscriber("rfid/tag_map", TagMap, self.on_map, queue_size=10)
        rospy.Subscriber("diagnostics", DiagnosticArray, self.on_diag, queue_size=10)
        self.tf_pub = rospy.Publisher("tf_static", TFMessage, queue_size=1, latch=True)
        self.tf_pub.publish(node_probe.static_tf())
        self.pub = rospy.Publisher("rfid/inventory", Inventory, queue_size=5000)

    def on_map(self, msg):
        with self.lock:
            self.map_times.append(time.monotonic())

    def on_diag(self, msg):
        s = node_probe.mapper_status(msg)
        if s is None:
            return
        with self.lock:
            self.diag_times.append(time.monotonic())
            self.statuses.append(s)
            self.status = s

    def wait_for(self, what, cond, timeout):
        end = time.monotonic() + timeout
        while time.monotonic() < end and not rospy.is_shutdown():
            with self.lock:
                if cond():
                    return True
            time.sleep(0.05)
        self.fail("timed out waiting for " + what)

    def send(self, rate, seconds):
        r = rospy.Rate(rate)
        n = 0
        end = time.monotonic() + seconds
        while time.monotonic() < end and not rospy.is_shutdown():
            self.pub.publish(node_probe.inventory(rospy.Time.now(), EPCS, READS_PER_TAG))
            n += 1
            r.sleep()
        return n

    def accounted(self, sent):
        s = self.status
        return s is not None and int(s["queue_length"]) == 0 and \
            int(s["rounds_processed"]) + int(s["dropped_queue_overflow"]) >= sent

    def test_burst(self):
        pid = None
        end = time.monotonic() + 30
        while pid is None and time.monotonic() < end:
            try:
                pid = node_probe.node_pid(NODE)
            except Exception:  # not registered yet
                time.sleep(0.2)
        self.assertIsNotNone(pid, "no pid for " + NODE)
        self.wait_for("diagnostics and the map", lambda: self.status is not None and self.map_times, 30)
        while self.pub.get_num_connections() == 0:
            time.sleep(0.05)

        # Warm-up: all 20 tags exist and the queue is empty before the baseline is taken.
        sent = self.send(10, 3.0)
        self.wait_for("the warm-up to be processed", lambda: self.accounted(sent), 30)
        rss_before = node_probe.rss_bytes(pid)
        peak = [rss_before]
        sampling = [True]

        def sample():
            while sampling[0]:
                try:
                    peak[0] = max(peak[0], node_probe.rss_bytes(pid))
                except (OSError, RuntimeError):  # the node is gone (the test failed and rostest ends it)
                    return
                time.sleep(0.1)
        sampler = threading.Thread(target=sample)
        sampler.start()

        t0 = time.monotonic()
        burst = self.send(BURST_RATE, BURST_SECONDS)
        t1 = time.monotonic()
        sent += burst
        rss_end_of_burst = node_probe.rss_bytes(pid)
        print("RSS before the burst %.1f MB, at its end %.1f MB" % (rss_before / 1e6, rss_end_of_burst / 1e6))
        sys.stdout.flush()
        self.wait_for("every round to be processed or counted", lambda: self.accounted(sent), 40)
        sampling[0] = False
        sampler.join()
        rss_after = node_probe.rss_bytes(pid)

        with self.lock:
            maps = [t for t in self.map_times if t0 <= t <= t1]
            diags = [t for t in self.diag_times if t0 <= t <= t1]
            statuses = list(self.statuses)
            s = dict(self.status)

        def max_gap(times):
            points = [t0] + times + [t1]
            return max(b - a for a, b in zip(points, points[1:]))

        processed, overflow = int(s["rounds_processed"]), int(s["dropped_queue_overflow"])
        print("burst: %d rounds = %d reads in %.1f s (%.0f reads/s)" % (burst, burst * 200, t1 - t0, burst * 200 / (t1 - t0)))
        print("RSS before %.1f MB, peak %.1f MB, end of burst %.1f MB, after %.1f MB" %
              (rss_before / 1e6, peak[0] / 1e6, rss_end_of_burst / 1e6, rss_after / 1e6))
        print("rounds sent %d, processed %d, dropped queue_overflow %d; max queue_length %d of %s" %
              (sent, processed, overflow, max(int(x["queue_length"]) for x in statuses), s["queue_size"]))
        print("during the burst: %d tag maps (max gap %.2f s), %d diagnostics (max gap %.2f s)" %
              (len(maps), max_gap(maps), len(diags), max_gap(diags)))
        print("diagnostics at the end: %s" % s)

        if node_probe.sanitized(pid):
            # ASan keeps freed memory in a quarantine (256 MB) and adds shadow memory: RSS says nothing here.
            print("AddressSanitizer build: RSS not checked")
        else:
            self.assertLessEqual(peak[0] - rss_before, RSS_BOUND)
            self.assertLessEqual(rss_after - rss_before, RSS_BOUND)
        for x in statuses:
            self.assertLessEqual(int(x["queue_length"]), int(x["queue_size"]) + 1)  # + the round in work
        self.assertEqual(processed + overflow, sent)  # nothing lost without being counted
        self.assertTrue(overflow > 0 or processed == sent)
        self.assertEqual(int(s["tags"]), len(EPCS))
        # Outputs kept coming: several maps and diagnostics during the burst, no gap near its length.
        self.assertGreaterEqual(len(maps), 5)
        self.assertGreaterEqual(len(diags), 3)
        self.assertLess(max_gap(maps), 4.0)
        self.assertLess(max_gap(diags), 4.0)


if __name__ == "__main__":
    rospy.init_node("load_test")
    rostest.rosrun("rfid_tag_mapper", "load_test", LoadTest, sys.argv)
