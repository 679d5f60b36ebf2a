#!/bin/bash
# Phase observation on the simulator's Liu scenarios (issue 16): tunes on held-out bags, reports rss / phase /
# rss+phase with the AMCL stand-in's poses and with true poses (doc/PHASE.md), then the plot
# doc/phase_error_cdf.png (needs matplotlib). RFID_DEVEL_DIR: a devel folder with rfid_sim_reader,
# rfid_sensor_model and rfid_tag_mapper built. Bags, model and maps go to results/phase/ (reused when present).
#   src/rfid_tag_mapper/scripts/phase_accuracy.sh [--tune-only]
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$here/../../scripts/env.sh"
devel="${RFID_DEVEL_DIR:-$RFID_ROOT/devel}"
work="${RFID_PHASE_WORK:-$RFID_ROOT/results/phase}"
mkdir -p "$work"
/usr/bin/python3 "$here/scripts/phase_accuracy.py" --work "$work" --devel "$devel" \
  --world "$RFID_ROOT/src/rfid_sim_reader/worlds/liu_lab.yaml" --doc "$here/doc" --jobs "${RFID_JOBS:-2}" "$@"
if [ "${1:-}" != "--tune-only" ]; then
  "${RFID_PLOT_PYTHON:-python3}" "$here/scripts/plot_phase.py" --errors "$here/doc/phase_errors.json" \
    --out "$here/doc/phase_error_cdf.png"
fi
