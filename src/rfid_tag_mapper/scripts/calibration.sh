#!/bin/bash
# Chooses the decorrelated update's settings on held-out simulator bags and reports them on others
# (doc/CALIBRATION.md). RFID_DEVEL_DIR: a devel folder with rfid_sim_reader, rfid_sensor_model and
# rfid_tag_mapper built. Bags, model and maps go to results/calibration/ (reused when present).
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$here/../../scripts/env.sh"
devel="${RFID_DEVEL_DIR:-$RFID_ROOT/devel}"
work="${RFID_CALIBRATION_WORK:-$RFID_ROOT/results/calibration}"
mkdir -p "$work"
/usr/bin/python3 "$here/scripts/calibration.py" --work "$work" --devel "$devel" \
  --world "$RFID_ROOT/src/rfid_sim_reader/worlds/liu_lab.yaml" --doc "$here/doc" --jobs "${RFID_JOBS:-2}"
