#!/bin/bash
# The shared real recordings through import_csv -> learn_antenna_model (leave-one-tag-out) -> map_tags ->
# evaluate_map (doc/REAL_DATA.md). RFID_DEVEL_DIR: a devel folder with rfid_sensor_model and rfid_tag_mapper.
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$here/../../scripts/env.sh"
devel="${RFID_DEVEL_DIR:-$RFID_ROOT/devel}"
work="${RFID_REAL_WORK:-$RFID_ROOT/results/real_data}"
/usr/bin/python3 "$here/scripts/real_data.py" --data "$RFID_ROOT/../shared/data/real" --devel "$devel" --work "$work" --doc "$here/doc"
