#!/bin/bash
# Reproduces Heß & Röhrig's comparison on the simulator: the Heß scenario (square, clockwise, 5° to the
# grid, Mecanum) and three more NaviFloor paths, over several seeds, all three estimators; then the QEFIR
# horizon sweep on the Heß scenario. Figures (Fig. 4, 5, 6 of the paper) go to doc/, the table into
# doc/RESULTS.md, everything else into results/floor_hess/.
#   src/rfid_floor_localizer/scripts/reproduce_hess.sh [seeds (default 8)]
# Environment: RFID_DEVEL_DIR (devel folder with rfid_sim_reader and rfid_floor_localizer built),
#              RFID_JOBS (parallel runs, default 2), RFID_HESS_OUT (output folder).
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
pkg="$(cd "$here/.." && pwd)"
source "$pkg/../../scripts/env.sh"
seeds="${1:-8}"
jobs="${RFID_JOBS:-2}"
out="${RFID_HESS_OUT:-$RFID_ROOT/results/floor_hess}"
bin="$RFID_DEVEL_DIR/lib"
for b in rfid_sim_reader/generate_dataset rfid_floor_localizer/localize_floor rfid_floor_localizer/evaluate_poses; do
  [ -x "$bin/$b" ] || { echo "reproduce_hess: $bin/$b is missing (build rfid_sim_reader and rfid_floor_localizer)" >&2; exit 1; }
done
scenarios="navifloor_square_cw5 navifloor_square_ccw30 navifloor_circle navifloor_lawnmower"
horizons="25 50 100 200 400 800"
mkdir -p "$out"
start=$SECONDS
export bin out

# One run: dataset (kept if present: the generator is deterministic), the three estimators, their errors.
run_one() {
  set -eo pipefail
  local scenario="$1" seed="$2" base="$out/$1_s$2"
  [ -f "$base.bag" ] || "$bin/rfid_sim_reader/generate_dataset" --scenario "$scenario" --seed "$seed" --out "$base.bag" >/dev/null
  "$bin/rfid_floor_localizer/localize_floor" --bag "$base.bag" --floor-map "$RFID_ROOT/src/rfid_floor_localizer/config/navifloor_floor.yaml" \
    --out "$base" --seed "$seed" > "$base.log"
  for e in mcpf qekf qefir; do
    "$bin/rfid_floor_localizer/evaluate_poses" --estimate "$base.$e.tum" --truth "$base.bag.truth.tum" --json \
      --series "$base.$e.series.csv" > "$base.$e.json"
  done
}
# The QEFIR alone with horizon N on the Heß scenario.
run_horizon() {
  set -eo pipefail
  local seed="$1" n="$2" base="$out/navifloor_square_cw5_s$1"
  "$bin/rfid_floor_localizer/localize_floor" --bag "$base.bag" --floor-map "$RFID_ROOT/src/rfid_floor_localizer/config/navifloor_floor.yaml" \
    --out "$base.N$n" --estimators qefir --qefir-horizon "$n" --quiet
  "$bin/rfid_floor_localizer/evaluate_poses" --estimate "$base.N$n.qefir.tum" --truth "$base.bag.truth.tum" --json > "$base.N$n.qefir.json"
}
export -f run_one run_horizon

for s in $scenarios; do for seed in $(seq 1 "$seeds"); do echo "$s $seed"; done; done |
  xargs -P "$jobs" -n 2 bash -ec 'run_one "$0" "$1"'
echo "reproduce_hess: estimators done after $((SECONDS - start)) s"
for seed in $(seq 1 "$seeds"); do for n in $horizons; do echo "$seed $n"; done; done |
  xargs -P "$jobs" -n 2 bash -ec 'run_horizon "$0" "$1"'
echo "reproduce_hess: horizon sweep done after $((SECONDS - start)) s"
/usr/bin/python3 "$here/reproduce_hess.py" --results "$out" --doc "$pkg/doc" --seeds "$seeds" \
  --scenarios $scenarios --horizons $horizons \
  --world "$RFID_ROOT/src/rfid_sim_reader/worlds/navifloor.yaml"
echo "reproduce_hess: finished in $((SECONDS - start)) s"
