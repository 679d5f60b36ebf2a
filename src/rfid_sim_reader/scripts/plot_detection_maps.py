#!/usr/bin/python3
"""Detection-count, detection-rate and mean-RSS maps of one antenna over its x/y plane at several tag heights (the shape
of Liu et al. 2013, Fig. 1), from a bag written by generate_dataset.

For every inventory round that queried the antenna, every tag of the world is put into the antenna frame
(true robot pose from <bag>.truth.tum, mount from /tf_static) and counted as detected or not; RSS values
are averaged per cell. Heights are slices of the tag's z in the antenna frame.

usage: plot_detection_maps.py <bag> [--antenna rfid_antenna_bottom] [--world <world.yaml>]
                              [--out <png>] [--cell 0.25] [--heights -1.0,-0.5,0,0.5,1.0,1.5]
"""
import argparse
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import rosbag  # noqa: E402
import yaml  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))


def quat_to_matrix(q):
    x, y, z, w = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("bag")
    ap.add_argument("--antenna", default="rfid_antenna_bottom")
    ap.add_argument("--world", help="world file (default: from <bag>.info.yaml)")
    ap.add_argument("--out", help="PNG (default: src/rfid_sim_reader/doc/detection_maps_<antenna>.png)")
    ap.add_argument("--cell", type=float, default=0.25)
    ap.add_argument("--heights", default="auto",
                    help="comma-separated slice edges of the tag height in the antenna frame, m "
                         "(auto: 0.5 m slices over the observed range)")
    args = ap.parse_args()

    world_file = args.world
    if not world_file:
        info = yaml.safe_load(open(args.bag + ".info.yaml"))
        world_file = info["world"]
    world = yaml.safe_load(open(world_file))
    epcs = [t["epc"].upper() for t in world["tags"]]
    index = {e: i for i, e in enumerate(epcs)}
    tags = np.array([t["position"] for t in world["tags"]], dtype=float)

    truth = np.loadtxt(args.bag + ".truth.tum")
    t_truth = truth[:, 0]
    yaw_truth = np.unwrap(2.0 * np.arctan2(truth[:, 6], truth[:, 7]))

    mount = None
    rel_positions = []  # per queried round: tag positions in the antenna frame
    detected = []
    rssi = []
    bag = rosbag.Bag(args.bag)
    for topic, msg, _ in bag.read_messages(["/tf_static", "/rfid/inventory"]):
        if topic == "/tf_static":
            for tr in msg.transforms:
                if tr.child_frame_id == args.antenna:
                    r = tr.transform.rotation
                    mount = (np.array([tr.transform.translation.x, tr.transform.translation.y,
                                       tr.transform.translation.z]), quat_to_matrix((r.x, r.y, r.z, r.w)))
            continue
        if args.antenna not in msg.antennas or mount is None:
            continue
        reads = [r for r in msg.reads if r.antenna == args.antenna]
        # The antenna's dwell: the mean of its read stamps, else the middle of the round.
        stamps = [r.stamp.to_sec() for r in reads if not r.stamp.is_zero()]
        t = float(np.mean(stamps)) if stamps else msg.header.stamp.to_sec() - 0.25
        x = np.interp(t, t_truth, truth[:, 1])
        y = np.interp(t, t_truth, truth[:, 2])
        yaw = np.interp(t, t_truth, yaw_truth)
        base_r = np.array([[math.cos(yaw), -math.sin(yaw), 0], [math.sin(yaw), math.cos(yaw), 0], [0, 0, 1]])
        ant_p = np.array([x, y, 0.0]) + base_r @ mount[0]
        ant_r = base_r @ mount[1]
        rel_positions.append((tags - ant_p) @ ant_r)  # rows: R^T (tag - p)
        d = np.zeros(len(tags), dtype=bool)
        s = np.full(len(tags), np.nan)
        for r in reads:
            i = index.get(r.epc)
            if i is not None:
                d[i] = True
                s[i] = r.rssi
        detected.append(d)
        rssi.append(s)
    if not rel_positions:
        sys.exit("no inventory queried antenna %s in %s" % (args.antenna, args.bag))
    rel = np.concatenate(rel_positions)
    det = np.concatenate(detected)
    rss = np.concatenate(rssi)

    if args.heights == "auto":
        lo = math.floor(rel[:, 2].min() * 2.0) / 2.0
        hi = math.ceil(rel[:, 2].max() * 2.0) / 2.0
        edges_z = list(np.arange(lo, hi + 1e-9, 0.5))
    else:
        edges_z = [float(v) for v in args.heights.split(",")]
    xr = (-3.0, 7.0)
    yr = (-5.0, 5.0)
    bins_x = np.arange(xr[0], xr[1] + 1e-9, args.cell)
    bins_y = np.arange(yr[0], yr[1] + 1e-9, args.cell)
    n = len(edges_z) - 1
    fig, axes = plt.subplots(3, n, figsize=(3.2 * n, 9.6), squeeze=False)
    for k in range(n):
        m = (rel[:, 2] >= edges_z[k]) & (rel[:, 2] < edges_z[k + 1])
        counts, _, _ = np.histogram2d(rel[m & det, 0], rel[m & det, 1], bins=[bins_x, bins_y])
        seen, _, _ = np.histogram2d(rel[m, 0], rel[m, 1], bins=[bins_x, bins_y])
        rss_sum, _, _ = np.histogram2d(rel[m & det, 0], rel[m & det, 1], bins=[bins_x, bins_y],
                                       weights=np.nan_to_num(rss[m & det]))
        with np.errstate(invalid="ignore", divide="ignore"):
            mean_rss = np.where(counts > 0, rss_sum / np.maximum(counts, 1), np.nan)
            rate = np.where(seen >= 5, counts / np.maximum(seen, 1), np.nan)
        im0 = axes[0][k].imshow(counts, origin="lower", extent=(yr[0], yr[1], xr[0], xr[1]), cmap="viridis",
                                aspect="equal")
        axes[0][k].invert_xaxis()
        axes[0][k].set_title("z in [%.1f, %.1f) m" % (edges_z[k], edges_z[k + 1]), fontsize=9)
        fig.colorbar(im0, ax=axes[0][k], fraction=0.046, pad=0.02)
        im2 = axes[1][k].imshow(rate, origin="lower", extent=(yr[0], yr[1], xr[0], xr[1]), cmap="viridis",
                                vmin=0, vmax=1, aspect="equal")
        axes[1][k].invert_xaxis()
        fig.colorbar(im2, ax=axes[1][k], fraction=0.046, pad=0.02)
        im1 = axes[2][k].imshow(mean_rss, origin="lower", extent=(yr[0], yr[1], xr[0], xr[1]), cmap="inferno",
                                vmin=-80, vmax=-35, aspect="equal")
        axes[2][k].invert_xaxis()
        fig.colorbar(im1, ax=axes[2][k], fraction=0.046, pad=0.02)
        for row in (0, 1, 2):
            axes[row][k].plot([0], [0], "w^", markersize=6)
            axes[row][k].set_xlabel("y (m)", fontsize=8)
            axes[row][k].set_ylabel("x = boresight (m)", fontsize=8)
            axes[row][k].tick_params(labelsize=7)
    axes[0][0].annotate("detection counts", xy=(0.02, 1.18), xycoords="axes fraction", fontsize=10)
    axes[1][0].annotate("detection rate (cells seen >= 5 times)", xy=(0.02, 1.05), xycoords="axes fraction",
                        fontsize=10)
    axes[2][0].annotate("mean RSS (dBm)", xy=(0.02, 1.05), xycoords="axes fraction", fontsize=10)
    fig.suptitle("%s: %d rounds, %d detections (%s)" % (args.antenna, len(rel_positions), int(det.sum()),
                                                         os.path.basename(args.bag)), fontsize=11)
    fig.tight_layout()
    out = args.out or os.path.join(os.path.dirname(HERE), "doc", "detection_maps_%s.png" % args.antenna)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    fig.savefig(out, dpi=90)
    print("wrote " + out)


if __name__ == "__main__":
    main()
