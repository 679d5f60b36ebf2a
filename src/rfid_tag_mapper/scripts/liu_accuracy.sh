#!/bin/bash
# Why is the Liu mapping error on the simulator about twice the paper's? Experiments of doc/ACCURACY.md:
# oracle antenna models (more training data, in-sample), true antenna poses, decorrelation
# (min_update_distance, likelihood exponent) chosen on a held-out validation run, per-tag error
# distribution, and a diagnostic with the simulator's per-tag radio effects switched off in the scenario.
#   RFID_DEVEL_DIR=<devel with rfid_sim_reader, rfid_sensor_model, rfid_tag_mapper> \
#     src/rfid_tag_mapper/scripts/liu_accuracy.sh [--data-only] [--jobs n]
# Bags, models and maps go to results/liu_acc/ (not committed); the report to doc/ACCURACY.md.
# RFID_GEN overrides the generate_dataset binary. Runtime: ~40 min wall on 2 loaded cores.
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$here/../../scripts/env.sh"
devel="${RFID_DEVEL_DIR:?set RFID_DEVEL_DIR to a devel folder with the three packages built}"
data_only=0
jobs=2
while [ $# -gt 0 ]; do
  case "$1" in
    --data-only) data_only=1 ;;
    --jobs) jobs="$2"; shift ;;
    *) echo "usage: $0 [--data-only] [--jobs n]" >&2; exit 2 ;;
  esac
  shift
done
work="$RFID_ROOT/results/liu_acc"
mkdir -p "$work/scenarios"
world="$RFID_ROOT/src/rfid_sim_reader/worlds/liu_lab.yaml"
scen="$RFID_ROOT/src/rfid_sim_reader/scenarios"
gen="${RFID_GEN:-$devel/lib/rfid_sim_reader/generate_dataset}"
learn="$devel/lib/rfid_sensor_model/learn_antenna_model"

# Diagnostic scenarios (never used for a headline number): the shipped Liu scenarios with the simulator's
# per-tag radio effects that an antenna-frame model cannot represent switched off through the scenario's
# reader parameters: "noshadow" = no spatially correlated per-tag shadowing; "ideal" = additionally no
# tag-to-tag mounting-loss spread and an isotropic tag (dipole pattern floor 0 dB). The simulator's code is
# not changed; these are inputs of the same simulator.
/usr/bin/python3 - "$scen" "$work/scenarios" <<'PY'
import sys, yaml
src, dst = sys.argv[1], sys.argv[2]
variants = {"noshadow": {"shadowing_sigma_db": 0},
            "ideal": {"shadowing_sigma_db": 0, "mounting_loss_sigma_db": 0, "tag_pattern_floor_db": 0}}
for base in ("liu_training", "liu_b110"):
    with open("%s/%s.yaml" % (src, base)) as f:
        s = yaml.safe_load(f)
    for v, params in variants.items():
        t = yaml.safe_load(yaml.safe_dump(s))
        t["name"] = "%s_%s" % (base, v)
        t["description"] = "diagnostic: %s with %s" % (base, params)
        t["uhf_reader"].setdefault("parameters", {}).update(params)
        with open("%s/%s_%s.yaml" % (dst, base, v), "w") as f:
            yaml.safe_dump(t, f, sort_keys=False)
    # Five times the training data: the same route driven for 15000 inventories.
    t = yaml.safe_load(yaml.safe_dump(s))
    if base == "liu_training":
        t["name"] = "liu_training_long"
        t["min_inventories"] = 15000
        t["max_duration"] = 36000
        with open("%s/liu_training_long.yaml" % dst, "w") as f:
            yaml.safe_dump(t, f, sort_keys=False)
PY

generate() {  # scenario seed out
  [ -f "$work/$3" ] || "$gen" --scenario "$1" --seed "$2" --out "$work/$3" --quiet
}
echo "liu_accuracy: generating bags in $work"
# Training (seed 100, as reproduce_liu.sh), validation (training route, seed 200: held out, a different
# route than the test logs), test logs (liu_b110 seeds 1, 2, as reproduce_liu.sh).
generate liu_training 100 train_s100.bag
generate liu_training 200 val_s200.bag
generate liu_b110 1 b110_s1.bag
generate liu_b110 2 b110_s2.bag
generate "$work/scenarios/liu_training_long.yaml" 101 train_long_s101.bag
for v in noshadow ideal; do
  generate "$work/scenarios/liu_training_$v.yaml" 100 "train_${v}_s100.bag"
  generate "$work/scenarios/liu_b110_$v.yaml" 1 "b110_${v}_s1.bag"
  generate "$work/scenarios/liu_b110_$v.yaml" 2 "b110_${v}_s2.bag"
done
[ $data_only -eq 1 ] && exit 0

echo "liu_accuracy: learning antenna models (3D combined)"
learn_model() {  # out bags [extra args]
  local out="$work/$1" bags="$2"
  shift 2
  [ -f "$out" ] || "$learn" --bag "$bags" --world "$world" --out "$out" --dims 3 --type combined "$@" >/dev/null
}
learn_model model_base.yaml "$work/train_s100.bag"
learn_model model_base_truth.yaml "$work/train_s100.bag" --pose-topic /ground_truth/odom
learn_model model_more_truth.yaml "$work/train_s100.bag,$work/train_long_s101.bag" --pose-topic /ground_truth/odom
for s in 1 2; do
  learn_model "model_insample_s$s.yaml" "$work/b110_s$s.bag" --pose-topic /ground_truth/odom
done
for v in noshadow ideal; do learn_model "model_$v.yaml" "$work/train_${v}_s100.bag"; done
# Wider RSS densities (lower bound of the per-cell RSS standard deviation; learner default 1 dB): tempers
# only the RSS part of the combined model. Chosen, like the estimator options, on the validation run.
for sd in 3 6; do learn_model "model_rssstd$sd.yaml" "$work/train_s100.bag" --min-rss-std "$sd"; done

/usr/bin/python3 "$here/scripts/liu_accuracy.py" --work "$work" --world "$world" --doc "$here/doc" \
  --map-tags "$devel/lib/rfid_tag_mapper/map_tags" --evaluate-map "$devel/lib/rfid_tag_mapper/evaluate_map" \
  --jobs "$jobs"
