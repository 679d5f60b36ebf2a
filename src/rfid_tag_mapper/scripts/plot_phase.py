#!/usr/bin/env python3
"""CDF of the per-tag 2D errors, rss vs phase vs rss+phase, AMCL and true poses (doc/phase_errors.json from
phase_accuracy.py) -> doc/phase_error_cdf.png.
  plot_phase.py --errors doc/phase_errors.json --out doc/phase_error_cdf.png
"""
import argparse
import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--errors", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    with open(a.errors) as f:
        errors = json.load(f)
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, poses in zip(axes, ("amcl", "truth")):
        for key, values in sorted(errors.items()):
            label, p = key.split("|")
            if p != poses or not values:
                continue
            v = sorted(values)
            ax.step(v, [(i + 1) / len(v) for i in range(len(v))], where="post", label="%s (mean %.3f m)" % (label, sum(v) / len(v)))
        ax.axvline(0.10, color="grey", ls=":", lw=1)
        ax.set_xscale("log")
        ax.set_xlabel("2D error per tag (m)")
        ax.set_title("AMCL stand-in poses" if poses == "amcl" else "true poses")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(loc="lower right", fontsize=8)
    axes[0].set_ylabel("share of tags")
    fig.suptitle("Liu scenarios b030/b070/b110 (reported seeds), 3D maps: per-tag 2D error")
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)


if __name__ == "__main__":
    main()
