#!/bin/bash
# Replay agreement: for each pipeline, generates a short bag with the simulator, runs the offline twin on it
# (map_tags, estimate_trajectory, localize_floor) and replay.launch with the same seed and parameters, and
# checks that both give the same result (agreement/compare_replay.py; tolerance 1 mm); then plays the same bag
# in a loop (agreement/replay_loop.test) and checks that the estimator counts the jumps back and goes on.
# Usage: launch/test/replay_agreement.sh <results-dir> [tag_mapping|trajectory|floor ...]
#   default: all three. The floor node and localize_floor share one processing order (FloorPipeline: inputs
#   wait reorder_delay = 0.1 s of stamp time, then run in stamp order), so arrival order does not matter.
# Needs a devel space with every package (RFID_DEVEL_DIR, default devel/). Bags go to results/launch_tests/.
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
results="${1:?usage: $0 <results-dir> [pipeline ...]}"
shift
pipelines=("$@")
[ ${#pipelines[@]} -eq 0 ] && pipelines=(tag_mapping trajectory floor)
source "$root/scripts/env.sh"
rfid_source_devel
mkdir -p "$results"
results="$(cd "$results" && pwd)"
work="$root/results/launch_tests"
mkdir -p "$work"
lib="$RFID_DEVEL_DIR/lib"
seed=5

# generate <scenario> <seconds> <out.bag>: the first <seconds> of a simulated run; inventories and floor reads
# stop 1 s earlier than poses and odometry. Why: a live node handles a round once ROS time has passed its
# stamp by the estimator's pose wait (the tag mapper's tf_wait, 0.5 s) or poses after it have arrived, and
# the replayed clock stops with the bag, so a round in the bag's last 0.5 s would never be handled live
# while the offline twin handles it (reported; the tag mapper could flush pending rounds on save/shutdown).
generate() {
  local scenario="$1" seconds="$2" out="$3"
  "$lib/rfid_sim_reader/generate_dataset" --scenario "$scenario" --seed "$seed" --out "$out.full.bag" --quiet
  /usr/bin/python3 - "$out.full.bag" "$out" "$seconds" <<'PY'
import sys
import rosbag
import rospy
src, dst, seconds = sys.argv[1], sys.argv[2], float(sys.argv[3])
rounds = ("/rfid/inventory", "/rfid/floor_reads")
with rosbag.Bag(src) as bag, rosbag.Bag(dst, "w") as out:
    start = bag.get_start_time()
    end = rospy.Time.from_sec(start + seconds)
    for topic, msg, t, header in bag.read_messages(end_time=end, raw=True, return_connection_header=True):
        if topic in rounds and t.to_sec() > start + seconds - 1.0:
            continue
        out.write(topic, msg, t, raw=True, connection_header=header)
PY
  rm -f "$out.full.bag" "$out.full.bag.truth.tum" "$out.full.bag.info.yaml"
}

status=0
for p in "${pipelines[@]}"; do
  start=$SECONDS
  extra=()
  case "$p" in
    tag_mapping)
      rate=4
      bag="$work/agreement_liu.bag"; expected="$work/agreement_liu.offline.yaml"
      generate "$root/src/rfid_tag_mapper/test/data/liu_rostest_scenario.yaml" 60 "$bag"
      "$lib/rfid_tag_mapper/map_tags" --bag "$bag" --model "$root/src/rfid_sensor_model/models/liu_3d_combined.yaml" \
        --out "$expected" --seed 0 2>&1 | tail -n 1 ;;
    trajectory)
      rate=4
      bag="$work/agreement_vorst.bag"; expected="$work/agreement_vorst.offline.tum"
      generate vorst_office_loop01 60 "$bag"
      "$lib/rfid_trajectory_pf/estimate_trajectory" --bag "$bag" \
        --model "$root/src/rfid_sensor_model/models/vorst_corridor_fingerprint.yaml" --out "$expected" --seed 1 --quiet ;;
    floor)
      # A poll that reaches the node after odometry more than reorder_delay newer is too late for stamp
      # order (counted as from_past). Under ASan and load the reads and odometry connections drift apart
      # by more than the default 0.1 s (seen once under ASan: MCPF 1.2 cm off, QEKF/QEFIR equal, as when a late
      # no-tag poll is lost: only the MCPF uses those), so the
      # live run waits 1 s; the offline twin sees every input in time either way.
      extra=(reorder_delay:=1.0)
      rate=1
      bag="$work/agreement_navifloor.bag"; expected="$work/agreement_navifloor.offline"
      generate navifloor_square_cw5 20 "$bag"
      "$lib/rfid_floor_localizer/localize_floor" --bag "$bag" \
        --floor-map "$root/src/rfid_floor_localizer/config/navifloor_floor.yaml" \
        --config "$root/src/rfid_floor_localizer/config/floor_localizer.yaml" --out "$expected" --seed 1 --quiet ;;
    *) echo "replay_agreement.sh: unknown pipeline '$p'" >&2; exit 2 ;;
  esac
  if rostest --pkgdir="$root/launch" --package=launch --results-base-dir="$results" \
       --results-filename="replay_agreement_$p.xml" "$here/agreement/replay_agreement.test" \
       pipeline:="$p" bag:="$bag" expected:="$expected" rate:="$rate" "${extra[@]}"; then
    echo "replay_agreement.sh: $p: PASS ($((SECONDS - start)) s)"
  else
    echo "replay_agreement.sh: $p: FAIL ($((SECONDS - start)) s)" >&2
    status=1
  fi
  # The same bag once more, played in a loop: time jumps back at every restart (replay_loop.test).
  start=$SECONDS
  if rostest --pkgdir="$root/launch" --package=launch --results-base-dir="$results" \
       --results-filename="replay_loop_$p.xml" "$here/agreement/replay_loop.test" \
       pipeline:="$p" bag:="$bag" rate:="$rate"; then
    echo "replay_agreement.sh: $p loop: PASS ($((SECONDS - start)) s)"
  else
    echo "replay_agreement.sh: $p loop: FAIL ($((SECONDS - start)) s)" >&2
    status=1
  fi
done
exit $status
