#!/bin/bash
# Headless rviz screenshot of antenna_model_view: doc/antenna_model_rviz.png. Needs a built devel space:
#   RFID_DEVEL_DIR=<devel> src/rfid_sensor_model/scripts/screenshot_antenna_model_view.sh [model.yaml]
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/../../../scripts/env.sh"
rfid_source_devel
pkg="$here/.."
model="${1:-$pkg/models/liu_3d_combined.yaml}"
out="$pkg/doc/antenna_model_rviz.png"
port=$((20000 + RANDOM % 20000))
export ROS_MASTER_URI="http://localhost:$port"
pids=()
cleanup() { for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; }
trap cleanup EXIT
roscore -p "$port" >/dev/null 2>&1 & pids+=($!)
for _ in $(seq 50); do rosnode list >/dev/null 2>&1 && break; sleep 0.2; done
rosrun rfid_sensor_model antenna_model_view _model:="$model" _min_probability:=0.3 >/dev/null 2>&1 & pids+=($!)
xvfb-run -a -s "-screen 0 1280x800x24" bash -c "rviz -d '$pkg/rviz/antenna_model.rviz' >/dev/null 2>&1 & r=\$!; sleep 12; import -window root '$out'; kill \$r" 
echo "wrote $out"
