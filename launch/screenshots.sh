#!/bin/bash
# Renders each simulator pipeline in rviz under Xvfb and saves a screenshot to doc/screenshots/<pipeline>.png.
# Usage: launch/screenshots.sh [tag_mapping|trajectory|floor|store ...]   (default: the first three; store:
# STORE_MAP_DIR=<dir with shard_<i>.yaml> [STORE_SHARDS=n], see launch/store_map_view.launch)
# Environment: RFID_DEVEL_DIR (devel space with all packages), SHOT_SECONDS_<PIPELINE> (wall-clock seconds
# before the shot) and SHOT_SPEED_<PIPELINE> (simulated time per wall-clock second; defaults below), SHOT_SEED (1). Starts roslaunch on a free port inside xvfb-run
# and stops it by its PID.
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
source "$root/scripts/env.sh"
rfid_source_devel
out_dir="$root/doc/screenshots"
mkdir -p "$out_dir"
pipelines=("$@")
[ ${#pipelines[@]} -eq 0 ] && pipelines=(tag_mapping trajectory floor)
seed="${SHOT_SEED:-1}"

# One pipeline inside one X server: roslaunch in the background, wait, shoot, SIGINT roslaunch, wait for it.
shoot_inside_x() {
  local launch_file="$1" seconds="$2" png="$3" port="$4" log="$5" seed="$6" speed="$7"
  roslaunch -p "$port" "$launch_file" rviz:=true seed:="$seed" speed:="$speed" >"$log" 2>&1 &
  local pid=$!
  trap 'kill -INT $pid 2>/dev/null || true; wait $pid 2>/dev/null || true' EXIT
  # rviz's window first (a loaded machine may take a while): the screen is black (one colour) until it draws.
  local waited=0
  until [ "$(import -window root "$png" 2>/dev/null && convert "$png" -format %k info: 2>/dev/null || echo 0)" -gt 16 ]; do
    sleep 2
    waited=$((waited + 2))
    if [ $waited -ge 90 ] || ! kill -0 "$pid" 2>/dev/null; then
      echo "screenshots.sh: rviz drew nothing in $waited s; see $log" >&2
      return 1
    fi
  done
  sleep "$seconds"
  if ! kill -0 "$pid" 2>/dev/null; then
    echo "screenshots.sh: roslaunch $launch_file exited early; see $log" >&2
    return 1
  fi
  import -window root "$png"
  kill -INT "$pid"
  wait "$pid" || true
  trap - EXIT
}
if [ "${1:-}" = "--inside-x" ]; then
  shift
  shoot_inside_x "$@"
  exit $?
fi

status=0
for p in "${pipelines[@]}"; do
  case "$p" in
    tag_mapping) seconds="${SHOT_SECONDS_TAG_MAPPING:-60}"; speed="${SHOT_SPEED_TAG_MAPPING:-4}" ;;
    trajectory) seconds="${SHOT_SECONDS_TRAJECTORY:-50}"; speed="${SHOT_SPEED_TRAJECTORY:-4}" ;;
    floor) seconds="${SHOT_SECONDS_FLOOR:-55}"; speed="${SHOT_SPEED_FLOOR:-1}" ;;
    # A saved store map (STORE_MAP_DIR/shard_<i>.yaml, STORE_SHARDS) through the merger; no simulator.
    store) seconds="${SHOT_SECONDS_STORE:-15}"; speed=1 ;;
    *) echo "screenshots.sh: unknown pipeline '$p' (tag_mapping|trajectory|floor|store)" >&2; exit 2 ;;
  esac
  port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("", 0)); print(s.getsockname()[1])')
  log="$ROS_LOG_DIR/screenshot_$p.log"
  png="$out_dir/$p.png"
  echo "screenshots.sh: $p: ${seconds} s at ${speed}x real time, rviz on a virtual 1280x800 screen -> $png"
  if xvfb-run -a -s "-screen 0 1280x800x24" "$here/screenshots.sh" --inside-x \
       "$here/$([ "$p" = store ] && echo store_map_view || echo "sim_$p").launch" "$seconds" "$png.tmp.png" \
       "$port" "$log" "$seed" "$speed"; then
    # 8-bit palette PNG keeps each shot well under 500 KB.
    convert "$png.tmp.png" -colors 256 "PNG8:$png" && rm -f "$png.tmp.png"
    ls -la "$png"
  else
    echo "screenshots.sh: $p failed (log: $log)" >&2
    status=1
  fi
done
exit $status
