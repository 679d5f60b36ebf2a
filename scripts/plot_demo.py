#!/usr/bin/python3
"""Plots of the demo's results: the tag map against the world, the trajectory against truth and odometry,
and the floor estimators' error CDFs. Usage: plot_demo.py <demo-out-dir>"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import yaml  # noqa: E402


def read_tum(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            v = [float(x) for x in line.split()]
            rows.append(v)
    return rows


def plot_map(out, map_path, world_path):
    world = yaml.safe_load(open(world_path))
    est = yaml.safe_load(open(map_path))
    truth = {t["epc"]: t["position"] for t in world["tags"]}
    fig, ax = plt.subplots(figsize=(8, 6))
    ax.scatter([p[0] for p in truth.values()], [p[1] for p in truth.values()], marker="x", c="k",
               label="true tag positions")
    first = True
    for t in est.get("tags", []):
        p = t["position"]
        ax.scatter(p[0], p[1], c="tab:red", s=14, label="estimates" if first else None)
        if t["epc"] in truth:
            q = truth[t["epc"]]
            ax.plot([p[0], q[0]], [p[1], q[1]], c="tab:red", lw=0.6)
        first = False
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title("Tag map (3D combined model, both antennas, KLD, negative information)")
    ax.legend(loc="best")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "tag_map.png"), dpi=110)


def aligned_xy(path, alignment_path):
    """The trajectory moved by the rigid 2D transform that evaluate_trajectory found (written by demo.py)."""
    r = read_tum(path)
    if alignment_path is None:
        return [v[1] for v in r], [v[2] for v in r]
    a = json.load(open(alignment_path))
    c, s = math.cos(a["rotation"]), math.sin(a["rotation"])
    tx, ty = a["translation"]
    return ([c * v[1] - s * v[2] + tx for v in r], [s * v[1] + c * v[2] + ty for v in r])


def plot_trajectory(out, loops):
    """One panel per office loop: truth, and odometry and the filter each aligned to the truth."""
    fig, axes = plt.subplots(1, len(loops), figsize=(7 * len(loops), 5.5))
    for ax, loop in zip(axes, loops):
        truth = os.path.join(out, "data", f"vorst_office_{loop}_s1.bag.truth.tum")
        for kind, label, color in (("truth", "ground truth", "k"), ("odom", "odometry", "tab:orange"),
                                   ("pf", "RFID fingerprint PF", "tab:blue")):
            path = truth if kind == "truth" else os.path.join(out, "trajectory", f"{loop}.{kind}.tum")
            alignment = None if kind == "truth" else path.replace(".tum", ".alignment.json")
            xs, ys = aligned_xy(path, alignment)
            ax.plot(xs, ys, "-", color=color, lw=1.2,
                    label=label + ("" if kind == "truth" else " (aligned to the truth)"))
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_title(f"Office {loop}: odometry and RFID fingerprints only")
        ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "trajectory.png"), dpi=100)


def plot_floor_cdfs(out, prefix):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for est in ("mcpf", "qekf", "qefir"):
        xs, fs = [], []
        with open(f"{prefix}.{est}.cdf.csv") as f:
            for row in csv.DictReader(f):
                if row["quantity"] == "position_m":
                    xs.append(float(row["error"]) * 1000.0)
                    fs.append(float(row["fraction"]))
        ax.plot(xs, fs, label=est.upper())
    ax.set_xlabel("position error (mm)")
    ax.set_ylabel("fraction of time")
    ax.set_title("Floor grid localization: position error CDF (square path, 5° transverse)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "floor_cdf.png"), dpi=110)


def main():
    out = sys.argv[1]
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    worlds = os.path.join(root, "src", "rfid_sim_reader", "worlds")
    plot_map(out, os.path.join(out, "tag_mapping", "map_3d_combined.yaml"), os.path.join(worlds, "liu_lab.yaml"))
    # loop01 returns to the start only once, at a right angle; loop05 passes the same places again.
    plot_trajectory(out, ["loop01", "loop05"])
    plot_floor_cdfs(out, os.path.join(out, "floor", "square_cw5"))
    print(f"plots: {out}/tag_map.png, trajectory.png, floor_cdf.png")


if __name__ == "__main__":
    main()
