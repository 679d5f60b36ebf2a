#!/usr/bin/python3
"""rostest node: every check in ~checks must see a message on its topic that satisfies its condition before
its timeout (wall-clock seconds from the test's start).

~checks: list of {topic, condition (a Python expression of the message m, default "True"), timeout (30)}.
Example: {topic: /rfid/tag_map, condition: "len(m.tags) >= 5", timeout: 40}
The failure message names the topic, the condition and the last message's value of it.
Started by launch-prefix (launch/ is no ROS package): the placeholder executable path in argv is dropped.
"""
import math  # noqa: F401  (available to conditions)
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


class Check(object):
    def __init__(self, spec):
        self.topic = spec["topic"]
        self.condition = spec.get("condition", "True")
        self.timeout = float(spec.get("timeout", 30.0))
        self.code = compile(self.condition, self.topic, "eval")
        self.messages = 0
        self.passed = False
        self.last_error = None
        self.subscriber = None
        self.lock = threading.Lock()

    def try_subscribe(self):
        if self.subscriber is not None:
            return
        cls, _, _ = rostopic.get_topic_class(self.topic, blocking=False)
        if cls is not None:
            self.subscriber = rospy.Subscriber(self.topic, cls, self.callback, queue_size=5)

    def callback(self, m):
        with self.lock:
            self.messages += 1
            if self.passed:
                return
            try:
                self.passed = bool(eval(self.code, {"math": math}, {"m": m}))
                self.last_error = None if self.passed else "condition false"
            except Exception as e:  # a condition on a field the message lacks is a failure, with its reason
                self.last_error = "%s: %s" % (type(e).__name__, e)

    def describe(self):
        return "%s [%s]: %d messages, %s" % (self.topic, self.condition, self.messages,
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
