#!/usr/bin/python3
"""Reproduces the experiments of Vorst & Zell (Sect. VI) on the simulator's Vorst scenarios.

The fingerprint model is learned on the corridor training run and the filter is tested on the 13 office
loops. Each setting runs several times with different filter seeds (the simulated data of a loop stays
the same, as the paper reran its filter on the same logs). Writes the tables into doc/RESULTS.md (between
markers) and the plots (Fig. 5, 6, 7 of the paper) as PNG into doc/; bags and per-run outputs go to
results/traj_repro/.
"""
import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import time
from multiprocessing import Pool

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PKG = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ROOT = os.path.dirname(os.path.dirname(PKG))
LOOPS = ["%02d" % i for i in range(1, 14)]
DATA_SEED = 1
TUNE_SEED = 2
HALVES = {"A": LOOPS[:6], "B": LOOPS[6:]}
AXIS_PAPER = "1.5707963"  # candidate_axis_tolerance = pi/2: every similarity candidate, as the paper (default)
AXIS_OPTION = "0.7853982"  # pi/4: the option that skips sideways revisits
# The paper's method, whatever the shipped defaults are (since issue 18 they are not the paper's): every
# run starts from these and its own flags override them (estimate_trajectory keeps the last value given).
PAPER_FLAGS = ["--similarity", "equ", "--e-min", "5", "--s-max", "1", "--candidate-min-age", "10",
               "--min-ess-ratio", "0", "--estimate", "best", "--motion-from-model", "false", "--heading-cue", "false"]


def sh(cmd):
    res = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if res.returncode != 0:
        sys.exit("failed (%d): %s\n%s" % (res.returncode, " ".join(cmd), res.stderr))
    return res.stdout


def prepare(args):
    os.makedirs(args.out, exist_ok=True)
    gen = os.path.join(args.devel, "lib/rfid_sim_reader/generate_dataset")
    learn = os.path.join(args.devel, "lib/rfid_sensor_model/learn_fingerprint_model")
    bags = {}
    train = os.path.join(args.out, "corridor_training_s%d.bag" % DATA_SEED)
    if not os.path.exists(train):
        sh([gen, "--scenario", "vorst_corridor_training", "--seed", str(DATA_SEED), "--out", train, "--quiet"])
    for loop in LOOPS:
        bag = os.path.join(args.out, "office_loop%s_s%d.bag" % (loop, DATA_SEED))
        if not os.path.exists(bag):
            sh([gen, "--scenario", "vorst_office_loop" + loop, "--seed", str(DATA_SEED), "--out", bag, "--quiet"])
        bags[loop] = bag
    # A second corridor run (simulator seed 2, same scenario) to choose parameters on: neither the model's
    # training data nor a test loop.
    tune = os.path.join(args.out, "corridor_training_s%d.bag" % TUNE_SEED)
    if not os.path.exists(tune):
        sh([gen, "--scenario", "vorst_corridor_training", "--seed", str(TUNE_SEED), "--out", tune, "--quiet"])
    bags["tune"] = tune
    model = os.path.join(args.out, "vorst_fingerprint_model.yaml")
    if not os.path.exists(model):
        sh([learn, "--bag", train, "--out", model])
    # Model check: models learned on one half of the office loops, each tested on the other half.
    for name, half in HALVES.items():
        path = os.path.join(args.out, "office_%s_fingerprint_model.yaml" % name)
        if not os.path.exists(path):
            sh([learn, "--bag", ",".join(bags[l] for l in half), "--out", path])
    return bags, model


def run_one(job):
    """One filter run: estimate, evaluate against truth (and, once per loop, the odometry baseline)."""
    devel, bag, model, out_prefix, flags, with_odometry = job
    est = out_prefix + ".tum"
    stats = out_prefix + ".stats.json"
    cmd = [os.path.join(devel, "lib/rfid_trajectory_pf/estimate_trajectory"), "--bag", bag, "--model", model,
           "--out", est, "--stats-out", stats, "--quiet"] + PAPER_FLAGS + flags
    if with_odometry:
        cmd += ["--odometry-out", out_prefix + ".odom.tum"]
    t0 = time.time()
    sh(cmd)
    wall = time.time() - t0
    evaluate = os.path.join(devel, "lib/rfid_trajectory_pf/evaluate_trajectory")
    truth = bag + ".truth.tum"
    result = json.loads(sh([evaluate, "--estimate", est, "--truth", truth, "--json"]))
    result["stats"] = json.load(open(stats))
    result["wall_s"] = wall
    if with_odometry:
        result["odometry"] = json.loads(sh([evaluate, "--estimate", out_prefix + ".odom.tum", "--truth", truth, "--json"]))
    return result


def sweep(args, pool, bags, model, name, settings, loops, runs):
    """settings: list of (label, flags). Returns {label: [result, ...]}."""
    jobs, keys = [], []
    for label, flags in settings:
        for loop in loops:
            for run in range(runs):
                prefix = os.path.join(args.out, "runs", "%s_%s_loop%s_run%d" % (name, label, loop, run))
                jobs.append((args.devel, bags[loop], model, prefix, flags + ["--seed", str(run + 1)], run == 0))
                keys.append((label, loop, run))
    os.makedirs(os.path.join(args.out, "runs"), exist_ok=True)
    results = {}
    for key, res in zip(keys, pool.map(run_one, jobs)):
        res["loop"] = key[1]
        res["seed_index"] = key[2]
        results.setdefault(key[0], []).append(res)
    return results


def mean_std(xs):
    return statistics.mean(xs), (statistics.stdev(xs) if len(xs) > 1 else 0.0)


def read_tum(path):
    pts = []
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        v = line.split()
        pts.append((float(v[0]), float(v[1]), float(v[2])))
    return pts


def align(est, truth_pts, rotation, translation):
    import math
    c, s = math.cos(rotation), math.sin(rotation)
    return [(c * x - s * y + translation[0], s * x + c * y + translation[1]) for _, x, y in est]


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--devel", default=os.environ.get("RFID_DEVEL_DIR", os.path.join(ROOT, "devel")))
    ap.add_argument("--out", default=os.path.join(ROOT, "results/traj_repro"))
    ap.add_argument("--runs", type=int, default=10, help="filter seeds per N and loop, Table I (paper: 10)")
    ap.add_argument("--runs-1000", type=int, default=10,
                    help="filter seeds per loop at N = 1000 (defaults and the axis-tolerance option)")
    ap.add_argument("--grid-runs", type=int, default=10,
                    help="filter seeds per setting and loop: Fig. 5 and 7, tuning run, model check (paper: 10)")
    ap.add_argument("--quick", action="store_true", help="1 seed everywhere, 2 grid loops: sizes the runtime")
    ap.add_argument("--grid-loops", type=int, default=13, help="loops used for the e_min x s_max grid and the λ sweep")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--replot", action="store_true", help="tables and plots from the last run's results.json")
    args = ap.parse_args()
    if args.quick:
        args.runs, args.runs_1000, args.grid_runs, args.grid_loops = 1, 1, 1, 2
        args.out = args.out.rstrip("/") + "_quick"
    t_start = time.time()
    bags, model = prepare(args)
    sub = LOOPS[: args.grid_loops]
    particles = [30, 100, 300, 1000, 3000]
    e_mins, s_maxs = [3, 5, 7, 9], [1, 2, 5]
    lambdas = [0.0, 0.1, 0.2, 0.3, 0.5]
    saved = os.path.join(args.out, "results.json")
    if args.replot:
        d = json.load(open(saved))
        res = d["res"]
        args.runs, args.runs_1000, args.grid_runs = d["runs"], d["runs_1000"], d["grid_runs"]
    else:
        res = run_all(args, bags, model, sub, particles, e_mins, s_maxs, lambdas)
        res["elapsed"] = time.time() - t_start
        json.dump({"res": res, "runs": args.runs, "runs_1000": args.runs_1000, "grid_runs": args.grid_runs},
                  open(saved, "w"))
    res["headings"] = heading_coverage(bags)
    res["density"] = fingerprint_density(bags, model)
    report(args, bags, sub, particles, e_mins, s_maxs, lambdas, res, t_start)


def run_all(args, bags, model, sub, particles, e_mins, s_maxs, lambdas):
    res = {}
    with Pool(args.jobs) as pool:
        # Table I: number of particles, all 13 loops (the paper: 5 selected data sets); N = 1000 also with
        # the candidate_axis_tolerance option π/4.
        res["table1"] = sweep(args, pool, bags, model, "N", [(str(n), ["--particles", str(n)]) for n in particles
                                                             if n != 1000], LOOPS, args.runs)
        res["table1"].update(sweep(args, pool, bags, model, "N", [("1000", ["--particles", "1000"])], LOOPS,
                                   args.runs_1000))
        res["axis1000"] = sweep(args, pool, bags, model, "axisoption", [("1000", ["--candidate-axis-tolerance",
                                                                                  AXIS_OPTION])], LOOPS, args.runs_1000)
        # Parameter choice on the tuning run (a corridor run the model was not learned from).
        res["tune_grid"] = sweep(args, pool, bags, model, "tunegrid",
                                 [("e%d_s%d" % (e, s), ["--e-min", str(e), "--s-max", str(s)])
                                  for e in e_mins for s in s_maxs], ["tune"], args.grid_runs)
        res["tune_axis"] = sweep(args, pool, bags, model, "tuneaxis",
                                 [(a, ["--candidate-axis-tolerance", a]) for a in AXES], ["tune"], args.grid_runs)
        # Fig. 5: e_min x s_max at N = 1000 on the first test loops (as the paper shows it).
        res["grid"] = sweep(args, pool, bags, model, "grid",
                            [("e%d_s%d" % (e, s), ["--e-min", str(e), "--s-max", str(s)]) for e in e_mins
                             for s in s_maxs], sub, args.grid_runs)
        # Fig. 7: rotational noise λ added to the odometry (and to the filter's model), N = 1000.
        res["rot"] = sweep(args, pool, bags, model, "rot", [("%.1f" % l, ["--rot-noise-scale", str(l)])
                                                            for l in lambdas], sub, args.grid_runs)
        # Model check: a model learned on one half of the office loops, tested on the other half.
        res["office_model"] = {}
        for name, half in HALVES.items():
            other = [l for l in LOOPS if l not in half]
            m = os.path.join(args.out, "office_%s_fingerprint_model.yaml" % name)
            for label, flags in (("default", []), ("axis", ["--candidate-axis-tolerance", AXIS_OPTION])):
                r = sweep(args, pool, bags, m, "office%s_%s" % (name, label), [(label, flags)], other, args.grid_runs)
                res["office_model"].setdefault(label, []).extend(r[label])
    return res


AXES = ["0.5235988", AXIS_OPTION, "1.0471976", AXIS_PAPER]  # pi/6, pi/4, pi/3, pi/2


def fingerprint_density(bags, model_path):
    """How many tag/antenna pairs a round holds and how many a close revisit shares, per environment: the
    paper asks for training tags "similar in density" to the test environment, because the model maps the
    absolute EQU to a distance. Close revisit: true poses < 0.5 m and < 30° apart, > 10 s apart in time.
    Also the distance the model reads for those revisits (where its p(Z = k | d) peaks, mean over them)."""
    import bisect
    import rosbag
    import yaml

    model = yaml.safe_load(open(model_path))
    step, table, k_max = model["distance_step"], model["table"], model["k_max"]

    def peak(k):
        row = table[min(k, k_max)]
        return step * max(range(len(row)), key=lambda i: row[i])

    def rounds(bag):
        truth = []
        for line in open(bag + ".truth.tum"):
            if line.startswith("#") or not line.strip():
                continue
            v = [float(x) for x in line.split()]
            truth.append((v[0], v[1], v[2], 2 * math.atan2(v[6], v[7])))
        stamps = [t[0] for t in truth]
        out = []
        for _, msg, _ in rosbag.Bag(bag).read_messages(topics=["/rfid/inventory"]):
            t = msg.header.stamp.to_sec()
            pose = truth[min(bisect.bisect_left(stamps, t), len(truth) - 1)]
            out.append((t, pose, {(r.epc, r.antenna) for r in msg.reads}))
        return out

    def stats(bag_list):
        sizes, shared = [], []
        for bag in bag_list:
            rs = rounds(bag)
            sizes += [len(r[2]) for r in rs]
            for i in range(len(rs)):
                for j in range(i):
                    a, b = rs[i], rs[j]
                    if (a[0] - b[0] > 10 and math.hypot(a[1][1] - b[1][1], a[1][2] - b[1][2]) < 0.5
                            and abs(math.remainder(a[1][3] - b[1][3], 2 * math.pi)) < math.radians(30)):
                        shared.append(len(a[2] & b[2]))
        shared.sort()
        median = shared[len(shared) // 2] if shared else 0
        peaks = [peak(k) for k in shared]
        return {"keys_per_round": statistics.mean(sizes), "close_pairs": len(shared), "close_equ_median": median,
                "close_equ_mean": statistics.mean(shared) if shared else 0.0,
                "below_k_max": sum(k < k_max for k in shared) / max(1, len(shared)),
                "model_reads_m": statistics.mean(peaks) if peaks else 0.0, "k_max": k_max}

    train = bags["tune"].replace("_s%d." % TUNE_SEED, "_s%d." % DATA_SEED)
    return {"corridor, training run (model)": stats([train]), "corridor, tuning run": stats([bags["tune"]]),
            "office, 13 test loops": stats([bags[l] for l in LOOPS])}


def heading_coverage(bags):
    """Heading change between pairs of true poses < 1 m apart and > 10 s apart, in 30° classes: which
    revisits the training data (and so the model) covers, and which the test loops need."""
    import math

    def classes(truth):
        poses, last = [], -1e9
        for line in open(truth):
            if line.startswith("#") or not line.strip():
                continue
            v = [float(x) for x in line.split()]
            if v[0] - last >= 0.7:  # about one inventory
                poses.append((v[0], v[1], v[2], 2 * math.atan2(v[6], v[7])))
                last = v[0]
        counts = [0] * 6
        for i in range(len(poses)):
            for j in range(i):
                a, b = poses[i], poses[j]
                if a[0] - b[0] > 10 and math.hypot(a[1] - b[1], a[2] - b[2]) < 1.0:
                    turn = abs((a[3] - b[3] + math.pi) % (2 * math.pi) - math.pi)
                    counts[min(5, int(turn / (math.pi / 6)))] += 1
        return counts

    out = {"training": classes(bags["tune"].replace("_s%d." % TUNE_SEED, "_s%d." % DATA_SEED) + ".truth.tum")}
    test = [0] * 6
    for loop in LOOPS:
        for k, c in enumerate(classes(bags[loop] + ".truth.tum")):
            test[k] += c
    out["test"] = test
    single = [0] * 6
    for loop in ("01", "02", "03", "04", "06", "07", "09", "11", "12", "13"):
        for k, c in enumerate(classes(bags[loop] + ".truth.tum")):
            single[k] += c
    out["single-lap test loops"] = single
    return out


def report(args, bags, sub, particles, e_mins, s_maxs, lambdas, res, t_start):
    table1, grid, rot, elapsed = res["table1"], res["grid"], res["rot"], res["elapsed"]
    lines = []
    w = lines.append
    w("<!-- reproduce_vorst: begin (generated by scripts/reproduce_vorst.py; do not edit by hand) -->")
    w("")
    w("Data: `vorst_corridor_training` (model) and `vorst_office_loop01…13` (test), simulator seed %d; "
      "parameters chosen on a second corridor run (simulator seed %d). Filter seeds: %d per loop at N = 1000 "
      "(the paper: 10), %d per loop for the other N, %d per setting and loop for the e_min × s_max grid and the "
      "λ sweep (loops %s–%s), %d on the tuning run and in the model check. The paper's method throughout (`PAPER_FLAGS`: similarity equ, "
      "e_min 5, s_max 1, N 1000, the most likely particle, no ESS guard, the motion noise of the config (not the model file's), "
      "candidate_axis_tolerance π/2 = every candidate), plus candidate_min_age 10 s, which the paper does not have. Script wall time %.0f s on %d processes."
      % (DATA_SEED, TUNE_SEED, args.runs_1000, args.runs, args.grid_runs, sub[0], sub[-1], args.grid_runs,
         elapsed, args.jobs))
    w("")
    odo = [r["odometry"] for r in table1["1000"] if "odometry" in r]
    w("### Table I — number of particles (13 loops × %d seeds, N = 1000: × %d seeds)" % (args.runs, args.runs_1000))
    w("")
    w("| N | residual error mean ± std (m) | maximum (m) | final deviation mean ± std (m) | correction step, mean of last 100 (ms) |")
    w("|---|---|---|---|---|")
    m, s = mean_std([o["mean_error"] for o in odo])
    fm, fs = mean_std([o["final_deviation"] for o in odo])
    w("| odometry alone | %.3f ± %.3f | %.3f | %.3f ± %.3f | – |" % (m, s, max(o["max_error"] for o in odo), fm, fs))
    rows = [(str(n), table1[str(n)]) for n in particles]
    rows.append(("1000, option candidate_axis_tolerance π/4", res["axis1000"]["1000"]))
    for label, rs in rows:
        m, s = mean_std([r["mean_error"] for r in rs])
        fm, fs = mean_std([r["final_deviation"] for r in rs])
        tm = statistics.mean([r["stats"]["mean_last100_correction_ms"] for r in rs])
        w("| %s | %.3f ± %.3f | %.3f | %.3f ± %.3f | %.3f |" % (label, m, s, max(r["max_error"] for r in rs), fm,
                                                              fs, tm))
    w("")
    w("Paper (Table I, real B21 data): N = 1000: 0.4706 ± 0.1492 m, max 0.8362 m, final 0.5455 ± 0.3599 m; "
      "odometry alone 1.23 m mean residual, final deviation 3.40 m mean (7.63 m max).")
    w("")
    w("Per loop, N = 1000 (mean over seeds) vs. odometry; last column: with the option candidate_axis_tolerance π/4:")
    w("")
    w("| loop | length (m) | odometry residual (m) | odometry final dev. (m) | estimate residual (m) | estimate final dev. (m) | axis π/4: residual (m) |")
    w("|---|---|---|---|---|---|---|")
    for loop in LOOPS:
        rs = [r for r in table1["1000"] if r["loop"] == loop]
        o = [r["odometry"] for r in rs if "odometry" in r][0]
        info = {}
        for line in open(bags[loop] + ".info.yaml"):
            if ":" in line and not line.startswith("#"):
                k, v = line.split(":", 1)
                info[k.strip()] = v.strip()
        paper = [r["mean_error"] for r in res["axis1000"]["1000"] if r["loop"] == loop]
        w("| %s | %.0f | %.3f | %.3f | %.3f | %.3f | %.3f |" % (loop, float(info.get("distance_m", "nan")),
                                                             o["mean_error"], o["final_deviation"],
                                                             statistics.mean(r["mean_error"] for r in rs),
                                                             statistics.mean(r["final_deviation"] for r in rs),
                                                             statistics.mean(paper)))
    w("")
    w("### Parameter choice on the tuning run (corridor, simulator seed %d; N = 1000)" % TUNE_SEED)
    w("")
    w("| e_min \\ s_max | " + " | ".join(str(s) for s in s_maxs) + " |")
    w("|---" * (len(s_maxs) + 1) + "|")
    for e in e_mins:
        w("| %d | " % e + " | ".join("%.3f" % statistics.mean(r["mean_error"] for r in res["tune_grid"]["e%d_s%d" % (e, s)])
                                     for s in s_maxs) + " |")
    w("")
    w("| candidate_axis_tolerance | " + " | ".join("%.0f°" % math.degrees(float(a)) for a in AXES) + " |")
    w("|---" * (len(AXES) + 1) + "|")
    w("| tuning run, mean residual (m) | " + " | ".join(
        "%.3f" % statistics.mean(r["mean_error"] for r in res["tune_axis"][a]) for a in AXES) + " |")
    w("")
    w("Odometry alone on the tuning run: %.3f m." % res["tune_grid"]["e5_s1"][0]["odometry"]["mean_error"])
    w("")
    w("### Which revisits the model knows: heading change of true poses < 1 m and > 10 s apart")
    w("")
    w("| data | pairs | 0–30° | 30–60° | 60–90° | 90–120° | 120–150° | 150–180° |")
    w("|---|---|---|---|---|---|---|---|")
    for name, counts in res["headings"].items():
        n = max(1, sum(counts))
        w("| %s | %d | " % (name, sum(counts)) + " | ".join("%.0f %%" % (100.0 * c / n) for c in counts) + " |")
    w("")
    w("### Tag density: what a round holds and what a close revisit shares")
    w("")
    k_max = next(iter(res["density"].values()))["k_max"]
    w("| data | keys (tag/antenna pairs) per round | close revisits (< 0.5 m, < 30°) | EQU of a close revisit, median / mean | share with EQU < k_max = %d | distance the corridor model reads for them, mean (m) |" % k_max)
    w("|---|---|---|---|---|---|")
    for name, d in res["density"].items():
        w("| %s | %.1f | %d | %d / %.1f | %.0f %% | %.2f |" % (name, d["keys_per_round"], d["close_pairs"],
                                                         d["close_equ_median"], d["close_equ_mean"],
                                                         100.0 * d["below_k_max"], d["model_reads_m"]))
    w("")
    w("(The distance read is where p(Z = k | d) peaks for each revisit's k; row k_max pools every k >= k_max.)")
    w("")
    w("### Model check: fingerprint model learned on office loops (cross-validated halves, N = 1000)")
    w("")
    w("| model | candidates | residual mean ± std (m) | final deviation (m) |")
    w("|---|---|---|---|")
    halves_test = {h: [l for l in LOOPS if l not in half] for h, half in HALVES.items()}
    same = [r for r in table1["1000"] if r["seed_index"] < args.grid_runs]
    same_axis = [r for r in res["axis1000"]["1000"] if r["seed_index"] < args.grid_runs]
    for label, rs in (("corridor (shipped)", same), ("corridor, axis", same_axis),
                      ("office, other half", res["office_model"]["default"]),
                      ("office, other half, axis", res["office_model"]["axis"])):
        m, s = mean_std([r["mean_error"] for r in rs])
        w("| %s | %s | %.3f ± %.3f | %.3f |" % (label.split(",")[0], "axis π/4" if "axis" in label else "every",
                                                m, s, statistics.mean(r["final_deviation"] for r in rs)))
    w("")
    w("(Halves: loops %s and %s; each half's model is tested on the other half; %d seeds.)"
      % ("–".join([halves_test["B"][0], halves_test["B"][-1]]), "–".join([halves_test["A"][0], halves_test["A"][-1]]),
         args.grid_runs))
    w("")
    w("### Fig. 5 — e_min × s_max (N = 1000), mean residual error (m)")
    w("")
    w("| e_min \\ s_max | " + " | ".join(str(s) for s in s_maxs) + " |")
    w("|---" * (len(s_maxs) + 1) + "|")
    for e in e_mins:
        w("| %d | " % e + " | ".join("%.3f" % statistics.mean(r["mean_error"] for r in grid["e%d_s%d" % (e, s)])
                                     for s in s_maxs) + " |")
    w("")
    w("### Fig. 7 — rotational odometry noise λ (N = 1000)")
    w("")
    w("| λ | residual error mean (m) | final deviation mean ± std (m) | odometry residual (m) | odometry final dev. (m) |")
    w("|---|---|---|---|---|")
    for l in lambdas:
        rs = rot["%.1f" % l]
        fm, fs = mean_std([r["final_deviation"] for r in rs])
        od = [r["odometry"] for r in rs if "odometry" in r]
        w("| %.1f | %.3f | %.3f ± %.3f | %.3f | %.3f |" % (l, statistics.mean(r["mean_error"] for r in rs), fm, fs,
                                                      statistics.mean(o["mean_error"] for o in od),
                                                      statistics.mean(o["final_deviation"] for o in od)))
    w("")
    w("### Table II — mean time of the last 100 correction steps")
    w("")
    w("| N | " + " | ".join(str(n) for n in particles) + " |")
    w("|---" * (len(particles) + 1) + "|")
    w("| this filter (ms) | " + " | ".join(
        "%.3f" % statistics.mean(r["stats"]["mean_last100_correction_ms"] for r in table1[str(n)]) for n in particles) + " |")
    w("| whole run, wall (s) | " + " | ".join(
        "%.2f" % statistics.mean(r["wall_s"] for r in table1[str(n)]) for n in particles) + " |")
    w("| paper, 3 GHz (ms) | 0.9 | 1.0 | 1.1 | 1.6 | 3.4 |")
    w("")
    w("Plots: `doc/fig5_emin_smax.png`, `doc/fig6_trajectories.png`, `doc/fig7_rot_noise.png`.")
    w("")
    w("<!-- reproduce_vorst: end -->")
    block = "\n".join(lines) + "\n"
    print(block)
    if args.quick:  # sizing run: doc/ stays as it is
        print("reproduce_vorst --quick: done in %.0f s (doc/ not written)" % (time.time() - t_start))
        return

    results_md = os.path.join(PKG, "doc/RESULTS.md")
    text = open(results_md).read() if os.path.exists(results_md) else "# rfid_trajectory_pf results\n\n"
    begin, end = "<!-- reproduce_vorst: begin", "<!-- reproduce_vorst: end -->"
    if begin in text and end in text:
        text = text[: text.index(begin)] + block.rstrip("\n") + text[text.index(end) + len(end):]
    else:
        text = text.rstrip("\n") + "\n\n## Reproduction of Vorst & Zell (scripts/reproduce_vorst.sh)\n\n" + block
    open(results_md, "w").write(text)

    # Fig. 5
    fig, ax = plt.subplots(figsize=(6, 4))
    for s in s_maxs:
        ax.plot(e_mins, [statistics.mean(r["mean_error"] for r in grid["e%d_s%d" % (e, s)]) for e in e_mins],
                marker="o", label="s_max = %d" % s)
    ax.set_xlabel("e_min")
    ax.set_ylabel("mean residual error (m)")
    ax.set_title("Fig. 5: similarity candidates (N = 1000)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(PKG, "doc/fig5_emin_smax.png"), dpi=110)
    # Fig. 7
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.errorbar(lambdas, [mean_std([r["final_deviation"] for r in rot["%.1f" % l]])[0] for l in lambdas],
                yerr=[mean_std([r["final_deviation"] for r in rot["%.1f" % l]])[1] for l in lambdas],
                marker="o", capsize=3, label="filter, final deviation")
    ax.plot(lambdas, [statistics.mean(r["odometry"]["final_deviation"] for r in rot["%.1f" % l] if "odometry" in r)
                      for l in lambdas], marker="s", label="odometry, final deviation")
    ax.plot(lambdas, [statistics.mean(r["mean_error"] for r in rot["%.1f" % l]) for l in lambdas], marker="^",
            label="filter, mean residual")
    ax.set_xlabel("λ (added rotational noise, std λ·|Δθ|)")
    ax.set_ylabel("m")
    ax.set_title("Fig. 7: increased rotational noise (N = 1000)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(PKG, "doc/fig7_rot_noise.png"), dpi=110)
    # Fig. 6: seed 1 at N = 1000 on the loop the filter improves most and on the median loop.
    rs = [r for r in table1["1000"] if "odometry" in r]
    best = max(rs, key=lambda r: r["odometry"]["mean_error"] - r["mean_error"])
    median = sorted(rs, key=lambda r: r["mean_error"])[len(rs) // 2]
    fig, axes = plt.subplots(2, 2, figsize=(12, 10))
    for row, pick in enumerate((best, median)):
        loop = pick["loop"]
        prefix = os.path.join(args.out, "runs", "N_1000_loop%s_run0" % loop)
        truth = [(float(v[1]), float(v[2])) for v in
                 (l.split() for l in open(bags[loop] + ".truth.tum") if l.strip() and not l.startswith("#"))]
        est = align(read_tum(prefix + ".tum"), truth, pick["rotation"], pick["translation"])
        o = pick["odometry"]
        odo = align(read_tum(prefix + ".odom.tum"), truth, o["rotation"], o["translation"])
        for ax, traj, label, err in ((axes[row][0], odo, "odometry", o["mean_error"]),
                                     (axes[row][1], est, "estimate (N = 1000)", pick["mean_error"])):
            ax.plot([p[0] for p in truth], [p[1] for p in truth], "k-", lw=1.5, label="truth")
            ax.plot([p[0] for p in traj], [p[1] for p in traj], "-", lw=1.2, label=label)
            ax.plot(traj[0][0], traj[0][1], "go")
            ax.plot(traj[-1][0], traj[-1][1], "rx")
            ax.set_title("loop %s (%s): %s, mean residual %.2f m" % (loop, "largest gain" if row == 0 else "median",
                                                                    label, err))
            ax.set_aspect("equal")
            ax.grid(True, alpha=0.3)
            ax.legend(loc="upper right", fontsize=8)
            ax.set_xlabel("x (m)")
            ax.set_ylabel("y (m)")
    fig.suptitle("Fig. 6: truth vs. odometry (left) and vs. the estimated trajectory (right), aligned; "
                 "o start, x end")
    fig.tight_layout()
    fig.savefig(os.path.join(PKG, "doc/fig6_trajectories.png"), dpi=100)
    print("reproduce_vorst: done in %.0f s" % (time.time() - t_start))


if __name__ == "__main__":
    main()
