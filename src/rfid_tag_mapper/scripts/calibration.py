#!/usr/bin/python3
"""Calibration of the tag mapper's covariance on the simulator (issue 15), writes doc/CALIBRATION.md.

Bags: liu_training seed 100 (the antenna model: 3D combined), liu_b110 seeds 11 and 12 (TUNING: the settings
are chosen on these only) and liu_b110 seeds 1 and 2 (REPORTED, never used for a choice; the seeds of
reproduce_liu.sh). Every map: map_tags with the node's defaults (3D, 13000 particles, KLD on, negative
information on) and --seed 1, 1 thread. Configurations: the paper's update, and the decorrelated update
over decorrelation lengths, spread floors and regularised resampling (off / roughening). Choice: the setting whose mean 2D 95 % coverage over the
tuning bags is in [0.85, 0.99] with the smallest mean 3D error; otherwise the one closest to 0.95.
  calibration.py --work DIR --devel DEVEL --world WORLD --doc DOC [--jobs 2]
"""
import argparse
import concurrent.futures as cf
import json
import os
import subprocess
import time

import yaml

TUNE = [11, 12]
REPORT = [1, 2]
LENGTHS = [0.5, 2.0, 8.0, 32.0]
ANGLES = [0.5, 10.0]
FLOORS = [1.0, 2.0, 4.0, 6.0, 8.0, 10.0]
# Regularised resampling of the decorrelated update (resample_ess 0.5, roughening r): on a smaller grid of
# lengths and floors (each map costs 2-3 times a static one).
RESAMPLE_LENGTHS = [0.5, 2.0]
ROUGHENINGS = [2.0, 3.0, 4.0]
RESAMPLE_FLOORS = [2.0, 4.0, 6.0, 8.0]
# What limits the accuracy (a diagnostic on the tuning bags, never a headline number and never a choice): the
# simulator with one of its per-tag radio effects switched off through the scenario's reader parameters (its
# code and the other parameters unchanged), the antenna model learned on the matching training scenario.
VARIANTS = [
    ("noshadow", "no per-tag shadowing field (`shadowing_sigma_db` 0; the preset's 2.8 dB, 0.21 m, 20 deg are "
                 "fitted to the L-CAS recording)", {"shadowing_sigma_db": 0}),
    ("nomount", "no tag-to-tag mounting-loss spread (`mounting_loss_sigma_db` 0; 1.5 dB)", {"mounting_loss_sigma_db": 0}),
    ("isotropic", "isotropic tags (`tag_pattern_floor_db` 0; the dipole's null is -15 dB)", {"tag_pattern_floor_db": 0}),
    ("ideal", "all three off", {"shadowing_sigma_db": 0, "mounting_loss_sigma_db": 0, "tag_pattern_floor_db": 0}),
]
SCENARIOS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "rfid_sim_reader", "scenarios")


def run(cmd):
    res = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if res.returncode != 0:
        raise RuntimeError("%s failed:\n%s" % (" ".join(cmd), res.stderr[-2000:]))
    return res.stdout


class Lab:
    def __init__(self, a):
        self.a = a
        self.pool = cf.ThreadPoolExecutor(max_workers=a.jobs)
        os.makedirs(os.path.join(a.work, "maps"), exist_ok=True)
        self.bin = lambda pkg, exe: os.path.join(a.devel, "lib", pkg, exe)

    def bag(self, scenario, seed):
        out = os.path.join(self.a.work, "%s_s%d.bag" % (scenario, seed))
        if not os.path.exists(out):
            run([self.bin("rfid_sim_reader", "generate_dataset"), "--scenario", scenario, "--seed", str(seed),
                 "--out", out, "--quiet"])
        return out

    def model(self):
        out = os.path.join(self.a.work, "model_3d_combined.yaml")
        if not os.path.exists(out):
            run([self.bin("rfid_sensor_model", "learn_antenna_model"), "--bag", self.bag("liu_training", 100),
                 "--world", self.a.world, "--out", out, "--dims", "3", "--type", "combined"])
        return out

    def variant_bag(self, variant, params, scenario, seed):
        """A bag of `scenario` with the reader parameters `params` (a diagnostic scenario variant)."""
        out = os.path.join(self.a.work, "%s_%s_s%d.bag" % (scenario, variant, seed))
        if not os.path.exists(out):
            with open(os.path.join(SCENARIOS, scenario + ".yaml")) as f:
                s = yaml.safe_load(f)
            s["name"] = "%s_%s" % (scenario, variant)
            s["description"] = "diagnostic: %s with %s" % (scenario, params)
            s["uhf_reader"].setdefault("parameters", {}).update(params)
            os.makedirs(os.path.join(self.a.work, "scenarios"), exist_ok=True)
            path = os.path.join(self.a.work, "scenarios", "%s_%s.yaml" % (scenario, variant))
            with open(path, "w") as f:
                yaml.safe_dump(s, f, sort_keys=False)
            run([self.bin("rfid_sim_reader", "generate_dataset"), "--scenario", path, "--seed", str(seed),
                 "--out", out, "--quiet"])
        return out

    def variant_model(self, variant, params):
        out = os.path.join(self.a.work, "model_3d_combined_%s.yaml" % variant)
        if not os.path.exists(out):
            run([self.bin("rfid_sensor_model", "learn_antenna_model"), "--bag",
                 self.variant_bag(variant, params, "liu_training", 100), "--world", self.a.world, "--out", out,
                 "--dims", "3", "--type", "combined"])
        return out

    def map(self, name, seed, extra, bag=None, model=None):
        out = os.path.join(self.a.work, "maps", "%s_s%d.yaml" % (name, seed))
        stats_file = out + ".stats.json"
        if not (os.path.exists(out) and os.path.exists(stats_file)):
            stdout = run([self.bin("rfid_tag_mapper", "map_tags"), "--bag", bag or self.bag("liu_b110", seed),
                          "--model", model or self.model(), "--out", out, "--threads", "1", "--seed", "1", "--stats",
                          "--compact", "off"] + extra)  # compact off unless stated (the tables below)
            with open(stats_file, "w") as f:
                json.dump(dict(kv.split("=") for kv in stdout.split()), f)
        with open(stats_file) as f:
            stats = json.load(f)
        e = json.loads(run([self.bin("rfid_tag_mapper", "evaluate_map"), "--map", out, "--world", self.a.world,
                            "--json"]))
        e["depth"] = depth_error(out, self.a.world)
        e["cpu_s"] = float(stats["mapping_cpu_s"])
        e["moves"] = int(stats.get("moves", 0))
        print("  %-28s s%-3d 2D %.3f 3D %.3f h %.3f cov95 2D %.2f 3D %s" % (
            name, seed, e["2d"]["mean"], e["3d"]["mean"], e["height"]["mean"], e["calibration_2d"]["coverage95"],
            "%.2f" % e["calibration_3d"]["coverage95"] if e["calibration_3d"] else "-"), flush=True)
        return e

    def maps(self, configs, seeds):
        futures = {(n, s): self.pool.submit(self.map, n, s, x) for n, x in configs for s in seeds}
        return {k: f.result() for k, f in futures.items()}


def depth_error(map_file, world_file):
    """Mean horizontal error along each tag's surface normal (m; + = in front of its surface, towards the
    robot's side), over the mapped tags of the world."""
    with open(world_file) as f:
        world = {t["epc"].upper(): t for t in yaml.safe_load(f)["tags"]}
    with open(map_file) as f:
        tags = yaml.safe_load(f).get("tags") or []
    vals = []
    for t in tags:
        w = world.get(str(t["epc"]).upper())
        if w is None or "normal" not in w:
            continue
        p = t["position"]
        vals.append(sum((p[i] - w["position"][i]) * w["normal"][i] for i in range(2)))
    return sum(vals) / len(vals) if vals else float("nan")


def mean(runs, f):
    vals = [f(r) for r in runs]
    vals = [v for v in vals if v is not None]
    return sum(vals) / len(vals) if vals else float("nan")


def row(name, runs):
    c3 = [r["calibration_3d"] for r in runs]
    has3 = all(c is not None for c in c3)
    return "| %s | %.3f | %.3f | %.3f | %.3f | %.0f %% | %.0f %% | %.2f | %s | %s | %s | %d | %.1f |" % (
        name, mean(runs, lambda r: r["2d"]["mean"]), mean(runs, lambda r: r["2d"]["median"]),
        mean(runs, lambda r: r["3d"]["mean"]), mean(runs, lambda r: r["height"]["mean"]),
        100 * mean(runs, lambda r: r["calibration_2d"]["coverage68"]),
        100 * mean(runs, lambda r: r["calibration_2d"]["coverage95"]),
        mean(runs, lambda r: r["calibration_2d"]["mean_normalised_error"]),
        "%.0f %%" % (100 * mean(c3, lambda c: c["coverage68"])) if has3 else "–",
        "%.0f %%" % (100 * mean(c3, lambda c: c["coverage95"])) if has3 else "–",
        "%.2f" % mean(c3, lambda c: c["mean_normalised_error"]) if has3 else "–",
        sum(r["moves"] for r in runs), mean(runs, lambda r: r["cpu_s"]))


HEADER = ("| setting | 2D | 2D median | 3D | height | 2D in 68 % | 2D in 95 % | 2D mean norm. error | 3D in 68 % | "
          "3D in 95 % | 3D mean norm. error | tags flagged moved | CPU s per map |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--work", required=True)
    ap.add_argument("--devel", required=True)
    ap.add_argument("--world", required=True)
    ap.add_argument("--doc", required=True)
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    t0 = time.time()
    lab = Lab(a)
    print("calibration: bags and model", flush=True)
    for s in TUNE + REPORT:
        lab.pool.submit(lab.bag, "liu_b110", s)
    lab.model()
    lab.pool.shutdown(wait=True)
    lab.pool = cf.ThreadPoolExecutor(max_workers=a.jobs)

    # The paper's update as published: no moved-tag test either (its collapse re-initialisations stay as they were).
    configs = [("paper", ["--update", "paper", "--moved-after", "0"])]
    for length in LENGTHS:
        for angle in ANGLES:
            for floor in FLOORS:
                configs.append(("decor_L%g_a%g_f%g" % (length, angle, floor),
                                ["--update", "decorrelated", "--decorrelation-length", str(length),
                                 "--decorrelation-angle", str(angle), "--spread-floor", str(floor),
                                 "--resample-ess", "0"]))
    for length in RESAMPLE_LENGTHS:
        for rough in ROUGHENINGS:
            for floor in RESAMPLE_FLOORS:
                configs.append(("decor_L%g_a0.5_r%g_f%g" % (length, rough, floor),
                                ["--update", "decorrelated", "--decorrelation-length", str(length),
                                 "--decorrelation-angle", "0.5", "--spread-floor", str(floor),
                                 "--resample-ess", "0.5", "--roughening", str(rough)]))
    print("calibration: tuning bags", TUNE, flush=True)
    tune = lab.maps(configs, TUNE)

    def cov95(name):
        return mean([tune[(name, s)] for s in TUNE], lambda r: r["calibration_2d"]["coverage95"])

    def err3(name):
        return mean([tune[(name, s)] for s in TUNE], lambda r: r["3d"]["mean"])

    names = [n for n, _ in configs if n != "paper"]
    inside = [n for n in names if 0.85 <= cov95(n) <= 0.99]
    chosen = min(inside, key=err3) if inside else min(names, key=lambda n: abs(cov95(n) - 0.95))
    chosen_extra = dict(configs)[chosen]
    print("calibration: chosen", chosen, flush=True)

    # The default before resampling (chosen on these tuning bags in the same way), next to the choice.
    static = "decor_L0.5_a0.5_f6"
    report_configs = [("paper", configs[0][1]), (static, dict(configs)[static]), (chosen, chosen_extra),
                      (chosen + "_compact", chosen_extra + ["--compact", "on"])]
    rep = lab.maps(report_configs, REPORT)

    lines = ["# Calibrated covariance of the tag mapper on the simulator (issue 15)", "",
             "Generated by `scripts/calibration.sh` (do not edit by hand). World `liu_lab` (65 tags). Antenna model: 3D "
             "combined, learned on `liu_training` seed 100. Maps: `map_tags` with the node's defaults (3D, 13000 "
             "particles, z uniform 0…3 m, KLD on, negative information on, compact Gaussians off unless stated), "
             "seed 1. Errors in m, mean over the tags and over the bags. Coverage: share of the tags whose true "
             "position lies inside the map's 68 % / 95 % ellipse (x/y) or ellipsoid (x/y/z); mean normalised error: "
             "mean Mahalanobis distance, 1.25 (2D) / 1.60 (3D) for a calibrated map.", "",
             "**Tuning** (the choice is made here only): `liu_b110` seeds %s. **Reported**: `liu_b110` seeds %s, "
             "never used for a choice." % (", ".join(map(str, TUNE)), ", ".join(map(str, REPORT))), "",
             "Decorrelated update `decor_L<l>_a<a>_f<f>`: decorrelation_length l m, decorrelation_angle a rad, "
             "spread_floor f cells (the model's 0.25 m cells: f = 1 adds 0.072 m in quadrature per axis, f = 4 "
             "0.29 m), without resampling (`resample_ess` 0); `decor_L<l>_a0.5_r<r>_f<f>`: the same with regularised "
             "resampling (`resample_ess` 0.5, `roughening` r). Settings that differ in the floor alone give the same "
             "map (the floor only widens the published covariance), so among them the rule takes the smallest floor "
             "inside the band. The paper's update runs with the moved-tag test off (`--moved-after 0`), as published.", "",
             "## Tuning bags", "", HEADER]
    for n, _ in configs:
        lines.append(row(n, [tune[(n, s)] for s in TUNE]))
    lines += ["", "Rule: among the decorrelated settings whose mean 2D 95 %% coverage on the tuning bags is in "
              "[85 %%, 99 %%], the smallest mean 3D error; none inside: the closest to 95 %%. Chosen: **%s**%s." % (
                  chosen, "" if inside else " (no setting inside the band)"),
              "", "## Reported bags (held out)", "", HEADER]
    labels = {"paper": "paper update (`update: paper`)", static: "no resampling: %s (the default before)" % static,
              chosen: "chosen: %s" % chosen,
              chosen + "_compact": "chosen, compact Gaussians on (the node's default)"}
    for n, _ in report_configs:
        lines.append(row(labels[n], [rep[(n, s)] for s in REPORT]))
    # ---- diagnostic: what limits the accuracy (tuning bags, the chosen setting and the static one) ----
    variant_runs = {}
    bags = [lab.pool.submit(lab.variant_bag, v, params, sc, s) for v, _, params in VARIANTS
            for sc, s in [("liu_training", 100)] + [("liu_b110", s) for s in TUNE]]
    for f in bags:
        f.result()
    models = {v: lab.pool.submit(lab.variant_model, v, params) for v, _, params in VARIANTS}
    futures = {}
    for v, _, params in VARIANTS:
        model = models[v].result()
        for n in (static, chosen):
            for s in TUNE:
                futures[(v, n, s)] = lab.pool.submit(lab.map, "%s_%s" % (v, n), s, dict(configs)[n],
                                                     lab.variant_bag(v, params, "liu_b110", s), model)
    for k, f in futures.items():
        variant_runs[k] = f.result()
    lines += ["", "## What limits the accuracy (diagnostic on the tuning bags)", "",
              "The same simulator with one per-tag radio effect switched off in the scenario's reader parameters "
              "(its code and every other parameter unchanged), the antenna model learned on the matching "
              "training scenario (`liu_training` s100), maps of `liu_b110` seeds %s. Never a headline number and "
              "never used for a choice. Depth: the mean horizontal error along the tag's surface normal "
              "(+ = in front of the surface, on the robot's side)." % ", ".join(map(str, TUNE)), "",
              "| simulator | setting | 2D | 2D median | 3D | height | depth (+ = robot side) | 2D in 95 % |",
              "|---|---|---|---|---|---|---|---|"]
    rows = [("calibrated presets (as shipped)", None)] + [(desc, v) for v, desc, _ in VARIANTS]
    for desc, v in rows:
        for n in (static, chosen):
            runs = [tune[(n, s)] for s in TUNE] if v is None else [variant_runs[(v, n, s)] for s in TUNE]
            lines.append("| %s | %s | %.3f | %.3f | %.3f | %.3f | %+.3f | %.0f %% |" % (
                desc, n, mean(runs, lambda r: r["2d"]["mean"]), mean(runs, lambda r: r["2d"]["median"]),
                mean(runs, lambda r: r["3d"]["mean"]), mean(runs, lambda r: r["height"]["mean"]),
                mean(runs, lambda r: r["depth"]), 100 * mean(runs, lambda r: r["calibration_2d"]["coverage95"])))
    lines += ["", "Wall time of this invocation: %.0f s." % (time.time() - t0), ""]
    with open(os.path.join(a.doc, "CALIBRATION.md"), "w") as f:
        f.write("\n".join(lines))
    print("calibration: wrote", os.path.join(a.doc, "CALIBRATION.md"), flush=True)


if __name__ == "__main__":
    main()
