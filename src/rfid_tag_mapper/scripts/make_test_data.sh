#!/bin/bash
# Regenerates the rostest fixtures in test/data with the simulator and the model learner:
#   liu_rostest.bag     300 inventories in the Liu lab (/rfid/inventory, /tf, /tf_static, /amcl_pose, /odom at 10 Hz; LZ4)
#   liu_rostest_model.yaml  3D combined model in 0.5 m cells, learned on the separate liu_training run
# Usage: RFID_DEVEL_DIR=<devel with rfid_sim_reader, rfid_sensor_model> scripts/make_test_data.sh
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$here/../../scripts/env.sh"
devel="${RFID_DEVEL_DIR:?set RFID_DEVEL_DIR}"
rfid_source_devel
data="$here/test/data"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
"$devel/lib/rfid_sim_reader/generate_dataset" --scenario "$data/liu_rostest_scenario.yaml" --seed 7 --out "$tmp/full.bag" --quiet
# /odom thinned to 10 Hz: enough for the node's pose_source amcl between the ~1 Hz AMCL updates.
rosbag filter "$tmp/full.bag" "$tmp/filtered.bag" \
  "topic in ('/rfid/inventory', '/tf', '/tf_static', '/amcl_pose') or (topic == '/odom' and (t.to_nsec() // 20000000) % 5 == 0)"
rosbag compress --lz4 -q "$tmp/filtered.bag"
mv "$tmp/filtered.bag" "$data/liu_rostest.bag"
"$devel/lib/rfid_sim_reader/generate_dataset" --scenario liu_training --seed 100 --out "$tmp/train.bag" --quiet
"$devel/lib/rfid_sensor_model/learn_antenna_model" --bag "$tmp/train.bag" \
  --world "$RFID_ROOT/src/rfid_sim_reader/worlds/liu_lab.yaml" --out "$data/liu_rostest_model.yaml" \
  --dims 3 --type combined --cell-size 0.5
ls -la "$data"
