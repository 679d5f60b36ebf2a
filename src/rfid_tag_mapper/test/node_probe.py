"""Helpers shared by the tag mapper's Python rostests: the node's pid (from its XML-RPC API, as rosnode
does), its resident memory from /proc, the tag mapper's /diagnostics values, inventory messages, and the
static tf of the two test antennas."""
import math
import os
import xmlrpc.client

import rosgraph
import rosnode
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import TransformStamped
from tf2_msgs.msg import TFMessage
from rfid_msgs.msg import Inventory, TagRead


def node_pid(name):
    """pid of the ROS node `name` (asks the node itself through its XML-RPC URI)."""
    uri = rosnode.get_api_uri(rosgraph.Master("/node_probe"), name, skip_cache=True)
    if not uri:
        return None
    code, _, pid = xmlrpc.client.ServerProxy(uri).getPid("/node_probe")
    return pid if code == 1 else None


def rss_bytes(pid):
    """Resident set size (VmRSS) of a process in bytes."""
    with open("/proc/%d/status" % pid) as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) * 1024
    raise RuntimeError("no VmRSS for pid %d" % pid)


def sanitized(pid):
    """True if the process runs with AddressSanitizer (its quarantine and shadow memory make RSS meaningless)."""
    with open("/proc/%d/maps" % pid) as f:
        return "libasan" in f.read()


def mapper_status(msg, node="rfid_tag_mapper"):
    """The key/value pairs of the tag mapper's status in a DiagnosticArray, or None if not in it."""
    for s in msg.status:
        if s.name.endswith("tag mapper") and node in s.name:
            return {kv.key: kv.value for kv in s.values}
    return None


def mapper_status_level(msg, node="rfid_tag_mapper"):
    """(key/value pairs, level) of the tag mapper's status in a DiagnosticArray, or (None, None)."""
    for s in msg.status:
        if s.name.endswith("tag mapper") and node in s.name:
            return {kv.key: kv.value for kv in s.values}, s.level
    return None, None


def inventory(stamp, epcs, reads_per_tag, antennas=("rfid_antenna_top", "rfid_antenna_bottom"), rssi=-60.0):
    """One inventory round: every EPC read `reads_per_tag` times by every antenna."""
    m = Inventory()
    m.header.stamp = stamp
    m.header.frame_id = "base_link"
    m.reader = "load_test"
    m.antennas = list(antennas)
    m.tx_power = float("nan")
    for epc in epcs:
        for a in antennas:
            for _ in range(reads_per_tag):
                r = TagRead()
                r.epc = epc
                r.antenna = a
                r.rssi = rssi
                r.phase = float("nan")
                m.reads.append(r)
    return m


def static_tf():
    """/tf_static for the test antennas: rfid_antenna_top at 1.5 m and rfid_antenna_bottom at 0.5 m above the
    map origin, facing +x (the stereo pair the test model describes)."""
    msg = TFMessage()
    for name, z in (("rfid_antenna_top", 1.5), ("rfid_antenna_bottom", 0.5)):
        t = TransformStamped()
        t.header.frame_id = "map"
        t.child_frame_id = name
        t.transform.translation.z = z
        t.transform.rotation.w = 1.0
        msg.transforms.append(t)
    return msg
