#!/usr/bin/python3
"""rostest: the autosaved map survives kill -9 at any moment.

The test starts the tag mapper itself (autosave every 0.2 s), feeds it inventories of a growing set of tags,
and kills it with SIGKILL at a random moment, KILLS times; every other kill waits until a save is in progress
(its temporary file exists) and lands inside it. After every kill the map file must be a complete,
valid map (it is the last complete save: saves go through a temporary file, fsync and rename), and the
restarted node must resume every tag of it unchanged (its first published map, before any new input, holds
each saved tag with the same position, covariance and detections). Before one restart a garbage
`<map>.tmp.torn` and a torn copy of the map named like a dead process's temporary file are put next to the
map: the node must ignore both (and remove the dead process's one). Last, with the periodic autosave off, a
clean shutdown (SIGINT) must save the tags sent just before it.
With ~shard_count / ~shard_index (tag_mapper_crash_shard.test) the node is one shard of a site: the same
must hold for its share of the tags, and its file must hold no other shard's tag.
"""
import math
import os
import random
import re
import signal
import subprocess
import sys
import tempfile
import threading
import time
import unittest

import roslib.packages
import rospy
import rostest
import yaml
from rfid_msgs.msg import Inventory, TagMap
from tf2_msgs.msg import TFMessage

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import node_probe  # noqa: E402

KILLS = 6
HEX = re.compile(r"^[0-9A-F]+$")


def epc_hash(epc):
    """FNV-1a 64 of the EPC's characters, as rfid_tag_mapper's EpcHash.h (the shard of a tag)."""
    h = 0xCBF29CE484222325
    for c in epc.encode():
        h = ((h ^ c) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def check_map_file(test, path):
    """The file is a complete, valid tag map; returns {epc: tag}."""
    with open(path) as f:
        text = f.read()
    doc = yaml.safe_load(text)
    test.assertEqual(sorted(doc.keys()), ["frame", "tags"], path)
    tags = {}
    for t in doc["tags"]:
        test.assertEqual(sorted(k for k in t.keys() if k not in ("first_seen", "last_seen")),
                         ["covariance", "detections", "epc", "position"])
        test.assertEqual(epc_hash(t["epc"]) % test.shard_count, test.shard_index, "a tag of another shard: %s" % t)
        test.assertTrue(HEX.match(t["epc"]), t)
        test.assertEqual(len(t["position"]), 3)
        test.assertEqual(len(t["covariance"]), 9)
        test.assertTrue(all(math.isfinite(v) for v in t["position"] + t["covariance"]), t)
        test.assertGreaterEqual(t["detections"], 0)
        test.assertNotIn(t["epc"], tags)
        tags[t["epc"]] = t
    return tags


class CrashTest(unittest.TestCase):
    def setUp(self):
        self.shard_count = rospy.get_param("~shard_count", 1)
        self.shard_index = rospy.get_param("~shard_index", 0)
        self.kills = rospy.get_param("~kills", KILLS)
        self.folder = tempfile.mkdtemp(prefix="rfid_tag_mapper_crash_")
        self.map_file = os.path.join(self.folder, "map.yaml")
        self.lock = threading.Lock()
        self.maps = []  # (arrival time, TagMap)
        rospy.Subscriber("rfid/tag_map", TagMap, self.on_map, queue_size=10)
        tf = node_probe.static_tf()
        self.tf_pub = rospy.Publisher("tf_static", TFMessage, queue_size=1, latch=True)
        self.tf_pub.publish(tf)
        self.pub = rospy.Publisher("rfid/inventory", Inventory, queue_size=100)
        model = os.path.join(roslib.packages.get_pkg_dir("rfid_tag_mapper"), "test", "data", "liu_rostest_model.yaml")
        for k, v in {"model_file": model, "map_file": self.map_file, "autosave_period": 0.2, "publish_rate": 5.0,
                     "dims": "3", "particles": 3000, "resume": True, "shard_count": self.shard_count,
                     "shard_index": self.shard_index}.items():
            rospy.set_param("/rfid_tag_mapper/" + k, v)
        self.binary = roslib.packages.find_node("rfid_tag_mapper", "rfid_tag_mapper")[0]
        self.node = None
        self.starts = 0

    def tearDown(self):
        if self.node is not None and self.node.poll() is None:
            self.node.send_signal(signal.SIGINT)
            self.node.wait(20)

    def on_map(self, msg):
        with self.lock:
            self.maps.append((time.monotonic(), msg))

    def start(self):
        started = time.monotonic()
        self.log_path = os.path.join(self.folder, "node_%d.log" % self.starts)
        self.starts += 1
        with open(self.log_path, "w") as log:
            self.node = subprocess.Popen([self.binary, "__name:=rfid_tag_mapper"], stdout=log, stderr=subprocess.STDOUT)
        return started

    def node_log(self):
        with open(self.log_path) as f:
            return f.read()[-3000:]

    def first_map_after(self, t, timeout=30.0):
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            with self.lock:
                for arrived, m in self.maps:
                    if arrived > t:
                        return m
            self.assertIsNone(self.node.poll(), "the node exited: " + self.node_log())
            time.sleep(0.05)
        self.fail("no map from the restarted node; its log:\n" + self.node_log())

    def test_kill_minus_9_repeatedly(self):
        rng = random.Random(7)
        saved = {}          # the last complete save, read after the previous kill
        dead_pid = None
        epc_count = 10
        kills = 0
        mid_save_kills = 0  # kills that left a torn temporary file (the node was killed inside a save)
        for cycle in range(self.kills + 1):
            if cycle == 2:
                # Garbage next to the map: a torn temporary file of the killed node, and an unrelated one.
                with open(self.map_file) as f:
                    text = f.read()
                torn_dead = "%s.tmp.%d" % (self.map_file, dead_pid)
                with open(torn_dead, "w") as f:
                    f.write(text[: len(text) // 2])
                with open(self.map_file + ".tmp.torn", "w") as f:
                    f.write("frame: map\ntags: [ {epc: \"E2\", position: [1, 2")
            started = self.start()
            first = self.first_map_after(started)
            got = {t.epc: t for t in first.tags}
            for epc, t in saved.items():
                self.assertIn(epc, got, "cycle %d: tag %s of the last save was lost" % (cycle, epc))
                g = got[epc]
                self.assertLess(max(abs(a - b) for a, b in zip(t["position"], (g.position.x, g.position.y, g.position.z))), 1e-6)
                self.assertLess(max(abs(a - b) for a, b in zip(t["covariance"], g.covariance)), 1e-9)
                self.assertEqual(t["detections"], g.detections)
            self.assertEqual(len(got), len(saved), "cycle %d: the resumed map has tags that were not saved" % cycle)
            if cycle == 2:
                self.assertFalse(os.path.exists(torn_dead), "the dead process's temporary file was not removed")
                self.assertTrue(os.path.exists(self.map_file + ".tmp.torn"))
            if cycle == self.kills:
                break
            # Feed it (new tags each cycle), then kill it at a random moment.
            while self.pub.get_num_connections() == 0:
                time.sleep(0.02)
            epc_count += 40  # more tags, longer saves: more kills land inside one
            epcs = ["E2000017221101441890%04X" % i for i in range(epc_count)]
            if cycle == 0:
                # The first kill only once the node maps (its tf and subscriptions are up: on a slow start every
                # round of a short feed was dropped as no_pose and each save held 0 tags, 1 of 4 suites).
                give_up = time.monotonic() + 30.0
                while time.monotonic() < give_up:
                    self.pub.publish(node_probe.inventory(rospy.Time.now(), epcs, 1))
                    with self.lock:
                        if any(len(m.tags) > 0 for _, m in self.maps):
                            break
                    time.sleep(0.02)
            kill_at = time.monotonic() + rng.uniform(0.5, 2.5)
            while time.monotonic() < kill_at:
                self.pub.publish(node_probe.inventory(rospy.Time.now(), epcs, 1))
                time.sleep(0.02)
            if cycle % 2 == 1:
                # Every other kill waits for a save in progress (its temporary file exists) and lands in it.
                tmp = os.path.basename(self.map_file) + ".tmp.%d" % self.node.pid
                give_up = time.monotonic() + 3.0
                while tmp not in os.listdir(self.folder) and time.monotonic() < give_up:
                    time.sleep(0.0005)
            dead_pid = self.node.pid
            self.node.send_signal(signal.SIGKILL)
            self.node.wait(10)
            self.assertEqual(self.node.returncode, -signal.SIGKILL)
            kills += 1
            self.assertTrue(os.path.exists(self.map_file), "cycle %d: no map file after the kill" % cycle)
            before = saved
            saved = check_map_file(self, self.map_file)
            self.assertTrue(set(before) <= set(saved), "cycle %d: a saved tag vanished from the file" % cycle)
            torn = [f for f in os.listdir(self.folder) if ".tmp." in f and not f.endswith(".torn")]
            mid_save_kills += bool(torn)
            print("kill %d after %.2f s: %d tags in the last save, temporary files left: %s" %
                  (kills, time.monotonic() - started, len(saved), torn or "none"))
        print("%d kills, %d of them inside a save" % (kills, mid_save_kills))
        self.assertEqual(kills, self.kills)
        self.assertGreater(len(saved), 10)

        # A clean shutdown saves once more, after the rounds still queued: with no periodic autosave in the
        # run, new tags sent just before SIGINT must be in the file.
        self.node.send_signal(signal.SIGINT)
        self.node.wait(20)
        rospy.set_param("/rfid_tag_mapper/autosave_period", 3600.0)
        self.first_map_after(self.start())
        while self.pub.get_num_connections() == 0:
            time.sleep(0.02)
        new = ["E2000017221101441891%04X" % i for i in range(20)]
        mine = [e for e in new if epc_hash(e) % self.shard_count == self.shard_index]
        self.assertGreater(len(mine), 0)
        for _ in range(25):
            self.pub.publish(node_probe.inventory(rospy.Time.now(), new, 1))
            time.sleep(0.02)
        time.sleep(0.3)
        self.node.send_signal(signal.SIGINT)
        self.assertEqual(self.node.wait(30), 0, self.node_log())
        final = check_map_file(self, self.map_file)
        self.assertTrue(set(saved) <= set(final))
        self.assertTrue(set(mine) <= set(final), "the final save lacks the last tags: " + self.node_log())


if __name__ == "__main__":
    rospy.init_node("crash_test")
    rostest.rosrun("rfid_tag_mapper", "crash_test", CrashTest, sys.argv)
