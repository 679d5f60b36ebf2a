#!/usr/bin/python3
"""Per-tag errors of tag maps against the world: is the mean error a few tags far off or all moderately off?

For every tag: 2D / 3D / height error, the horizontal error split into the component along the tag's surface
normal ("depth": + = in front of the surface, towards the room; - = behind the wall) and along the surface
("lateral"), the reported posterior standard deviation (sqrt of the covariance trace) and the detections.
  per_tag_errors.py --world liu_lab.yaml --map a.yaml [--map b.yaml ...] [--label name] [--csv out.csv]
Prints a Markdown summary (quantiles, share of the mean error from the worst tags, sign of the depth error)
and, with --table, one row per tag (pooled over the maps).
"""
import argparse
import math
import sys

import numpy as np
import yaml


def load_world(path):
    with open(path) as f:
        w = yaml.safe_load(f)
    return {t["epc"].upper(): t for t in w["tags"]}


def load_map(path):
    with open(path) as f:
        m = yaml.safe_load(f)
    return {t["epc"].upper(): t for t in (m.get("tags") or [])}


def per_tag(world, tmap):
    rows = []
    for epc, est in tmap.items():
        truth = world.get(epc)
        if truth is None:
            continue
        p = np.array(est["position"], float)
        q = np.array(truth["position"], float)
        d = p - q
        n = np.array(truth.get("normal", [0, 0, 0]), float)[:2]
        nn = np.linalg.norm(n)
        if nn > 0:
            n = n / nn
            depth = float(d[:2] @ n)
            lateral = float(abs(d[0] * -n[1] + d[1] * n[0]))
        else:
            depth, lateral = float("nan"), float("nan")
        cov = np.array(est["covariance"], float).reshape(3, 3)
        rows.append(dict(epc=epc, e2=float(np.linalg.norm(d[:2])), e3=float(np.linalg.norm(d)), eh=float(abs(d[2])),
                         dz=float(d[2]), depth=depth, lateral=lateral, sd=math.sqrt(max(0.0, float(np.trace(cov)))),
                         det=int(est.get("detections", 0)), z=float(q[2]), pos=[float(v) for v in p]))
    return rows


def summary(rows, label):
    e2 = np.array([r["e2"] for r in rows])
    eh = np.array([r["eh"] for r in rows])
    depth = np.array([r["depth"] for r in rows if not math.isnan(r["depth"])])
    lat = np.array([r["lateral"] for r in rows if not math.isnan(r["lateral"])])
    sd = np.array([r["sd"] for r in rows])
    s = np.sort(e2)[::-1]
    k = max(1, len(s) // 10)
    out = {
        "label": label, "n": len(rows), "mean2": e2.mean(), "p25": np.percentile(e2, 25), "p50": np.median(e2),
        "p75": np.percentile(e2, 75), "p90": np.percentile(e2, 90), "max": e2.max(),
        "mean_wo_worst10": s[k:].mean(), "share_worst10": s[:k].sum() / s.sum(),
        "gt05": float((e2 > 0.5).mean()), "gt1": float((e2 > 1.0).mean()),
        "depth_mean": depth.mean() if len(depth) else float("nan"),
        "depth_abs": np.abs(depth).mean() if len(depth) else float("nan"),
        "behind": float((depth < -0.1).mean()) if len(depth) else float("nan"),
        "lateral_abs": lat.mean() if len(lat) else float("nan"), "heightmean": eh.mean(),
        "sd_median": float(np.median(sd)), "z_score_median": float(np.median(e2 / np.maximum(sd, 1e-12))),
    }
    return out


HEADER = ("| run | tags | 2D mean | p25 | median | p75 | p90 | max | mean w/o worst 10 % | worst 10 % share of sum | "
          "> 0.5 m | > 1 m | depth error mean (+ = room side) | abs depth | behind surface (< -0.1 m) | abs lateral | "
          "height | median posterior sd | median error/sd |")


def row(s):
    return ("| %s | %d | %.3f | %.3f | %.3f | %.3f | %.3f | %.2f | %.3f | %.0f %% | %.0f %% | %.0f %% | %+.3f | %.3f | "
            "%.0f %% | %.3f | %.3f | %.2g m | %.2g |" % (
                s["label"], s["n"], s["mean2"], s["p25"], s["p50"], s["p75"], s["p90"], s["max"], s["mean_wo_worst10"],
                100 * s["share_worst10"], 100 * s["gt05"], 100 * s["gt1"], s["depth_mean"], s["depth_abs"],
                100 * s["behind"], s["lateral_abs"], s["heightmean"], s["sd_median"], s["z_score_median"]))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--world", required=True)
    ap.add_argument("--map", action="append", required=True)
    ap.add_argument("--label", default="")
    ap.add_argument("--table", action="store_true", help="also one row per tag")
    ap.add_argument("--header", action="store_true")
    args = ap.parse_args()
    world = load_world(args.world)
    rows = []
    for m in args.map:
        rows += per_tag(world, load_map(m))
    if not rows:
        sys.exit("no tags of the world in the map(s)")
    if args.header:
        print(HEADER)
        print("|---" * 19 + "|")
    print(row(summary(rows, args.label or ",".join(args.map))))
    if args.table:
        print("\n| epc | truth z | 2D | dz | depth | lateral | posterior sd | detections |\n|---|---|---|---|---|---|---|---|")
        for r in sorted(rows, key=lambda r: -r["e2"]):
            print("| %s | %.2f | %.3f | %+.3f | %+.3f | %.3f | %.2g | %d |" % (
                r["epc"][-4:], r["z"], r["e2"], r["dz"], r["depth"], r["lateral"], r["sd"], r["det"]))


if __name__ == "__main__":
    main()
