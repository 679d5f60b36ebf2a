#!/usr/bin/python3
"""Runs the trajectory filter over sets of runs x filter seeds x settings and compares each of its three
estimates (most likely particle, weighted mean, smoothed) with odometry alone.

Used for issue 18 (the filter off its training site): every setting is compared on the runs it is given;
which runs tune and which are reported is the caller's choice (see doc/RESULTS.md). Writes one JSON per
call with every run's residual and final deviation, and prints per setting and estimate: mean residual,
ratio to odometry, worst loop's ratio (averaged over its seeds), final deviation and its ratio.

  transfer_study.py --bags 'results/x/office_loop*_s3.bag' --model m.yaml --seeds 10 \
      --setting 'equ:--similarity equ' --setting 'tagj:--similarity tag_jaccard' --out results/x/study.json
"""
import argparse
import glob
import json
import os
import statistics
import sys
from multiprocessing import Pool

from reproduce_vorst import sh  # runs a command, exits with its stderr on failure

PKG = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ROOT = os.path.dirname(os.path.dirname(PKG))
ESTIMATES = ["best", "mean", "smoothed"]


def run_one(job):
    devel, bag, model, prefix, flags, seed = job
    est = os.path.join(devel, "lib/rfid_trajectory_pf/estimate_trajectory")
    ev = os.path.join(devel, "lib/rfid_trajectory_pf/evaluate_trajectory")
    sh([est, "--bag", bag, "--model", model, "--out", prefix + ".tum", "--estimates-out", prefix,
        "--odometry-out", prefix + ".odom.tum", "--stats-out", prefix + ".stats.json", "--seed", str(seed),
        "--quiet"] + flags)
    truth = bag + ".truth.tum"
    out = {"bag": os.path.basename(bag), "seed": seed, "stats": json.load(open(prefix + ".stats.json"))}
    for name in ESTIMATES + ["odom"]:
        out[name] = json.loads(sh([ev, "--estimate", prefix + "." + name + ".tum", "--truth", truth, "--json"]))
    return out


def summarize(runs):
    """Per estimate: mean residual, odometry's, ratio, worst per-bag ratio, final deviation and ratio."""
    bags = sorted({r["bag"] for r in runs})
    odo = statistics.mean(r["odom"]["mean_error"] for r in runs)
    odo_final = statistics.mean(r["odom"]["final_deviation"] for r in runs)
    rows = {}
    for e in ESTIMATES:
        res = statistics.mean(r[e]["mean_error"] for r in runs)
        fin = statistics.mean(r[e]["final_deviation"] for r in runs)
        per_bag = {}
        for b in bags:
            rb = [r for r in runs if r["bag"] == b]
            per_bag[b] = statistics.mean(r[e]["mean_error"] for r in rb) / statistics.mean(
                r["odom"]["mean_error"] for r in rb)
        worst = max(per_bag, key=per_bag.get)
        rows[e] = {"residual": res, "odometry": odo, "ratio": res / odo, "worst_bag": worst,
                   "worst_ratio": per_bag[worst], "bags_worse_5pct": sum(v > 1.05 for v in per_bag.values()),
                   "final": fin, "odometry_final": odo_final, "final_ratio": fin / odo_final, "per_bag": per_bag}
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--devel", default=os.environ.get("RFID_DEVEL_DIR", os.path.join(ROOT, "devel")))
    ap.add_argument("--bags", required=True, help="glob (or comma-separated globs) of run bags with .truth.tum")
    ap.add_argument("--model", required=True)
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--first-seed", type=int, default=1)
    ap.add_argument("--setting", action="append", required=True, help="label:flags (flags split on spaces)")
    ap.add_argument("--out", required=True, help="JSON with every run; per-run files go next to it")
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    bags = sorted(b for g in args.bags.split(",") for b in glob.glob(g))
    if not bags:
        sys.exit("no bags match " + args.bags)
    work = os.path.splitext(args.out)[0] + "_runs"
    os.makedirs(work, exist_ok=True)
    jobs, keys = [], []
    for setting in args.setting:
        label, _, flags = setting.partition(":")
        for bag in bags:
            for seed in range(args.first_seed, args.first_seed + args.seeds):
                prefix = os.path.join(work, "%s_%s_seed%d" % (label, os.path.basename(bag)[:-4], seed))
                jobs.append((args.devel, bag, args.model, prefix, flags.split(), seed))
                keys.append(label)
    with Pool(args.jobs) as pool:
        results = pool.map(run_one, jobs)
    by_label = {}
    for label, r in zip(keys, results):
        by_label.setdefault(label, []).append(r)
    summary = {label: summarize(runs) for label, runs in by_label.items()}
    json.dump({"bags": bags, "seeds": args.seeds, "settings": args.setting, "summary": summary, "runs": by_label},
              open(args.out, "w"), indent=1)
    print("%-14s %-9s %8s %8s %6s %9s %5s %8s %8s %6s" % ("setting", "estimate", "residual", "odometry", "ratio",
                                                       "worst", ">5%", "final", "odo fin", "ratio"))
    for label, rows in summary.items():
        for e, r in rows.items():
            print("%-14s %-9s %8.3f %8.3f %6.2f %9.2f %5d %8.3f %8.3f %6.2f" % (
                label, e, r["residual"], r["odometry"], r["ratio"], r["worst_ratio"], r["bags_worse_5pct"],
                r["final"], r["odometry_final"], r["final_ratio"]))


if __name__ == "__main__":
    main()
