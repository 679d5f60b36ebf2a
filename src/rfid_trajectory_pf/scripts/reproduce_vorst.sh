#!/bin/bash
# Reproduces Vorst & Zell's experiments on the simulator (see reproduce_vorst.py). Builds what it needs
# into RFID_BUILD_DIR / RFID_DEVEL_DIR (default build_traj / devel_traj) and runs on RFID_JOBS cores (2).
# Usage: src/rfid_trajectory_pf/scripts/reproduce_vorst.sh [--runs n] [--grid-loops n]
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
export RFID_BUILD_DIR="${RFID_BUILD_DIR:-$root/build_traj}" RFID_DEVEL_DIR="${RFID_DEVEL_DIR:-$root/devel_traj}"
if [ -z "${RFID_SKIP_BUILD:-}" ]; then
  RFID_PACKAGES="rfid_msgs;rfid_sensor_model;rfid_sim_reader;rfid_trajectory_pf" RFID_JOBS="${RFID_JOBS:-1}" \
    "$root/scripts/build.sh" release
fi
exec /usr/bin/python3 "$here/reproduce_vorst.py" --devel "$RFID_DEVEL_DIR" --jobs "${RFID_JOBS:-2}" "$@"
