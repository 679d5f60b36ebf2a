#!/bin/bash
# Imports the shared real recordings (../shared/data/real/, README there) into bags with
# rfid_sensor_model's import_csv, so that read_statistics, the offline twins and rosbag play read them
# like any recording. Usage: scripts/import_real_recordings.sh [out-dir]   (default results/real)
# Needs a devel space with rfid_sensor_model (RFID_DEVEL_DIR, default devel/).
#   lcas_alfie_long.bag     reads.csv + phase/frequency (reads_phase.csv), AMCL poses; one antenna
#                           `rfid_antenna` at base_link looking forward (mount not documented), 0.5 s windows
#   duke_hallway_test1.bag  the M5e reads with RSSI left out (NaN): its raw units (76..106) have no
#                           documented dBm conversion, and any offset would be invented (README "Calibration"
#                           of rfid_sim_reader: refused); odometry poses; antenna facing the right wall;
#                           0.1 s windows (the reader's rounds are 0.111 s apart: one round per window)
set -eo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
rfid_source_devel
real="${RFID_REAL_DATA:-$RFID_ROOT/../shared/data/real}"
out="${1:-$RFID_ROOT/results/real}"
if [ ! -d "$real" ]; then
  echo "import_real_recordings.sh: $real does not exist (the shared real recordings)" >&2
  exit 3
fi
mkdir -p "$out"
import_csv="$(catkin_find --first-only rfid_sensor_model import_csv 2>/dev/null || true)"
[ -x "$import_csv" ] || import_csv="$RFID_DEVEL_DIR/lib/rfid_sensor_model/import_csv"

"$import_csv" --reads "$real/lcas_alfie_long/reads_phase.csv" --poses "$real/lcas_alfie_long/poses.csv" \
  --out "$out/lcas_alfie_long.bag" --antenna-frames 1=rfid_antenna --antenna-tf rfid_antenna:0,0,0,0 \
  --window 0.5 --reader thingmagic_m6e

# Refusal of the raw M5e units: the RSSI column is emptied (NaN in the bag), every other column is kept.
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
awk -F, 'BEGIN { OFS = "," } NR == 1 { print; next } { $4 = ""; print }' \
  "$real/duke_hallway_test1/reads_raw_units.csv" > "$tmp/reads_no_rssi.csv"
"$import_csv" --reads "$tmp/reads_no_rssi.csv" --poses "$real/duke_hallway_test1/poses.csv" \
  --out "$out/duke_hallway_test1.bag" --antenna-frames 1=rfid_antenna --antenna-tf rfid_antenna:0,0,0,-1.5708 \
  --window 0.1 --reader thingmagic_m5e
echo "import_real_recordings.sh: bags in $out"
