#!/bin/bash
# Replay agreement: for each pipeline, generates a short bag with the simulator, runs the offline twin on it
# (map_tags, estimate_trajectory, localize_floor) and replay.launch with the same seed and parameters, and
# checks that both give the same result (agreement/compare_replay.py; tolerance 1 mm); then plays the same bag
# in a loop (agreement/replay_loop.test) and checks that the estimator counts the jumps back and goes on.
# Usage: launch/test/replay_agreement.sh <results-dir> [tag_mapping|tag_mapping_amcl|trajectory|floor ...]
#   default: all four. tag_mapping_amcl: the tag mapping bag with pose_source amcl (/amcl_pose composed with
#   /odom and the static base -> antenna tf) in both: TagMapperPipeline makes the node and map_tags process
#   each round once odometry reaches its stamp, with the AMCL updates recorded before it, so both compose the
#   same poses (tolerance 1 mm as for tf; no loop run, the tf one covers the jumps). Both run with
#   amcl_latency 0.5 s and tf_wait 5 s. Why: the bag's AMCL updates are stamped on odometry ticks and
#   recorded right after that tick's /odom, so the update a round uses precedes the odometry that covers the
#   round by one tick (20 ms, 5 ms of wall time at 4x); /amcl_pose and /odom are separate connections, and on a
#   loaded machine the node got them in the other order (2 of 3 runs failed: 0.72 m, 0.11 m), and once a round
#   went before its odometry (tf_wait 0.5 s = 125 ms wall: 10 reads without a pose). amcl_latency 0.5 s makes
#   the round wait for odometry 0.5 s past it (125 ms of wall time for the AMCL update to arrive); map_tags sees
#   the bag in order, so neither value changes its map except at the bag's end, which the cut (rounds end 2.5 s
#   before the poses) keeps out. Raised to 2.0 s (500 ms of wall time) after the ASan stage of a clean-clone run
#   failed once at 0.5 s (0.17 m apart: the slower sanitized node took an AMCL update after the round it
#   precedes). Since then a round also ends its wait as soon as an AMCL update stamped at or after it has
#   arrived (updates arrive in stamp order, so the one it composes is final): amcl_latency only bounds the
#   wait where AMCL does not update (a robot standing still), and 2 s costs no time here. The floor node and localize_floor share one processing order (FloorPipeline: inputs
#   wait reorder_delay = 0.1 s of stamp time, then run in stamp order), so arrival order does not matter.
# Needs a devel space with every package (RFID_DEVEL_DIR, default devel/). Bags go to results/launch_tests/.
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
results="${1:?usage: $0 <results-dir> [pipeline ...]}"
shift
pipelines=("$@")
[ ${#pipelines[@]} -eq 0 ] && pipelines=(tag_mapping tag_mapping_amcl trajectory floor)
source "$root/scripts/env.sh"
rfid_source_devel
mkdir -p "$results"
results="$(cd "$results" && pwd)"
work="$root/results/launch_tests"
mkdir -p "$work"
lib="$RFID_DEVEL_DIR/lib"
seed=5

# generate <scenario> <seconds> <out.bag>: the first <seconds> of a simulated run; inventories and floor reads
# stop 2.5 s earlier than poses and odometry (more than the longest pose wait below, amcl_latency 2 s). Why: a live node handles a round once ROS time has passed its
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
        if topic in rounds and t.to_sec() > start + seconds - 2.5:
            continue
        out.write(topic, msg, t, raw=True, connection_header=header)
PY
  rm -f "$out.full.bag" "$out.full.bag.truth.tum" "$out.full.bag.info.yaml"
}

status=0
for p in "${pipelines[@]}"; do
  start=$SECONDS
  extra=()
  pipeline="$p"
  loop=true
  case "$p" in
    tag_mapping|tag_mapping_amcl)
      # Both read config/tag_mapper.yaml (the node through tag_mapper.xml, map_tags with --config).
      rate=4
      pose_source=tf
      twin=()
      if [ "$p" = tag_mapping_amcl ]; then
        pose_source=amcl; pipeline=tag_mapping; loop=false
        extra=(pose_source:=amcl tf_wait:=5.0 amcl_latency:=2.0); twin=(--tf_wait 5.0 --amcl_latency 2.0)
      fi
      bag="$work/agreement_liu.bag"; expected="$work/agreement_liu.$pose_source.offline.yaml"
      [ -f "$bag" ] && [ "$p" = tag_mapping_amcl ] || generate "$root/src/rfid_tag_mapper/test/data/liu_rostest_scenario.yaml" 60 "$bag"
      "$lib/rfid_tag_mapper/map_tags" --bag "$bag" --config "$root/src/rfid_tag_mapper/config/tag_mapper.yaml" \
        --model_file "$root/src/rfid_sensor_model/models/liu_3d_combined.yaml" --pose_source "$pose_source" \
        "${twin[@]}" --out "$expected" --seed 0 2>&1 | tail -n 1 ;;
    trajectory)
      # A round whose odometry has not arrived yet is processed with older odometry once a later round is
      # odometry_wait newer. At 4x, the default 2 s of stamp time is 0.5 s of wall time: on a loaded machine the
      # /odom connection lagged that much once (3 of 4 suites passed; 5 cm off from there on). The live run
      # waits 10 s; the offline twin sees every odometry message in time either way.
      extra=(odometry_wait:=10.0)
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
       pipeline:="$pipeline" bag:="$bag" expected:="$expected" rate:="$rate" "${extra[@]}"; then
    echo "replay_agreement.sh: $p: PASS ($((SECONDS - start)) s)"
  else
    echo "replay_agreement.sh: $p: FAIL ($((SECONDS - start)) s)" >&2
    status=1
  fi
  # The same bag once more, played in a loop: time jumps back at every restart (replay_loop.test).
  [ "$loop" = true ] || continue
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
