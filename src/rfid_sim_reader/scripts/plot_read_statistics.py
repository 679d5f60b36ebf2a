#!/usr/bin/python3
"""Plots the CSV files of read_statistics (--csv-dir) for one recording or two side by side.

usage: plot_read_statistics.py --csv-dir <dir> --names <A> [<B>] --out <file.png> [--title <text>]

Panels: RSS histogram; RSS vs distance (reads as dots, bin mean +- sd as lines); RSS vs azimuth in the
antenna frame; spatial (same heading) and angular (same place) autocorrelation of RSS residuals; median read-run duration vs robot speed;
detection probability vs distance (only where empty rounds were recorded).
"""
import argparse
import csv
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLOURS = ["tab:blue", "tab:orange"]


def read_bins(path):
    tables = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            tables.setdefault(row["table"], []).append(
                {k: float(row[k]) for k in ("lo", "hi", "n", "mean", "sd")})
    return tables


def read_reads(path, limit=20000):
    rows = []
    with open(path) as f:
        for row in csv.DictReader(f):
            rows.append(row)
    step = max(1, len(rows) // limit)
    return rows[::step]


def finite(x):
    return x is not None and math.isfinite(x)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--csv-dir", required=True)
    ap.add_argument("--names", nargs="+", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    data = []
    for name in a.names[:2]:
        bins = read_bins(os.path.join(a.csv_dir, name + ".bins.csv"))
        reads = read_reads(os.path.join(a.csv_dir, name + ".reads.csv"))
        data.append((name, bins, reads))

    fig, ax = plt.subplots(2, 4, figsize=(19, 8.5))
    ax = ax.ravel()
    for i, (name, bins, reads) in enumerate(data):
        c = COLOURS[i]
        h = bins.get("rss_histogram", [])
        total = sum(b["n"] for b in h) or 1
        if h:
            ax[0].step([0.5 * (b["lo"] + b["hi"]) for b in h], [b["n"] / total for b in h], where="mid",
                       color=c, label=name)
        pts = [(float(r["distance"]), float(r["rssi"])) for r in reads
               if finite(float(r["distance"])) and finite(float(r["rssi"]))]
        if pts:
            ax[1].scatter([p[0] for p in pts], [p[1] for p in pts], s=2, alpha=0.08, color=c)
        for key, axis in (("rss_vs_distance", ax[1]), ("rss_vs_azimuth", ax[2])):
            bs = [b for b in bins.get(key, []) if b["n"] >= 5 and finite(b["mean"])]
            if bs:
                x = [0.5 * (b["lo"] + b["hi"]) for b in bs]
                axis.errorbar(x, [b["mean"] for b in bs], yerr=[b["sd"] if finite(b["sd"]) else 0 for b in bs],
                              color=c, marker="o", capsize=3, label=name)
        ac = [b for b in bins.get("autocorrelation", []) if finite(b["mean"])]
        if ac:
            ax[3].plot([0.5 * (b["lo"] + b["hi"]) for b in ac], [b["mean"] for b in ac], "o-", color=c, label=name)
        aac = [b for b in bins.get("angular_autocorrelation", []) if finite(b["mean"])]
        if aac:
            ax[6].plot([0.5 * (b["lo"] + b["hi"]) for b in aac], [b["mean"] for b in aac], "o-", color=c, label=name)
        runs = [b for b in bins.get("runs_vs_speed", []) if b["n"] > 0 and finite(b["mean"])]
        if runs:
            ax[4].plot([0.5 * (b["lo"] + min(b["hi"], 0.8)) for b in runs], [b["mean"] for b in runs], "o-",
                       color=c, label=name)
        det = [b for b in bins.get("detection", []) if b["n"] > 0 and finite(b["mean"])]
        if det:
            ax[5].plot([0.5 * (b["lo"] + b["hi"]) for b in det], [b["mean"] for b in det], "o-", color=c, label=name)
    ax[0].set(title="RSS histogram", xlabel="RSS [dBm]", ylabel="fraction of reads")
    ax[1].set(title="RSS vs distance (bins: mean ± sd)", xlabel="antenna–tag distance [m]", ylabel="RSS [dBm]")
    ax[2].set(title="RSS vs azimuth in the antenna frame", xlabel="azimuth [deg]", ylabel="RSS [dBm]")
    ax[3].set(title="RSS residuals vs displacement (same heading)", xlabel="antenna displacement [m]",
              ylabel="correlation", xscale="log")
    ax[6].set(title="RSS residuals vs heading change (same place)", xlabel="heading change [deg]",
              ylabel="correlation")
    ax[6].axhline(0, color="grey", lw=0.5)
    ax[7].axis("off")
    ax[3].axhline(0, color="grey", lw=0.5)
    ax[4].set(title="read runs vs robot speed", xlabel="speed [m/s]", ylabel="median run duration [s]")
    ax[5].set(title="detection probability per round", xlabel="distance [m]", ylabel="p(detect)")
    if not any(b["n"] > 0 for _, bins, _ in data for b in bins.get("detection", [])):
        ax[5].text(0.5, 0.5, "no empty rounds recorded:\nnon-detections unknown", ha="center", va="center",
                   transform=ax[5].transAxes)
    for x in ax:
        x.grid(alpha=0.3)
        if x.get_legend_handles_labels()[0]:
            x.legend(fontsize=8)
    if a.title:
        fig.suptitle(a.title)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    fig.savefig(a.out, dpi=90)
    print("plot_read_statistics.py: wrote", a.out)


if __name__ == "__main__":
    main()
