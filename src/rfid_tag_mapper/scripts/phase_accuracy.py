#!/usr/bin/python3
"""Phase observation on the simulator's Liu scenarios (issue 16), writes doc/PHASE.md and doc/phase_*.json.

Bags: liu_training seed 100 (the 3D combined antenna model, and the phase residual model: map_tags
--learn-phase-model with the true poses and the world's tag positions), liu_b030 / liu_b070 / liu_b110 seeds
11 and 12 (TUNING: the phase settings are chosen on these only) and liu_b030 / liu_b070 / liu_b110 seed 1 plus
liu_b110 seed 2 (REPORTED, never used for a choice; the seeds of reproduce_liu.sh and calibration.py). Every map: map_tags with the
node's defaults (3D, 13000 particles, KLD on, negative information on, decorrelated update) and --seed 1,
1 thread; observation rss, phase or rss+phase (with the learned phase residual model, phase/model_file,
unless the row says "constant phase/noise"); poses from the bag's localisation (the simulator's AMCL
stand-in: map -> odom from a Gauss-Markov error of 5 cm / 0.02 rad, phase baselines from the odometry) or
the true poses (--truth <bag>.truth.tum: the oracle limit).
Choice: among the tuning settings of rss+phase (AMCL poses), the one whose mean 2D 95 % coverage over the
tuning bags is in [0.85, 0.99] with the smallest mean 3D error; otherwise the one closest to 0.95. The
phase-only rows use the same setting.
  phase_accuracy.py --work DIR --devel DEVEL --world WORLD --doc DOC [--jobs 2] [--tune-only]
"""
import argparse
import concurrent.futures as cf
import json
import math
import os
import sys
import time

import yaml

TUNE = [(s, seed) for seed in (11, 12) for s in ("liu_b030", "liu_b070", "liu_b110")]
REPORT = [("liu_b030", 1), ("liu_b070", 1), ("liu_b110", 1), ("liu_b110", 2)]
# (name, map_tags arguments) of the tuning grid: roughening x pair weight (tempering) x published floor.
GRID = [("r%g_w%g_f%g" % (r, w, f), ["--phase-roughening", str(r), "--phase-weight", str(w),
                                     "--phase-spread-floor", str(f)])
        for r in (1.5, 3.0, 6.0) for w in (1.0, 0.3) for f in (0.05, 0.2, 0.5)]
# The setting chosen before the phase model existed (constant phase/noise; doc/PHASE.md of 2026-12-17, tuned on
# a simulator without phase multipath): reported next to the learned model's rows.
CONSTANT = ["--phase-roughening", "6", "--phase-weight", "1", "--phase-spread-floor", "0.05"]


# The bag and model helpers of the calibration script (same folders, same binaries).
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from calibration import Lab as CalibrationLab, run  # noqa: E402


class Lab(CalibrationLab):
    def __init__(self, a):
        super().__init__(a)
        with open(a.world) as f:
            self.world = {t["epc"].upper(): t["position"] for t in yaml.safe_load(f)["tags"]}

    def phase_model(self):
        out = os.path.join(self.a.work, "phase_model.yaml")
        if not os.path.exists(out):
            bag = self.bag("liu_training", 100)
            run([self.bin("rfid_tag_mapper", "map_tags"), "--bag", bag, "--model", self.model(), "--out",
                 os.path.join(self.a.work, "maps", "phase_model_training_map.yaml"), "--observation", "rss+phase",
                 "--truth", bag + ".truth.tum", "--world", self.a.world, "--learn-phase-model", out])
        return out

    def map(self, name, scenario, seed, extra, truth):
        out = os.path.join(self.a.work, "maps", "%s_%s_s%d%s.yaml" % (name, scenario, seed, "_truth" if truth else ""))
        stats_file = out + ".stats.json"
        bag = self.bag(scenario, seed)
        if not (os.path.exists(out) and os.path.exists(stats_file)):
            cmd = [self.bin("rfid_tag_mapper", "map_tags"), "--bag", bag, "--model", self.model(), "--out", out,
                   "--threads", "1", "--seed", "1", "--stats"] + extra
            if truth:
                cmd += ["--truth", bag + ".truth.tum"]
            stdout = run(cmd)
            with open(stats_file, "w") as f:
                json.dump(dict(kv.split("=") for kv in stdout.split()), f)
        with open(stats_file) as f:
            stats = json.load(f)
        e = json.loads(run([self.bin("rfid_tag_mapper", "evaluate_map"), "--map", out, "--world", self.a.world,
                            "--json"]))
        e["cpu_s"] = float(stats["mapping_cpu_s"])
        e["detections"] = int(stats["detections"])
        e["phase_pairs"] = int(stats.get("phase_pairs", 0))
        # Per-tag errors for the CDF plot.
        with open(out) as f:
            tags = yaml.safe_load(f).get("tags") or []
        e["errors_2d"] = []
        for t in tags:
            q = self.world.get(t["epc"].upper())
            if q is not None:
                e["errors_2d"].append(math.hypot(t["position"][0] - q[0], t["position"][1] - q[1]))
        print("  %-14s %-9s s%-3d %-5s 2D %.3f 3D %.3f h %.3f cov95 2D %.2f 3D %s  %.0f CPU s" % (
            name, scenario, seed, "truth" if truth else "amcl", e["2d"]["mean"], e["3d"]["mean"], e["height"]["mean"],
            e["calibration_2d"]["coverage95"],
            "%.2f" % e["calibration_3d"]["coverage95"] if e["calibration_3d"] else "-", e["cpu_s"]), flush=True)
        return e


def mean(vals):
    vals = [v for v in vals if v is not None]
    return sum(vals) / len(vals) if vals else float("nan")


def row(label, runs):
    c3 = [r["calibration_3d"] for r in runs]
    has3 = all(c is not None for c in c3)
    return "| %s | %.3f | %.3f | %.3f | %.3f | %.0f %% | %.0f %% | %s | %.2f | %.0f |" % (
        label, mean([r["2d"]["mean"] for r in runs]), mean([r["2d"]["median"] for r in runs]),
        mean([r["3d"]["mean"] for r in runs]), mean([r["height"]["mean"] for r in runs]),
        100 * mean([r["calibration_2d"]["coverage68"] for r in runs]),
        100 * mean([r["calibration_2d"]["coverage95"] for r in runs]),
        "%.0f %%" % (100 * mean([c["coverage95"] for c in c3])) if has3 else "–",
        mean([r["calibration_2d"]["mean_normalised_error"] for r in runs]), mean([r["cpu_s"] for r in runs]))


HEADER = ("| setting | 2D | 2D median | 3D | height | 2D in 68 % | 2D in 95 % | 3D in 95 % | 2D mean norm. error | "
          "CPU s per map |\n|---|---|---|---|---|---|---|---|---|---|")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--work", required=True)
    ap.add_argument("--devel", required=True)
    ap.add_argument("--world", required=True)
    ap.add_argument("--doc", required=True)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--tune-only", action="store_true")
    a = ap.parse_args()
    t0 = time.time()
    lab = Lab(a)
    lab.model()
    learned = ["--phase-model-file", lab.phase_model()]
    pool = cf.ThreadPoolExecutor(max_workers=a.jobs)

    print("phase_accuracy: tuning on", TUNE, flush=True)
    tuned = {}
    futures = {(n, s, seed): pool.submit(lab.map, n, s, seed, ["--observation", "rss+phase"] + learned + x, False)
               for n, x in GRID for s, seed in TUNE}
    for n, x in GRID:
        tuned[n] = [futures[(n, s, seed)].result() for s, seed in TUNE]
    inside = [n for n, _ in GRID if 0.85 <= mean([r["calibration_2d"]["coverage95"] for r in tuned[n]]) <= 0.99]
    if inside:
        chosen = min(inside, key=lambda n: mean([r["3d"]["mean"] for r in tuned[n]]))
    else:
        chosen = min(tuned, key=lambda n: abs(mean([r["calibration_2d"]["coverage95"] for r in tuned[n]]) - 0.95))
    chosen_args = dict(GRID)[chosen]
    print("phase_accuracy: chose", chosen, flush=True)
    out = ["# Phase observation on the simulator (issue 16)", "",
           "Generated by `scripts/phase_accuracy.sh` (do not edit by hand). " +
           " ".join(__doc__.split("\n\n")[0].split("\n")[1:]).strip(), "",
           "## Tuning (liu_b030, liu_b070, liu_b110 seeds 11, 12; rss+phase with the learned phase model, AMCL poses)",
           "", HEADER]
    for n, _ in GRID:
        out.append(row(n + (" **(chosen)**" if n == chosen else ""), tuned[n]))
    if a.tune_only:
        print("\n".join(out))
        return

    modes = [("rss (default)", []), ("phase, learned phase model", ["--observation", "phase"] + learned + chosen_args),
             ("rss+phase, learned phase model", ["--observation", "rss+phase"] + learned + chosen_args),
             ("rss+phase, constant phase/noise", ["--observation", "rss+phase"] + CONSTANT)]
    results = {}
    futures = {}
    for truth in (False, True):
        for label, x in modes:
            for s, seed in REPORT:
                name = {"rss (default)": "rss", "phase, learned phase model": "phase_learned_" + chosen,
                        "rss+phase, learned phase model": "rssphase_learned_" + chosen,
                        "rss+phase, constant phase/noise": "rssphase_constant"}[label]
                futures[(label, truth, s, seed)] = pool.submit(lab.map, name, s, seed, x, truth)
    for k, f in futures.items():
        results[k] = f.result()
    out += ["", "## Reported (liu_b030 s1, liu_b070 s1, liu_b110 s1 and s2; means over the four)", ""]
    for truth in (False, True):
        out += ["### %s" % ("true poses (oracle)" if truth else "AMCL stand-in poses (the bag's localisation)"), "",
                HEADER]
        for label, _ in modes:
            out.append(row(label, [results[(label, truth, s, seed)] for s, seed in REPORT]))
        out.append("")
    out += ["### Per scenario (AMCL poses)", "", HEADER]
    for s, seed in REPORT:
        for label, _ in modes:
            out.append(row("%s s%d %s" % (s, seed, label), [results[(label, False, s, seed)]]))
    out += ["", "Targets (issue 16, AMCL-like poses): 2D <= 0.10 m, 3D <= 0.20 m, height <= 0.15 m, 2D 95 % coverage "
            "in [85 %, 99 %].", "", "Wall time of this script: %.0f s." % (time.time() - t0), ""]
    with open(os.path.join(a.doc, "PHASE.md"), "w") as f:
        f.write("\n".join(out))
    # Per-tag 2D errors for doc/phase_error_cdf.png (scripts/plot_phase.py).
    cdf = {("%s|%s" % (label, "truth" if truth else "amcl")): sum(
        (results[(label, truth, s, seed)]["errors_2d"] for s, seed in REPORT), [])
        for label, _ in modes for truth in (False, True)}
    with open(os.path.join(a.doc, "phase_errors.json"), "w") as f:
        json.dump(cdf, f, indent=0)
    print("phase_accuracy: wrote", os.path.join(a.doc, "PHASE.md"), "in %.0f s" % (time.time() - t0))


if __name__ == "__main__":
    main()
