#!/bin/bash
# Issue 20, live: launch/sim_store_mapping.launch (STORE_SCENARIO, default store_inventory_10min, at
# STORE_SPEED times real time, default 1; STORE_OBSERVATION rss | phase | rss+phase and STORE_PHASE_MODEL a
# learned phase residual model, default the config's) with `shards` mappers for SECONDS wall seconds; then per shard
# node its CPU seconds (from /proc, all threads) per wall second, its peak resident memory (VmHWM), its
# dropped_queue_overflow and rounds processed (from /diagnostics), and the rate of the merged
# /rfid/tag_map. Usage: store_live.sh [shards] [seconds] [out-dir]   (outside the CI suite)
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
root="$(cd "$here/../.." && pwd)"
source "$root/scripts/env.sh"
rfid_source_devel
shards="${1:-1}"; seconds="${2:-120}"; out="${3:-$root/results/store_live}"
mkdir -p "$out"
[ -f "$root/src/rfid_sim_reader/worlds/store.yaml" ] || /usr/bin/python3 "$root/src/rfid_sim_reader/scripts/make_worlds.py" store
port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://localhost:$port ROS_HOSTNAME=localhost
roslaunch -p "$port" "$root/launch/sim_store_mapping.launch" shards:="$shards" \
  scenario:="${STORE_SCENARIO:-store_inventory_10min}" speed:="${STORE_SPEED:-1}" \
  observation:="${STORE_OBSERVATION:-}" phase_model_file:="${STORE_PHASE_MODEL:-}" \
  > "$out/roslaunch_$shards.log" 2>&1 &
launch_pid=$!
trap 'kill -INT $launch_pid 2>/dev/null || true; wait $launch_pid 2>/dev/null || true' EXIT
sleep 15  # nodes up, world loaded
/usr/bin/python3 - "$shards" "$seconds" <<'PY' | tee "$out/live_$shards.txt"
import os, sys, time, rospy, rosnode, rosgraph, xmlrpc.client
from rfid_msgs.msg import TagMap
from diagnostic_msgs.msg import DiagnosticArray
shards, seconds = int(sys.argv[1]), float(sys.argv[2])
rospy.init_node("store_live_probe", anonymous=True)
stamps, diag = [], {}
rospy.Subscriber("/rfid/tag_map", TagMap, lambda m: stamps.append((time.time(), len(m.tags))), queue_size=5)
def on_diag(msg):
    for s in msg.status:
        diag[s.name] = {kv.key: kv.value for kv in s.values}
rospy.Subscriber("/diagnostics", DiagnosticArray, on_diag, queue_size=50)
# The load the mappers get: reads per wall second, and the tags read in the last 2 s of stamps (visible).
from rfid_msgs.msg import Inventory
inv = {"reads": 0, "visible": [], "seen": {}}
def on_inventory(msg):
    inv["reads"] += len(msg.reads)
    t = msg.header.stamp.to_sec()
    for r in msg.reads:
        inv["seen"][r.epc] = t
    inv["visible"].append(sum(1 for v in inv["seen"].values() if v >= t - 2.0))
    if len(inv["seen"]) > 5000:
        inv["seen"] = {k: v for k, v in inv["seen"].items() if v >= t - 2.0}
rospy.Subscriber("/rfid/inventory", Inventory, on_inventory, queue_size=200)
def pid(name):
    uri = rosnode.get_api_uri(rosgraph.Master("/probe"), name, skip_cache=True)
    return xmlrpc.client.ServerProxy(uri).getPid("/probe")[2]
def peak_rss_mb(p):
    for line in open("/proc/%d/status" % p):
        if line.startswith("VmHWM:"):
            return int(line.split()[1]) / 1024.0
    return float("nan")
def cpu(p):
    f = open("/proc/%d/stat" % p).read().rsplit(")", 1)[1].split()
    return (int(f[11]) + int(f[12])) / os.sysconf("SC_CLK_TCK")
pids = {i: pid("/rfid_tag_mapper_shard_%d" % i) for i in range(shards)}
c0 = {i: cpu(p) for i, p in pids.items()}
t0 = time.time()
r0, v0 = inv["reads"], len(inv["visible"])
time.sleep(seconds)
wall = time.time() - t0
vis = inv["visible"][v0:]
print("input reads_per_wall_s=%.1f visible_tags_2s_mean=%.1f visible_tags_2s_max=%d" %
      ((inv["reads"] - r0) / wall, sum(vis) / max(len(vis), 1), max(vis) if vis else 0))
maps = [s for s in stamps if s[0] >= t0]
print("shards=%d wall_s=%.0f merged_maps=%d merged_map_rate_hz=%.2f merged_tags_last=%d" %
      (shards, wall, len(maps), len(maps) / wall, maps[-1][1] if maps else 0))
for i, p in pids.items():
    d = next((v for k, v in diag.items() if k.startswith("rfid_tag_mapper_shard_%d:" % i)), {})
    print("shard=%d cpu_per_wall_s=%.3f peak_rss_mb=%.1f rounds_processed=%s reads_processed=%s queue_overflow=%s queue_length=%s tags=%s" %
          (i, (cpu(p) - c0[i]) / wall, peak_rss_mb(p), d.get("rounds_processed"), d.get("reads_processed"),
           d.get("dropped_queue_overflow"), d.get("queue_length"), d.get("tags")))
PY
