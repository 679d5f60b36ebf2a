#!/bin/bash
# Reproduces Heß & Röhrig's comparison on the simulator: the Heß scenario (square, clockwise, 5° to the
# grid, Mecanum) and three more NaviFloor paths, over several seeds, all three estimators; then the QEFIR
# horizon sweep on the Heß scenario. Figures (Fig. 4, 5, 6 of the paper) go to doc/, the table into
# doc/RESULTS.md, everything else into results/floor_hess/.
# The estimators' noise comes from a calibration drive, as a user would set it on their robot: for each
# seed (in the simulator, a seed is a robot: its systematic odometry scales and its antenna mount are drawn
# from it) the simulator first drives navifloor_calibration_drive, calibrate_floor fits the noise from that
# drive's odometry and polls alone, and the runs of that seed load the file (--calibration). The drive is
# a run of its own (another path, other noise draws), never one of the reported runs.
# RFID_HESS_NOISE=defaults runs the shipped defaults instead.
#   src/rfid_floor_localizer/scripts/reproduce_hess.sh [seeds (default 8)]
# Environment: RFID_DEVEL_DIR (devel folder with rfid_sim_reader and rfid_floor_localizer built),
#              RFID_JOBS (parallel runs, default 2), RFID_HESS_OUT (output folder),
#              RFID_HESS_NOISE (calibrated | defaults, default calibrated).
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
pkg="$(cd "$here/.." && pwd)"
source "$pkg/../../scripts/env.sh"
seeds="${1:-8}"
jobs="${RFID_JOBS:-2}"
out="${RFID_HESS_OUT:-$RFID_ROOT/results/floor_hess}"
bin="$RFID_DEVEL_DIR/lib"
noise="${RFID_HESS_NOISE:-calibrated}"
for b in rfid_sim_reader/generate_dataset rfid_floor_localizer/localize_floor rfid_floor_localizer/evaluate_poses rfid_floor_localizer/calibrate_floor; do
  [ -x "$bin/$b" ] || { echo "reproduce_hess: $bin/$b is missing (build rfid_sim_reader and rfid_floor_localizer)" >&2; exit 1; }
done
scenarios="navifloor_square_cw5 navifloor_square_ccw30 navifloor_circle navifloor_lawnmower"
horizons="25 50 100 200 400 800"
mkdir -p "$out"
start=$SECONDS
floor_map="$RFID_ROOT/src/rfid_floor_localizer/config/navifloor_floor.yaml"
case "$noise" in
  calibrated|defaults) ;;
  *) echo "reproduce_hess: RFID_HESS_NOISE must be calibrated or defaults, not '$noise'" >&2; exit 2;;
esac
export bin out floor_map noise
# The calibration drive of robot (seed) $1 and its fitted noise: $out/calibration_s$1.yaml.
calibrate_one() {
  set -eo pipefail
  local drive="$out/navifloor_calibration_drive_s$1.bag"
  [ -f "$drive" ] || "$bin/rfid_sim_reader/generate_dataset" --scenario navifloor_calibration_drive --seed "$1" --out "$drive" >/dev/null
  "$bin/rfid_floor_localizer/calibrate_floor" --bag "$drive" --floor-map "$floor_map" --out "$out/calibration_s$1.yaml" > "$out/calibration_s$1.log"
}
# The arguments that load robot $1's calibration (none with the shipped defaults).
calibration_args() {
  if [ "$noise" = calibrated ]; then echo "--calibration $out/calibration_s$1.yaml"; fi
}
export -f calibrate_one calibration_args
if [ "$noise" = calibrated ]; then
  seq 1 "$seeds" | xargs -P "$jobs" -n 1 bash -ec 'calibrate_one "$0"'
  echo "reproduce_hess: calibration drives done after $((SECONDS - start)) s"
else
  rm -f "$out"/calibration_s*.yaml
fi

# One run: dataset (kept if present: the generator is deterministic), the three estimators, their errors.
run_one() {
  set -eo pipefail
  local scenario="$1" seed="$2" base="$out/$1_s$2"
  [ -f "$base.bag" ] || "$bin/rfid_sim_reader/generate_dataset" --scenario "$scenario" --seed "$seed" --out "$base.bag" >/dev/null
  # shellcheck disable=SC2046  # empty or "--calibration <file>" (no spaces in $out)
  "$bin/rfid_floor_localizer/localize_floor" --bag "$base.bag" --floor-map "$floor_map" $(calibration_args "$seed") \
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
  # shellcheck disable=SC2046
  "$bin/rfid_floor_localizer/localize_floor" --bag "$base.bag" --floor-map "$floor_map" $(calibration_args "$seed") \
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
  --world "$RFID_ROOT/src/rfid_sim_reader/worlds/navifloor.yaml" --calibrations "$out"
echo "reproduce_hess: finished in $((SECONDS - start)) s"
