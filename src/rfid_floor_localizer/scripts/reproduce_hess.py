#!/usr/bin/python3
"""Figures and table of the Heß & Röhrig reproduction from the outputs of reproduce_hess.sh.

Fig. 4: trajectories of the three estimators against the truth on the Heß scenario (seed 1), with the
detected tags drawn as their detection circles. Fig. 5: CDFs of the position and heading errors (all seeds
pooled). Fig. 6: QEFIR error against the horizon N. Table: median / 95th percentile per scenario and
estimator, plus dead reckoning from the global localization as the reference; written into RESULTS.md
between the markers <!-- hess:begin --> and <!-- hess:end -->.
"""
import argparse
import json
import math
import os
import re

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import rosbag  # noqa: E402
import yaml  # noqa: E402

ESTIMATORS = ["mcpf", "qekf", "qefir"]
COLORS = {"mcpf": "#c2185b", "qekf": "#2e7d32", "qefir": "#1565c0", "odometry": "#9e9e9e", "truth": "black"}
LABELS = {"mcpf": "MCPF", "qekf": "QEKF", "qefir": "QEFIR", "odometry": "odometry (from global loc.)"}
RADIUS = 0.1


def read_tum(path):
    data = np.loadtxt(path, comments="#", ndmin=2)
    t, x, y = data[:, 0], data[:, 1], data[:, 2]
    qz, qw = data[:, 6], data[:, 7]
    qx, qy = data[:, 4], data[:, 5]
    yaw = np.arctan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz))
    return t, x, y, yaw


def read_series(path):
    d = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return d[:, 1], d[:, 2]  # position m, heading deg


def wrap(a):
    return (a + np.pi) % (2 * np.pi) - np.pi


def odometry_errors(bag_path, truth_path, start_pose_path):
    """Dead reckoning anchored at the global localization (the estimators' common start)."""
    ts, xs, ys, yaws = [], [], [], []
    with rosbag.Bag(bag_path) as bag:
        for _, m, _ in bag.read_messages(topics=["/odom"]):
            q = m.pose.pose.orientation
            ts.append(m.header.stamp.to_sec())
            xs.append(m.pose.pose.position.x)
            ys.append(m.pose.pose.position.y)
            yaws.append(math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z)))
    ts, xs, ys, yaws = map(np.array, (ts, xs, ys, yaws))
    t0, x0, y0, yaw0 = (a[0] for a in read_tum(start_pose_path))
    i0 = int(np.argmin(np.abs(ts - t0)))
    rot = yaw0 - yaws[i0]
    c, s = math.cos(rot), math.sin(rot)
    dx, dy = xs[i0:] - xs[i0], ys[i0:] - ys[i0]
    ox, oy, oyaw = x0 + c * dx - s * dy, y0 + s * dx + c * dy, yaws[i0:] + rot
    tt, tx, ty, tyaw = read_tum(truth_path)
    ot = ts[i0:]
    gx, gy = np.interp(ot, tt, tx), np.interp(ot, tt, ty)
    gyaw = np.interp(ot, tt, np.unwrap(tyaw))
    return np.hypot(ox - gx, oy - gy), np.degrees(np.abs(wrap(oyaw - gyaw))), (ox, oy)


def detected_tags(bag_path, world):
    seen = []
    with rosbag.Bag(bag_path) as bag:
        for _, m, _ in bag.read_messages(topics=["/rfid/floor_reads"]):
            for r in m.reads:
                if r.epc in world and r.epc not in seen:
                    seen.append(r.epc)
    return [world[e] for e in seen]


def pct(v, q):
    return float(np.percentile(v, q)) if len(v) else float("nan")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--results", required=True)
    ap.add_argument("--doc", required=True)
    ap.add_argument("--seeds", type=int, required=True)
    ap.add_argument("--scenarios", nargs="+", required=True)
    ap.add_argument("--horizons", nargs="+", type=int, required=True)
    ap.add_argument("--world", required=True)
    ap.add_argument("--calibrations", default="", help="folder of calibrate_floor's calibration_s<seed>.yaml the runs loaded "
                    "(none there: the shipped defaults)")
    a = ap.parse_args()
    with open(a.world) as f:
        world = {t["epc"]: t["position"][:2] for t in yaml.safe_load(f)["tags"]}
    hess = a.scenarios[0]
    seeds = range(1, a.seeds + 1)

    # Errors pooled over seeds, and per-run means for the run-by-run comparison.
    pooled = {}
    per_run = {}
    for sc in a.scenarios:
        for e in ESTIMATORS + ["odometry"]:
            pooled[(sc, e)] = ([], [])
        for seed in seeds:
            base = os.path.join(a.results, f"{sc}_s{seed}")
            for e in ESTIMATORS:
                p, h = read_series(f"{base}.{e}.series.csv")
                pooled[(sc, e)][0].append(p)
                pooled[(sc, e)][1].append(h)
                per_run[(sc, seed, e)] = float(np.mean(p))
            op, oh, _ = odometry_errors(f"{base}.bag", f"{base}.bag.truth.tum", f"{base}.qekf.tum")
            pooled[(sc, "odometry")][0].append(op)
            pooled[(sc, "odometry")][1].append(oh)
            per_run[(sc, seed, "odometry")] = float(np.mean(op))
    for k, (p, h) in pooled.items():
        pooled[k] = (np.concatenate(p), np.concatenate(h))

    # Fig. 4: trajectories, Heß scenario, seed 1.
    base = os.path.join(a.results, f"{hess}_s1")
    fig, ax = plt.subplots(figsize=(7, 7))
    tags = np.array(list(world.values()))
    ax.plot(tags[:, 0], tags[:, 1], ".", color="#dddddd", ms=3, zorder=0)
    for (x, y) in detected_tags(f"{base}.bag", world):
        ax.add_patch(plt.Circle((x, y), RADIUS, fill=False, color="black", lw=0.6))
    t, x, y, _ = read_tum(f"{base}.bag.truth.tum")
    ax.plot(x, y, color="black", lw=1.2, label="truth")
    _, _, (ox, oy) = odometry_errors(f"{base}.bag", f"{base}.bag.truth.tum", f"{base}.qekf.tum")
    ax.plot(ox, oy, color=COLORS["odometry"], lw=1, ls="--", label=LABELS["odometry"])
    for e in ESTIMATORS:
        _, x, y, _ = read_tum(f"{base}.{e}.tum")
        ax.plot(x, y, color=COLORS[e], lw=1, label=LABELS[e])
    ax.plot(x[0], y[0], "o", color="black", ms=5)
    ax.set_aspect("equal")
    ax.set_xlim(1.3, 6.7)
    ax.set_ylim(0.9, 6.1)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title("Heß scenario (square, clockwise, 5° to the grid), seed 1\n"
                 "circles: detected tags (R = 100 mm); dot: start of estimation")
    ax.legend(loc="center", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.doc, "hess_trajectories.png"), dpi=120)
    plt.close(fig)

    # Fig. 5: CDFs on the Heß scenario, all seeds pooled.
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for e in ESTIMATORS + ["odometry"]:
        p, h = pooled[(hess, e)]
        for ax, v, scale in ((axes[0], p, 1000.0), (axes[1], h, 1.0)):
            v = np.sort(v) * scale
            ax.plot(v, np.arange(1, len(v) + 1) / len(v), color=COLORS[e], label=LABELS[e],
                    ls="--" if e == "odometry" else "-")
    axes[0].set_xlabel("position error (mm)")
    axes[1].set_xlabel("heading error (deg)")
    axes[0].set_xlim(0, 250)
    axes[1].set_xlim(0, 10)
    for ax in axes:
        ax.set_ylabel("CDF")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="lower right")
    fig.suptitle(f"Heß scenario, {a.seeds} seeds pooled")
    fig.tight_layout()
    fig.savefig(os.path.join(a.doc, "hess_error_cdf.png"), dpi=120)
    plt.close(fig)

    # Fig. 6: QEFIR horizon sweep.
    sweep = {n: [] for n in a.horizons}
    for seed in seeds:
        for n in a.horizons:
            with open(os.path.join(a.results, f"{hess}_s{seed}.N{n}.qefir.json")) as f:
                sweep[n].append(json.load(f)["position_m"])
    ns = np.array(a.horizons)
    mean = np.array([np.mean([r["mean"] for r in sweep[n]]) for n in ns]) * 1000
    median = np.array([np.mean([r["median"] for r in sweep[n]]) for n in ns]) * 1000
    p95 = np.array([np.mean([r["p95"] for r in sweep[n]]) for n in ns]) * 1000
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.semilogx(ns, mean, "o-", color=COLORS["qefir"], label="mean")
    ax.semilogx(ns, median, "s--", color=COLORS["qefir"], label="median")
    ax.semilogx(ns, p95, "^:", color=COLORS["qefir"], label="95th percentile")
    ax.set_xticks(ns)
    ax.set_xticklabels([str(n) for n in ns])
    ax.set_xlabel("horizon N (odometry steps, 100 Hz)")
    ax.set_ylabel("position error (mm), mean over seeds")
    ax.set_title(f"QEFIR horizon, Heß scenario, {a.seeds} seeds")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.doc, "hess_horizon_sweep.png"), dpi=120)
    plt.close(fig)

    # Table.
    lines = [f"Simulator scenarios, {a.seeds} seeds each, errors pooled over all poses after the global "
             "localization (100 Hz). Position in mm, heading in degrees. \"QEFIR < QEKF\" counts the runs whose "
             "mean position error is lower with the QEFIR.", "",
             "| scenario | estimator | position median | position p95 | heading median | heading p95 |",
             "|---|---|---|---|---|---|"]
    cal_files = [os.path.join(a.calibrations, f"calibration_s{seed}.yaml") for seed in seeds] if a.calibrations else []
    if cal_files and all(os.path.exists(f) for f in cal_files):
        head = ["Estimators' noise: fitted by `calibrate_floor` to each robot's calibration drive (simulator seed s = "
                "robot s: `navifloor_calibration_drive` with seed s, a run of its own; odometry and polls only), loaded "
                "on top of the shipped defaults. Fitted values per robot (α rows: the factor on the default row; "
                "\"≤\" = the drive only bounds it, its 95 % bound is used):", "",
                "| robot (seed) | detection radius | detection probability | latency | α row x | α row y | α row θ |",
                "|---|---|---|---|---|---|---|"]
        for seed, f in zip(seeds, cal_files):
            v, src = {}, {}
            for line in open(f):
                m = re.match(r"^(\w+): (\[[^\]]*\]|[-\d.e]+)", line)
                if m:
                    v[m.group(1)] = m.group(2)
                m = re.match(r"^# rows sigma_(\w+): (\w+): .*?(?:scaled by|bound) ([\d.]+)", line)
                if m:
                    src[m.group(1)] = ("≤ " if m.group(2) == "bounded" else "") + m.group(3)
            head.append(f"| {seed} | {float(v['detection_radius']) * 1000:.1f} mm | {float(v['detection_probability']):.3f} | "
                        f"{float(v['latency']) * 1000:.1f} ms | {src.get('x', 'kept')} | {src.get('y', 'kept')} | "
                        f"{src.get('theta', 'kept')} |")
        head += ["", "Robot 1's file, as written:", "", "```yaml"] + [l.rstrip() for l in open(cal_files[0]) if l.strip()] + ["```", ""]
        lines[0:0] = head
    else:
        lines[0:0] = ["Estimators' noise: the shipped defaults (`config/floor_localizer.yaml`).", ""]
    for sc in a.scenarios:
        for e in ESTIMATORS + ["odometry"]:
            p, h = pooled[(sc, e)]
            lines.append(f"| {sc} | {LABELS[e]} | {pct(p, 50) * 1000:.1f} | {pct(p, 95) * 1000:.1f} | "
                         f"{pct(h, 50):.2f} | {pct(h, 95):.2f} |")
    lines += ["", "| scenario | QEFIR < QEKF (runs) | QEFIR < MCPF (runs) | MCPF < QEKF (runs) |", "|---|---|---|---|"]
    for sc in a.scenarios:
        def wins(a_, b_):
            return sum(per_run[(sc, s, a_)] < per_run[(sc, s, b_)] for s in seeds)
        lines.append(f"| {sc} | {wins('qefir', 'qekf')}/{a.seeds} | {wins('qefir', 'mcpf')}/{a.seeds} | "
                     f"{wins('mcpf', 'qekf')}/{a.seeds} |")
    lines += ["", "QEFIR horizon sweep (Heß scenario; position error in mm, mean over seeds of each run's statistic):", "",
              "| N | mean | median | p95 |", "|---|---|---|---|"]
    for n, m, md, p in zip(ns, mean, median, p95):
        lines.append(f"| {n} | {m:.1f} | {md:.1f} | {p:.1f} |")
    table = "\n".join(lines)
    print(table)
    results = os.path.join(a.doc, "RESULTS.md")
    text = open(results).read() if os.path.exists(results) else "# rfid_floor_localizer — results\n"
    block = f"<!-- hess:begin -->\n{table}\n<!-- hess:end -->"
    if "<!-- hess:begin -->" in text:
        text = re.sub(r"<!-- hess:begin -->.*<!-- hess:end -->", lambda _: block, text, flags=re.S)
    else:
        text += "\n" + block + "\n"
    with open(results, "w") as f:
        f.write(text)


if __name__ == "__main__":
    main()
