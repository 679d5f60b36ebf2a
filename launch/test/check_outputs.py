#!/usr/bin/python3
"""rostest node: every check in ~checks must see a message on its topic that satisfies its condition before
its timeout (wall-clock seconds from the test's start).

~checks: list of {topic, condition (a Python expression of the message m, default "True"), timeout (30),
reference (optional topic: its latest message is r in the condition), count (messages that must satisfy the
condition, default 1)}.
Example: {topic: /rfid/tag_map, condition: "len(m.tags) >= 5", timeout: 40}
         {topic: /rfid_floor/qekf/pose, reference: /ground_truth/odom, condition: "dist2d(m, r) < 0.1"}
dist2d(a, b): x/y distance of two messages with pose.pose (Odometry, PoseWithCovarianceStamped).
The failure message names the topic, the condition and the last message's value of it.
Started by launch-prefix (launch/ is no ROS package): the placeholder executable path in argv is dropped.
"""
import math
import os
import sys
import threading
import time
import unittest

import rospy
import rostest
import rostopic


def strip_placeholder(argv):
    for i, a in enumerate(argv[1:], start=1):
        if not a.startswith("-") and ":=" not in a and os.path.isabs(a) and os.access(a, os.X_OK):
            del argv[i]
            break


def dist2d(a, b):
    p, q = a.pose.pose.position, b.pose.pose.position
    return math.hypot(p.x - q.x, p.y - q.y)


class Check(object):
    def __init__(self, spec):
        self.topic = spec["topic"]
        self.condition = spec.get("condition", "True")
        self.timeout = float(spec.get("timeout", 30.0))
        self.count = int(spec.get("count", 1))
        self.satisfied = 0
        self.code = compile(self.condition, self.topic, "eval")
        self.messages = 0
        self.passed = False
        self.last_error = None
        self.subscriber = None
        self.reference_topic = spec.get("reference")
        self.reference = None
        self.reference_subscriber = None
        self.lock = threading.Lock()

    def try_subscribe(self):
        if self.subscriber is None:
            cls, _, _ = rostopic.get_topic_class(self.topic, blocking=False)
            if cls is not None:
                self.subscriber = rospy.Subscriber(self.topic, cls, self.callback, queue_size=5)
        if self.reference_topic and self.reference_subscriber is None:
            cls, _, _ = rostopic.get_topic_class(self.reference_topic, blocking=False)
            if cls is not None:
                self.reference_subscriber = rospy.Subscriber(self.reference_topic, cls, self.on_reference, queue_size=5)

    def on_reference(self, r):
        with self.lock:
            self.reference = r

    def callback(self, m):
        with self.lock:
            self.messages += 1
            if self.passed:
                return
            try:
                if self.reference_topic and self.reference is None:
                    self.last_error = "no message on the reference %s yet" % self.reference_topic
                    return
                if eval(self.code, {"math": math, "dist2d": dist2d}, {"m": m, "r": self.reference}):
                    self.satisfied += 1
                    self.last_error = None
                else:
                    self.last_error = "condition false"
                self.passed = self.satisfied >= self.count
            except Exception as e:  # a condition on a field the message lacks is a failure, with its reason
                self.last_error = "%s: %s" % (type(e).__name__, e)

    def describe(self):
        ref = " (r = %s)" % self.reference_topic if self.reference_topic else ""
        return "%s [%s]%s: %d messages, %d satisfied (need %d), %s" % (
            self.topic, self.condition, ref, self.messages, self.satisfied, self.count,
                                             "passed" if self.passed else (self.last_error or "no message"))


class OutputsAppear(unittest.TestCase):
    def test_outputs(self):
        specs = rospy.get_param("~checks")
        self.assertTrue(specs, "~checks is empty")
        checks = [Check(s) for s in specs]
        start = time.time()
        pending = list(checks)
        while pending and not rospy.is_shutdown():
            now = time.time() - start
            for c in list(pending):
                c.try_subscribe()
                if c.passed:
                    rospy.loginfo("check_outputs: %.1f s: %s", now, c.describe())
                    pending.remove(c)
                elif now > c.timeout:
                    pending.remove(c)
            time.sleep(0.1)
        for c in checks:
            rospy.loginfo("check_outputs: %s", c.describe())
        failed = [c.describe() for c in checks if not c.passed]
        self.assertFalse(failed, "outputs missing after their timeouts:\n  " + "\n  ".join(failed))


if __name__ == "__main__":
    strip_placeholder(sys.argv)
    rospy.init_node("check_outputs")
    rostest.rosrun("rfid_launch", "check_outputs", OutputsAppear, sys.argv)
