#!/usr/bin/python3
"""Experiments on the accuracy gap of the Liu mapping on the simulator (called by liu_accuracy.sh).

A baseline (reproduce_liu.sh settings), B oracles (model from more data / in-sample, true antenna poses),
C decorrelation sweeps on the held-out validation run, D the chosen setting on the test logs,
E diagnostic scenarios without per-tag radio effects, F per-tag error distributions.
Writes doc/ACCURACY.md.
"""
import argparse
import concurrent.futures as cf
import json
import os
import subprocess
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import per_tag_errors as pte  # noqa: E402

T1 = ["--kld", "off", "--negative", "off", "--dims", "3", "--particles", "13000", "--z-levels", "13", "--z-max", "2.4"]


def neg(flag):
    return ["--kld", "off", "--negative", flag, "--particles", "13000"]


class Runner:
    def __init__(self, args):
        self.args = args
        self.world = pte.load_world(args.world)
        self.pool = cf.ThreadPoolExecutor(max_workers=args.jobs)
        os.makedirs(os.path.join(args.work, "maps"), exist_ok=True)

    def submit(self, tag, bag, model, extra, truth=False):
        return self.pool.submit(self._run, tag, bag, model, extra, truth)

    def _run(self, tag, bag, model, extra, truth):
        a = self.args
        out = os.path.join(a.work, "maps", tag + ".yaml")
        stats_file = out + ".stats.json"
        bagp = os.path.join(a.work, bag)
        if not (os.path.exists(out) and os.path.exists(stats_file)):
            cmd = [a.map_tags, "--bag", bagp, "--model", os.path.join(a.work, model), "--out", out, "--threads", "1",
                   "--seed", "1", "--stats",
                   "--update", "paper", "--moved-after", "0", "--compact", "off"] + extra  # the paper's update and filter
            if truth:
                cmd += ["--truth", bagp + ".truth.tum"]
            res = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            if res.returncode != 0:
                raise RuntimeError("map_tags failed: %s\n%s" % (" ".join(cmd), res.stderr))
            stats = dict(kv.split("=") for kv in res.stdout.split())
            with open(stats_file, "w") as f:
                json.dump(stats, f)
        with open(stats_file) as f:
            stats = json.load(f)
        ev = subprocess.run([a.evaluate_map, "--map", out, "--world", a.world, "--json"], stdout=subprocess.PIPE,
                            text=True, check=True)
        e = json.loads(ev.stdout)
        e["cpu_s"] = float(stats["mapping_cpu_s"])
        e["detections"] = int(stats["detections"])
        e["misses"] = int(stats["misses"])
        e["rows"] = pte.per_tag(self.world, pte.load_map(out))
        print("  %-36s 2D %.3f  3D %.3f  h %.3f  det %6d  cpu %.1f s" % (
            tag, e["2d"]["mean"], e["3d"]["mean"], e["height"]["mean"], e["detections"], e["cpu_s"]), flush=True)
        return e


def mean_of(runs, key, stat="mean"):
    return float(np.mean([r[key][stat] for r in runs]))


def fmt3(runs):
    """2D / 3D / height mean over the logs, with the 2D median."""
    return "%.3f | %.3f | %.3f | %.3f" % (mean_of(runs, "2d"), mean_of(runs, "2d", "median"), mean_of(runs, "3d"),
                                          mean_of(runs, "height"))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--work", required=True)
    ap.add_argument("--world", required=True)
    ap.add_argument("--doc", required=True)
    ap.add_argument("--map-tags", dest="map_tags", required=True)
    ap.add_argument("--evaluate-map", dest="evaluate_map", required=True)
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    t0 = time.time()
    R = Runner(args)
    tests = ["b110_s1.bag", "b110_s2.bag"]

    def on_tests(prefix, model, extra, truth=False, models=None):
        return [R.submit("%s_%d" % (prefix, i + 1), bag, models[i] if models else model, extra, truth)
                for i, bag in enumerate(tests)]

    # ---- A / B: baseline and oracles -----------------------------------------------------------------
    print("A/B baseline and oracles", flush=True)
    base = "model_base.yaml"
    jobs = {}
    jobs["A_t1"] = on_tests("A_t1", base, T1)
    jobs["A_off"] = on_tests("A_negoff", base, neg("off"))
    jobs["A_on"] = on_tests("A_negon", base, neg("on"))
    oracle_rows = [
        ("B_base_truthpose", "model from `liu_training` s100 (AMCL poses), **true antenna poses**", base, True, None),
        ("B_btruth_amcl", "model from `liu_training` s100 learned with true poses, AMCL poses", "model_base_truth.yaml",
         False, None),
        ("B_btruth_truth", "model from `liu_training` s100 learned with true poses, true poses", "model_base_truth.yaml",
         True, None),
        ("B_more_amcl", "model from 6× the training data (18000 inventories, true poses), AMCL poses",
         "model_more_truth.yaml", False, None),
        ("B_more_truth", "model from 6× the training data (true poses), true poses", "model_more_truth.yaml", True, None),
        ("B_insample_truth", "model learned **on the test log itself** (all 65 tags, true poses), true poses", None,
         True, ["model_insample_s1.yaml", "model_insample_s2.yaml"]),
    ]
    for key, _, model, truth, models in oracle_rows:
        jobs[key + "_on"] = on_tests(key + "_negon", model, neg("on"), truth, models)
        if key in ("B_more_truth", "B_insample_truth", "B_base_truthpose"):
            jobs[key + "_t1"] = on_tests(key + "_t1", model, T1, truth, models)

    # ---- C: decorrelation sweeps on the validation run (held out) -----------------------------------
    print("C validation sweeps", flush=True)
    dists = [0.0, 0.05, 0.1, 0.2, 0.3, 0.5, 1.0]
    exps = [1.0, 0.3, 0.1, 0.03, 0.01]
    combos = [(0.2, 0.3), (0.3, 0.3), (0.5, 0.3), (0.3, 0.1)]
    val = {}
    for d in dists:
        val[(d, 1.0, 1)] = R.submit("C_val_d%g" % d, "val_s200.bag", base, neg("on") + ["--min-update-distance", str(d)])
    for a in exps[1:]:
        val[(0.0, a, 1)] = R.submit("C_val_a%g" % a, "val_s200.bag", base, neg("on") + ["--exponent", str(a)])
    for d, a in combos:
        val[(d, a, 1)] = R.submit("C_val_d%g_a%g" % (d, a), "val_s200.bag", base,
                                  neg("on") + ["--min-update-distance", str(d), "--exponent", str(a)])
    for sd in (3, 6):
        for a in (1.0, 0.1, 0.03):
            val[(0.0, a, sd)] = R.submit("C_val_rssstd%d_a%g" % (sd, a), "val_s200.bag", "model_rssstd%d.yaml" % sd,
                                         neg("on") + ["--exponent", str(a)])
    # The same exponents in the Table I configuration (a check that the choice carries over; not used to choose).
    val_t1 = {a: R.submit("C_val_t1_a%g" % a, "val_s200.bag", base, T1 + ["--exponent", str(a)]) for a in exps}
    val = {k: v.result() for k, v in val.items()}
    val_t1 = {k: v.result() for k, v in val_t1.items()}
    # Selection: the smallest mean 3D error on the validation run (full estimator, negative information on).
    best_d = min(dists, key=lambda d: val[(d, 1.0, 1)]["3d"]["mean"])
    best_a = min(exps, key=lambda a: val[(0.0, a, 1)]["3d"]["mean"])
    best_c = min(val, key=lambda k: val[k]["3d"]["mean"])
    print("chosen on validation: d = %g, exponent = %g, overall %s" % (best_d, best_a, best_c), flush=True)

    # ---- D: the chosen settings on the test logs -------------------------------------------------------
    final_model = base if best_c[2] == 1 else "model_rssstd%d.yaml" % best_c[2]
    final_desc = "min_update_distance %g m, exponent %g, RSS sd >= %d dB" % best_c
    final_tag = "d%g_a%g_s%d" % best_c
    settings = [("d", "min_update_distance %g m" % best_d, ["--min-update-distance", str(best_d)], base),
                ("a", "likelihood_exponent %g" % best_a, ["--exponent", str(best_a)], base),
                ("final_" + final_tag, "best on validation: " + final_desc,
                 ["--min-update-distance", str(best_c[0]), "--exponent", str(best_c[1])], final_model)]
    for key, _, ex, model in settings:
        jobs["D_%s_t1" % key] = on_tests("D_%s_t1" % key, model, T1 + ex)
        jobs["D_%s_off" % key] = on_tests("D_%s_negoff" % key, model, neg("off") + ex)
        jobs["D_%s_on" % key] = on_tests("D_%s_negon" % key, model, neg("on") + ex)
        # the setting with the best oracle model and true poses: how far the estimator gets at best
        if key != settings[2][0] or final_model == base:
            jobs["D_%s_oracle_on" % key] = on_tests("D_%s_insample_truth_negon" % key, None, neg("on") + ex, True,
                                                    ["model_insample_s1.yaml", "model_insample_s2.yaml"])

    # ---- E: diagnostic scenarios without per-tag radio effects -----------------------------------------
    for v in ("noshadow", "ideal"):
        for cfg, ex in (("t1", T1), ("on", neg("on"))):
            jobs["E_%s_%s" % (v, cfg)] = [R.submit("E_%s_%s_%d" % (v, cfg, s), "b110_%s_s%d.bag" % (v, s),
                                                   "model_%s.yaml" % v, ex) for s in (1, 2)]
        jobs["E_%s_on_c" % v] = [R.submit("E_%s_negon_c_%d" % (v, s), "b110_%s_s%d.bag" % (v, s), "model_%s.yaml" % v,
                                          neg("on") + settings[1][2]) for s in (1, 2)]
    res = {k: [f.result() for f in v] for k, v in jobs.items()}

    # ---- report --------------------------------------------------------------------------------------
    md = ["# Why the Liu mapping error on the simulator is twice the paper's — experiments", "",
          "Generated by `scripts/liu_accuracy.sh` (do not edit by hand). World `liu_lab` (65 tags). Test logs: "
          "`liu_b110` seeds 1, 2 (as `reproduce_liu.sh`); antenna model: 3D combined, learned on `liu_training` "
          "seed 100 unless stated; validation (parameter choice): `liu_training` seed 200, a different route than "
          "the test logs, never the test logs. Errors in m, mean over the 65 tags, averaged over the 2 test logs; "
          "configurations: **T1** = Table I (13 heights 0…2.4 m, no negative information), **neg on/off** = "
          "Fig. 4a (z uniform 0…3 m, negative information on/off); N = 13000, no KLD, seed 1.", ""]
    md += ["## A + B — baseline and oracle bounds (antenna model and pose error separated from the estimator)", "",
           "| run | config | 2D | 2D median | 3D | height |", "|---|---|---|---|---|---|"]
    md.append("| A baseline (`reproduce_liu.sh`): model from `liu_training` s100, AMCL-stand-in poses | T1 | %s |" % fmt3(res["A_t1"]))
    md.append("| A baseline | neg off | %s |" % fmt3(res["A_off"]))
    md.append("| A baseline | neg on | %s |" % fmt3(res["A_on"]))
    for key, desc, *_ in oracle_rows:
        if key + "_t1" in res:
            md.append("| B %s | T1 | %s |" % (desc, fmt3(res[key + "_t1"])))
        md.append("| B %s | neg on | %s |" % (desc, fmt3(res[key + "_on"])))
    md.append("")

    md += ["## C — decorrelation on the validation run (`liu_training` s200, model from s100, neg on)", "",
           "`min_update_distance` d: a tag is updated by an antenna only after that antenna moved > d since it last "
           "updated the tag (detections and non-detections; a round whose detections of the tag are all skipped "
           "applies nothing). `likelihood_exponent` a: every log-likelihood × a. The validation run drives the "
           "training route (other seed: other odometry, AMCL error and fading), so its errors are lower than the test "
           "logs' (the model fits its route better, cf. the in-sample bound in B); it serves only to rank settings.", "",
           "RSS sd: lower bound of the learned per-cell RSS standard deviation (`learn_antenna_model --min-rss-std`, "
           "default 1 dB), i.e. tempering of the RSS part only.", "",
           "| d (m) | exponent | RSS sd ≥ (dB) | 2D | 2D median | 3D | height | detections used | CPU (s) |",
           "|---|---|---|---|---|---|---|---|---|"]
    for (d, a, sd), r in sorted(val.items(), key=lambda kv: (kv[0][2], kv[0][0], -kv[0][1])):
        md.append("| %g | %g | %d | %s | %d | %.1f |" % (d, a, sd, fmt3([r]), r["detections"], r["cpu_s"]))
    md += ["", "Chosen by the smallest validation 3D error: d = %g m alone, exponent = %g alone, best overall: "
           "%s." % (best_d, best_a, final_desc), "",
           "Check in the Table I configuration on the same validation run (not used for the choice), 2D error: " +
           ", ".join("exponent %g: %.3f" % (a, val_t1[a]["2d"]["mean"]) for a in exps) + ".", ""]

    md += ["## D — the chosen settings on the test logs", "",
           "| setting | config | 2D | 2D median | 3D | height |", "|---|---|---|---|---|---|"]
    md.append("| paper update (d = 0, exponent 1) | T1 | %s |" % fmt3(res["A_t1"]))
    md.append("| paper update | neg off | %s |" % fmt3(res["A_off"]))
    md.append("| paper update | neg on | %s |" % fmt3(res["A_on"]))
    for key, desc, _, _ in settings:
        for cfg in ("t1", "off", "on"):
            md.append("| %s | %s | %s |" % (desc, {"t1": "T1", "off": "neg off", "on": "neg on"}[cfg],
                                            fmt3(res["D_%s_%s" % (key, cfg)])))
        if "D_%s_oracle_on" % key in res:
            md.append("| %s, in-sample model + true poses | neg on | %s |" % (desc, fmt3(res["D_%s_oracle_on" % key])))
    md.append("")

    md += ["## E — diagnostic: the same estimator when the simulator's per-tag radio effects are switched off", "",
           "Scenario inputs only (reader parameters of `liu_training` / `liu_b110` copies; the simulator's code is "
           "unchanged; not a headline number): **noshadow** = per-tag shadowing field σ 0 dB (was 4 dB); "
           "**ideal** = also no mounting-loss spread (was 1.5 dB) and an isotropic tag (dipole floor 0 dB). "
           "Models learned on the matching training scenario (seed 100).", "",
           "| scenario | setting | config | 2D | 2D median | 3D | height |", "|---|---|---|---|---|---|---|"]
    for v in ("noshadow", "ideal"):
        md.append("| %s | paper update | T1 | %s |" % (v, fmt3(res["E_%s_t1" % v])))
        md.append("| %s | paper update | neg on | %s |" % (v, fmt3(res["E_%s_on" % v])))
        md.append("| %s | %s | neg on | %s |" % (v, settings[1][1], fmt3(res["E_%s_on_c" % v])))
    md.append("")

    md += ["## F — per-tag error distribution (both test logs pooled, 130 tag estimates)", "",
           "depth = horizontal error along the tag's surface normal (+ = towards the room, − = behind the surface); "
           "posterior sd = sqrt(trace of the map's covariance).", "", pte.HEADER, "|---" * 19 + "|"]
    dist_runs = [("baseline, neg on", res["A_on"]), ("baseline, T1", res["A_t1"]),
                 ("%s, neg on" % settings[2][1], res["D_%s_on" % settings[2][0]]), ("in-sample model + true poses, neg on", res["B_insample_truth_on"]),
                 ("diagnostic ideal, neg on", res["E_ideal_on"])]
    for label, runs in dist_runs:
        rows = runs[0]["rows"] + runs[1]["rows"]
        md.append(pte.row(pte.summary(rows, label)))
    md.append("")
    # Repeatability between the two logs: same world, same radio field, other odometry / AMCL / fading.
    md += ["Same tag, two logs (seeds 1 and 2 share the world's radio field, nothing else): correlation of the "
           "per-tag 2D errors and mean distance between the two estimates of a tag.", "",
           "| run | corr(2D error s1, s2) | mean distance between the two estimates (m) |", "|---|---|---|"]
    for label, runs in dist_runs:
        a = {r["epc"]: r for r in runs[0]["rows"]}
        b = {r["epc"]: r for r in runs[1]["rows"]}
        common = sorted(set(a) & set(b))
        ea = np.array([a[k]["e2"] for k in common])
        eb = np.array([b[k]["e2"] for k in common])
        md.append("| %s | %.2f | %s |" % (label, float(np.corrcoef(ea, eb)[0, 1]), "%.3f" % float(np.mean(
            [np.linalg.norm(np.array(a[k]["pos"]) - np.array(b[k]["pos"])) for k in common]))))
    md.append("")
    md += ["Wall time of this invocation (after data generation and learning; maps already in results/liu_acc/maps "
           "are reused, not recomputed): %.0f s. CPU time of the %d map_tags runs, as recorded when each map was made: "
           "%.0f s (a full run from scratch: ~10 min to generate the 11 bags, ~4 min to learn the 9 models, ~30 min "
           "of mapping, wall, 2 jobs on 2 loaded cores)." % (
               time.time() - t0, len(set(id(r) for v in res.values() for r in v)) + len(val) + len(val_t1),
               sum(r["cpu_s"] for v in res.values() for r in v) + sum(r["cpu_s"] for r in val.values()) + sum(r["cpu_s"] for r in val_t1.values())), ""]
    with open(os.path.join(args.doc, "ACCURACY.md"), "w") as f:
        f.write("\n".join(md))
    with open(os.path.join(args.work, "accuracy_results.json"), "w") as f:
        json.dump({k: [{kk: vv for kk, vv in r.items() if kk != "rows"} for r in v] for k, v in res.items()}, f)
    print("\n".join(md))


if __name__ == "__main__":
    main()
