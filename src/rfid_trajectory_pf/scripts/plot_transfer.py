#!/usr/bin/python3
"""Per-loop bar plot of transfer_study.py results: mean residual over the filter seeds of odometry alone,
the paper's method (EQU, most likely particle) and the defaults (smoothed estimate), one panel per JSON.

  plot_transfer.py --json results/traj18/report_office.json,results/traj18/report_office2.json \
      --titles 'office (13 loops)|second office (8 loops)' --out doc/issue18_transfer.png
"""
import argparse
import json
import statistics

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def per_loop(runs, estimate):
    bags = sorted({r["bag"] for r in runs})
    return bags, [statistics.mean(r[estimate]["mean_error"] for r in runs if r["bag"] == b) for b in bags]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--json", required=True, help="comma-separated transfer_study.py outputs")
    ap.add_argument("--titles", required=True, help="panel titles separated by |")
    ap.add_argument("--paper", default="paper", help="setting label of the paper's method")
    ap.add_argument("--new", default="defaults", help="setting label of the new defaults")
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    files, titles = args.json.split(","), args.titles.split("|")
    fig, axes = plt.subplots(len(files), 1, figsize=(10, 3.4 * len(files)), squeeze=False)
    for ax, path, title in zip(axes[:, 0], files, titles):
        d = json.load(open(path))
        bags, odo = per_loop(d["runs"][args.new], "odom")
        _, paper = per_loop(d["runs"][args.paper], "best")
        _, new = per_loop(d["runs"][args.new], "smoothed")
        x = range(len(bags))
        w = 0.27
        ax.bar([i - w for i in x], odo, w, label="odometry", color="0.6")
        ax.bar(list(x), paper, w, label="paper (EQU, best particle)", color="tab:orange")
        ax.bar([i + w for i in x], new, w, label="defaults (EQU, learned motion noise, ESS guard, smoothed)", color="tab:blue")
        ax.set_xticks(list(x))
        ax.set_xticklabels([b.split("_")[1].replace("loop", "") for b in bags])
        s = d["summary"]
        ax.set_title("%s: mean residual odometry %.2f m, paper %.2f m, defaults %.2f m (%d seeds)" % (
            title, s[args.new]["smoothed"]["odometry"], s[args.paper]["best"]["residual"],
            s[args.new]["smoothed"]["residual"], d["seeds"]))
        ax.set_ylabel("mean residual (m)")
        ax.set_xlabel("loop")
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=90)
    print("wrote " + args.out)


if __name__ == "__main__":
    main()
