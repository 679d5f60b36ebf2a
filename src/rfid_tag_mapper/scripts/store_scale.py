#!/usr/bin/env python3
"""Summarises store_scale.sh's runs: reads per second of the route, CPU time per read, real-time factor on
one core, memory per tag, and the shards' CPU against one process, with the model for N > 2:
  CPU of a shard = a * (reads of the whole round stream) + b * (detections it owns)
(every shard sees every read and moves the antenna tracks; only its own tags cost filter updates). a is
measured by the run as shard 0 of 1000 (it owns ~0.1 % of the tags: nearly all its CPU is the per-read
cost), b from the single run. Usage: store_scale.py <out-dir>
"""
import glob
import os
import re
import sys


def stats(path):
    line = open(path).read().strip().splitlines()[-1]
    return {k: float(v) for k, v in (kv.split("=") for kv in line.split())}


def info(path):
    text = open(path).read()
    def num(key):
        m = re.search(r"^\s*%s:\s*([0-9.eE+-]+)" % key, text, re.M)
        return float(m.group(1)) if m else float("nan")
    return text, num


def main():
    out = sys.argv[1]
    single = stats(os.path.join(out, "single.stats"))
    bag_info = glob.glob(os.path.join(out, "*.bag.info.yaml"))[0]
    _, num = info(bag_info)
    duration = num("end") - num("start")
    reads = single["reads"]
    print("route: %.0f s simulated, %d rounds, %d reads = %.0f reads/s" % (duration, single["rounds"], reads, reads / duration))
    cpu = single["mapping_cpu_s"]
    print("one process: %d tags, %.1f s CPU = %.1f us per read; real-time factor on one core %.3f "
          "(CPU s per s of route; < 1 keeps up)" % (single["tags"], cpu, 1e6 * cpu / reads, cpu / duration))
    print("  detections applied %d, non-detections %d" % (single["detections"], single["misses"]))
    print("  peak RSS %.1f MB, particle memory %.1f MB: %.0f B RSS per tag, %.0f B particles per tag"
          % (single["peak_rss_kb"] / 1024, single["particle_bytes"] / 2**20, 1024 * single["peak_rss_kb"] / single["tags"],
             single["particle_bytes"] / single["tags"]))
    rows = [(reads, single["detections"], cpu)]
    shard_runs = {}
    for path in sorted(glob.glob(os.path.join(out, "shards*_*.stats"))):
        m = re.match(r"shards(\d+)_(\d+)\.stats", os.path.basename(path))
        if not m or not open(path).read().strip():
            continue  # a run still going
        s = stats(path)
        shard_runs.setdefault(int(m.group(1)), []).append(s)
        rows.append((s["reads"], s["detections"], s["mapping_cpu_s"]))
    overhead = stats(os.path.join(out, "overhead_1000.stats"))
    a = overhead["mapping_cpu_s"] / overhead["reads"]
    b = (cpu - a * reads) / single["detections"]
    print("model: CPU = %.2f us per read of the stream + %.2f us per owned detection" % (1e6 * a, 1e6 * b))
    for n, runs in sorted(shard_runs.items()):
        worst = max(s["mapping_cpu_s"] for s in runs)
        speedup = cpu / worst
        print("%d shards: tags %s, CPU per shard %s s; throughput (one process's CPU / slowest shard's) %.2fx = %.2f N"
              % (n, "+".join("%d" % s["tags"] for s in runs), " / ".join("%.1f" % s["mapping_cpu_s"] for s in runs),
                 speedup, speedup / n))
    D = single["detections"]
    for n in (1, 2, 4, 8, 16):
        shard = a * reads + b * D / n
        print("model N=%d: CPU per shard %.1f s, throughput %.2fx = %.2f N" % (n, shard, (a * reads + b * D) / shard,
                                                                               (a * reads + b * D) / shard / n))


if __name__ == "__main__":
    main()
