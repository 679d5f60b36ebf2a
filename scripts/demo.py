#!/usr/bin/python3
"""The demo: runs the three pipelines on the simulator through their offline twins and prints one table.

Each pipeline: generate a dataset with rfid_sim_reader, run the estimator's offline twin with the model
shipped in rfid_sensor_model/models (learned from the simulator's training runs), evaluate against the
simulator's ground truth. Prints each paper's headline figure beside ours and writes plots to the output
folder. Called by scripts/demo.sh after the build; usage: demo.py <devel-dir> <out-dir>
"""
import json
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEVEL = sys.argv[1]
OUT = sys.argv[2]
LIB = os.path.join(DEVEL, "lib")
MODELS = os.path.join(ROOT, "src", "rfid_sensor_model", "models")
WORLDS = os.path.join(ROOT, "src", "rfid_sim_reader", "worlds")


def tool(pkg, name):
    return os.path.join(LIB, pkg, name)


def run(cmd, capture=False):
    """Runs one step; a failing step stops the demo with its output (nothing is silently skipped)."""
    printable = " ".join(os.path.relpath(c, ROOT) if c.startswith(ROOT) else c for c in cmd)
    print(f"demo$ {printable}", flush=True)
    start = time.time()
    res = subprocess.run(cmd, stdout=subprocess.PIPE if capture else None, text=True)
    if res.returncode != 0:
        sys.exit(f"demo: step failed with exit code {res.returncode}: {printable}")
    return (res.stdout if capture else None), time.time() - start


def generate(scenario, seed):
    bag = os.path.join(OUT, "data", f"{scenario}_s{seed}.bag")
    if not os.path.exists(bag):
        run([tool("rfid_sim_reader", "generate_dataset"), "--scenario", scenario, "--seed", str(seed), "--out", bag])
    return bag


def tag_mapping(rows):
    bag = generate("liu_b110", 1)
    out_map = os.path.join(OUT, "tag_mapping", "map_3d_combined.yaml")
    os.makedirs(os.path.dirname(out_map), exist_ok=True)
    _, secs = run([tool("rfid_tag_mapper", "map_tags"), "--bag", bag, "--model",
                   os.path.join(MODELS, "liu_3d_combined.yaml"), "--out", out_map, "--dims", "3",
                   "--kld", "on", "--negative", "on", "--seed", "1"])
    text, _ = run([tool("rfid_tag_mapper", "evaluate_map"), "--map", out_map, "--world",
                   os.path.join(WORLDS, "liu_lab.yaml"), "--json"], capture=True)
    ev = json.loads(text)
    rows.append(("Tag mapping (Liu)", "2D error, both antennas, 3D combined model", "0.234 m",
                 f"{ev['2d']['mean']:.3f} m"))
    rows.append(("", "3D error with negative information", "0.40 m", f"{ev['3d']['mean']:.3f} m"))
    rows.append(("", "height error with negative information", "0.28 m", f"{ev['height']['mean']:.3f} m"))
    rows.append(("", "offline twin wall time (KLD on, 2100 inventories)", "online", f"{secs:.1f} s"))


def trajectory(rows):
    """All 13 office loops (seed 1), as the paper's Table I averages over its test runs."""
    os.makedirs(os.path.join(OUT, "trajectory"), exist_ok=True)
    pf_err, od_err, pf_final, od_final, secs = [], [], [], [], 0.0
    for loop in range(1, 14):
        name = f"loop{loop:02d}"
        bag = generate(f"vorst_office_{name}", 1)
        est = os.path.join(OUT, "trajectory", f"{name}.pf.tum")
        odo = os.path.join(OUT, "trajectory", f"{name}.odom.tum")
        _, t = run([tool("rfid_trajectory_pf", "estimate_trajectory"), "--bag", bag, "--model",
                    os.path.join(MODELS, "vorst_corridor_fingerprint.yaml"), "--out", est,
                    "--odometry-out", odo, "--particles", "1000", "--seed", "1", "--quiet"])
        secs += t
        truth = bag + ".truth.tum"
        pf = json.loads(run([tool("rfid_trajectory_pf", "evaluate_trajectory"), "--estimate", est, "--truth",
                             truth, "--json"], capture=True)[0])
        od = json.loads(run([tool("rfid_trajectory_pf", "evaluate_trajectory"), "--estimate", odo, "--truth",
                             truth, "--json"], capture=True)[0])
        for kind, ev in (("pf", pf), ("odom", od)):
            with open(os.path.join(OUT, "trajectory", f"{name}.{kind}.alignment.json"), "w") as f:
                json.dump(ev, f)
        pf_err.append(pf["mean_error"])
        od_err.append(od["mean_error"])
        pf_final.append(pf["final_deviation"])
        od_final.append(od["final_deviation"])

    def mean(v):
        return sum(v) / len(v)

    rows.append(("Trajectory (Vorst)", "residual error, N = 1000 (13 office loops, seed 1)", "0.47 m",
                 f"{mean(pf_err):.3f} m"))
    rows.append(("", "residual error, odometry alone", "1.23 m", f"{mean(od_err):.3f} m"))
    rows.append(("", "final loop deviation, N = 1000 / odometry", "0.55 / 3.40 m",
                 f"{mean(pf_final):.2f} / {mean(od_final):.2f} m"))
    rows.append(("", "offline twin wall time per loop (N = 1000)", "-", f"{secs / 13:.1f} s"))


def floor(rows):
    bag = generate("navifloor_square_cw5", 1)
    prefix = os.path.join(OUT, "floor", "square_cw5")
    os.makedirs(os.path.dirname(prefix), exist_ok=True)
    _, secs = run([tool("rfid_floor_localizer", "localize_floor"), "--bag", bag, "--floor-map",
                   os.path.join(WORLDS, "navifloor.yaml"), "--out", prefix, "--seed", "1"])
    truth = bag + ".truth.tum"
    first = True
    for est in ("mcpf", "qekf", "qefir"):
        cdf = f"{prefix}.{est}.cdf.csv"
        ev = json.loads(run([tool("rfid_floor_localizer", "evaluate_poses"), "--estimate", f"{prefix}.{est}.tum",
                             "--truth", truth, "--json", "--cdf", cdf], capture=True)[0])
        p = ev["position_m"]
        h = ev["heading_deg"]
        rows.append(("Floor grid (Heß)" if first else "", f"{est.upper()} position median / p95, heading median",
                     "CDF (Fig. 5)", f"{p['median'] * 1000:.0f} / {p['p95'] * 1000:.0f} mm, {h['median']:.2f}°"))
        first = False
    rows.append(("", "offline twin wall time (3 estimators)", "-", f"{secs:.1f} s"))


def main():
    os.makedirs(os.path.join(OUT, "data"), exist_ok=True)
    rows = []
    for stage in (tag_mapping, trajectory, floor):
        stage(rows)
    lines = ["| pipeline | figure | paper (their hardware) | ours (simulator) |", "|---|---|---|---|"]
    lines += [f"| {a} | {b} | {c} | {d} |" for a, b, c, d in rows]
    table = "\n".join(lines)
    with open(os.path.join(OUT, "results.md"), "w") as f:
        f.write(table + "\n")
    print("\n" + table + "\n")
    run([os.path.join(ROOT, "scripts", "plot_demo.py"), OUT])
    print(f"demo: results table {OUT}/results.md, plots {OUT}/tag_map.png, trajectory.png, floor_cdf.png")


if __name__ == "__main__":
    main()
