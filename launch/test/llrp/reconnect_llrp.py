#!/usr/bin/python3
"""rostest node of llrp_reconnect.test: starts the simulated LLRP reader itself (sim_llrp_reader, its PID
tracked), kills it with SIGKILL mid-run (a crashing or rebooting reader), starts it again after ~down_time
seconds, and checks that rfid_llrp's llrp_reader
 - reconnects by itself (/diagnostics: reconnects >= 1, connected again),
 - loses only the rounds while the reader was away: every round the simulator published on ~direct_topic
   (sim_uhf_reader's rounds) from the first LLRP round on arrived through LLRP, except the ones between the
   kill and the first round of the new session (and at most one in flight at the kill),
 - counts the lost rounds on /diagnostics (rounds_lost_while_disconnected, dropped_rounds_while_disconnected):
   the gap between the last round before and the first after, in round periods, minus one (+-1).
Started by launch-prefix (launch/ is no ROS package): the placeholder executable path in argv is dropped.
"""
import bisect
import os
import signal
import subprocess
import sys
import threading
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from rfid_msgs.msg import Inventory

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from check_outputs import strip_placeholder  # noqa: E402  (launch/ is no package)


def key(stamp):
    """Microseconds, from the integer seconds and nanoseconds (to_sec() of a wall-clock stamp is only good
    to ~0.2 us); rounds are matched within 2 us (the reader clock's resolution is 1 us)."""
    return stamp.secs * 1000000 + int(round(stamp.nsecs / 1000.0))


def delivered(k, keys):
    i = bisect.bisect_left(keys, k - 2)
    return i < len(keys) and keys[i] <= k + 2


class LlrpReconnect(unittest.TestCase):
    def setUp(self):
        self.port = int(rospy.get_param("~port"))
        self.scenario = rospy.get_param("~scenario", "liu_b110")
        self.down = float(rospy.get_param("~down_time", 3.0))
        self.lock = threading.Lock()
        self.direct, self.llrp, self.status = {}, [], {}
        rospy.Subscriber(rospy.get_param("~direct_topic", "/rfid/inventory_direct"), Inventory, self.on_direct,
                         queue_size=1000)
        rospy.Subscriber("/rfid/inventory", Inventory, self.on_llrp, queue_size=1000)
        rospy.Subscriber("/diagnostics", DiagnosticArray, self.on_diagnostics, queue_size=100)
        self.process = None

    def tearDown(self):
        self.stop_reader(signal.SIGINT)

    def on_direct(self, m):
        with self.lock:
            self.direct[key(m.header.stamp)] = time.time()

    def on_llrp(self, m):
        with self.lock:
            self.llrp.append((key(m.header.stamp), time.time()))

    def on_diagnostics(self, m):
        for s in m.status:
            if "llrp reader" in s.name:
                with self.lock:
                    self.status = {v.key: v.value for v in s.values}

    def start_reader(self):
        self.process = subprocess.Popen(
            ["rosrun", "rfid_sim_reader", "sim_llrp_reader", "__name:=sim_llrp_reader", "_scenario:=" + self.scenario,
             "_seed:=3", "_port:=%d" % self.port, "_inventory_topic:=/rfid/inventory_direct"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)

    def stop_reader(self, sig):
        if self.process and self.process.poll() is None:
            os.killpg(self.process.pid, sig)  # its own process group: rosrun and the node, nothing else
            self.process.wait(timeout=10)
        self.process = None

    def wait_llrp(self, count, after, timeout):
        start = time.time()
        while time.time() - start < timeout and not rospy.is_shutdown():
            with self.lock:
                n = sum(1 for _, t in self.llrp if t > after)
            if n >= count:
                return True
            time.sleep(0.1)
        return False

    def test_reconnect_loses_only_the_rounds_while_down(self):
        self.start_reader()
        self.assertTrue(self.wait_llrp(8, 0.0, 40.0), "no LLRP rounds from the first reader")
        killed = time.time()
        self.stop_reader(signal.SIGKILL)
        time.sleep(self.down)
        restarted = time.time()
        self.start_reader()
        self.assertTrue(self.wait_llrp(8, restarted, 40.0), "no LLRP rounds after the reader came back")
        time.sleep(2.5)  # a diagnostics period or two
        with self.lock:
            direct, llrp, status = dict(self.direct), list(self.llrp), dict(self.status)
        rospy.loginfo("reconnect_llrp: %d direct rounds, %d LLRP rounds, diagnostics %s", len(direct), len(llrp),
                      status)
        before = [k for k, t in llrp if t < killed]
        after = [k for k, t in llrp if t > restarted]
        self.assertTrue(before and after)
        llrp_keys = sorted(k for k, _ in llrp)
        first_after = min(t for k, t in llrp if t > restarted)
        # Rounds lost: the direct ones not delivered. Allowed only from 1 s before the kill (the round in
        # flight, or an ended round whose report might still have come: dropped with the connection) to the
        # first round of the new session (the restarted reader simulates before the client is back).
        end = time.time() - 1.0
        lost = sorted((k, t) for k, t in direct.items() if k >= before[0] and t < end and not delivered(k, llrp_keys))
        outside = [(k, round(t - killed, 3)) for k, t in lost if not (killed - 1.0 <= t <= first_after)]
        rospy.loginfo("reconnect_llrp: %d direct rounds not delivered, arrival - kill time: %s", len(lost),
                      [round(t - killed, 3) for _, t in lost])
        self.assertFalse(outside, "rounds lost while connected (key, arrival - kill time): %s" % outside)
        # The count on /diagnostics.
        self.assertEqual(status.get("connected"), "True", "not connected again: %s" % status)
        self.assertGreaterEqual(int(status.get("reconnects", "0")), 1)
        period = float(status.get("round_period_s", "0"))
        self.assertGreater(period, 0.4)
        gap = (after[0] - before[-1]) * 1e-6
        expected = round(gap / period) - 1
        counted = int(status.get("rounds_lost_while_disconnected", "-1"))
        rospy.loginfo("reconnect_llrp: %.2f s between the rounds around the outage, period %.3f s: %d rounds "
                      "expected lost, %d counted", gap, period, expected, counted)
        self.assertGreater(expected, 0)
        self.assertLessEqual(abs(counted - expected), 1)
        self.assertEqual(status.get("dropped_rounds_while_disconnected"), str(counted))


if __name__ == "__main__":
    strip_placeholder(sys.argv)
    rospy.init_node("reconnect_llrp")
    rostest.rosrun("rfid_launch", "reconnect_llrp", LlrpReconnect, sys.argv)
