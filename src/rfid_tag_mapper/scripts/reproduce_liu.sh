#!/bin/bash
# Reproduces Table I, Fig. 4a/b/c and Fig. 5 of Liu, Koch & Zell on the simulator's Liu scenarios.
#   RFID_DEVEL_DIR=<devel with rfid_sim_reader, rfid_sensor_model, rfid_tag_mapper> \
#     src/rfid_tag_mapper/scripts/reproduce_liu.sh [--quick] [--logs n]
# Bags, models and maps go to results/liu_repro/ or $RFID_LIU_WORK (not committed; bags and models found
# there are reused, so a fresh folder relearns the models); tables to doc/REPRODUCTION.md, plots to doc/liu_*.png. Runtime: ~4 min on 2 cores (--quick: ~2 min).
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$here/../../scripts/env.sh"
devel="${RFID_DEVEL_DIR:?set RFID_DEVEL_DIR to a devel folder with the three packages built}"
quick=()
logs=2
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=(--quick); logs=1 ;;
    --logs) logs="$2"; shift ;;
    *) echo "usage: $0 [--quick] [--logs n]" >&2; exit 2 ;;
  esac
  shift
done
work="${RFID_LIU_WORK:-$RFID_ROOT/results/liu_repro}"  # RFID_LIU_WORK: another folder (fresh models)
mkdir -p "$work"
world="$RFID_ROOT/src/rfid_sim_reader/worlds/liu_lab.yaml"
gen="$devel/lib/rfid_sim_reader/generate_dataset"
learn="$devel/lib/rfid_sensor_model/learn_antenna_model"

generate() {  # scenario seed out
  [ -f "$work/$3" ] || "$gen" --scenario "$1" --seed "$2" --out "$work/$3" --quiet
}
echo "reproduce_liu: generating bags in $work"
generate liu_training 100 train.bag &
pid=$!
b110=()
for i in $(seq 1 "$logs"); do generate liu_b110 "$i" "b110_s$i.bag"; b110+=("$work/b110_s$i.bag"); done
generate liu_b070 1 b070_s1.bag
generate liu_b030 1 b030_s1.bag
wait $pid
echo "reproduce_liu: learning the antenna models on the training run"
for dims in 2 3; do
  for type in detection combined; do
    m="$work/model_${dims}d_${type}.yaml"
    [ -f "$m" ] || "$learn" --bag "$work/train.bag" --world "$world" --out "$m" --dims "$dims" --type "$type" >/dev/null
  done
done
/usr/bin/python3 "$here/scripts/reproduce_liu.py" --work "$work" --world "$world" --doc "$here/doc" \
  --map-tags "$devel/lib/rfid_tag_mapper/map_tags" --evaluate-map "$devel/lib/rfid_tag_mapper/evaluate_map" \
  --b110 "${b110[@]}" --b070 "$work/b070_s1.bag" --b030 "$work/b030_s1.bag" "${quick[@]}"
