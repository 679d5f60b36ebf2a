#!/bin/bash
# Real recording vs its simulated counterpart, side by side: imports the shared real recordings
# (scripts/import_real_recordings.sh), simulates each one's scenario (its own recorded route past its own
# tags with the fitted preset), runs read_statistics --compare and plots both.
# Usage: src/rfid_sim_reader/scripts/compare_real_and_simulated.sh [out-dir] [seed]
#   out-dir defaults to results/calibration; the Markdown tables and PNGs are also copied to
#   src/rfid_sim_reader/doc/calibration/ (what the README shows). seed: simulator seed (default 1).
# Needs a devel space with rfid_sensor_model (import_csv) and rfid_sim_reader.
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
source "$root/scripts/env.sh"
rfid_source_devel
out="${1:-$root/results/calibration}"
seed="${2:-1}"
doc="$root/src/rfid_sim_reader/doc/calibration"
mkdir -p "$out" "$doc"
lib="$RFID_DEVEL_DIR/lib/rfid_sim_reader"
"$root/scripts/import_real_recordings.sh" "$out"
# recording  world  window (s: both bags regrouped like a driver adapter does)
while read -r rec world window; do
  "$lib/generate_dataset" --scenario "$rec" --seed "$seed" --out "$out/${rec}_sim.bag" --quiet
  "$lib/read_statistics" --bag "$out/$rec.bag" --compare "$out/${rec}_sim.bag" --world "$world" --window "$window" \
    --name "${rec}_real" --compare-name "${rec}_sim" --csv-dir "$out" --out "$out/$rec.md" > /dev/null
  /usr/bin/python3 "$here/plot_read_statistics.py" --csv-dir "$out" --names "${rec}_real" "${rec}_sim" \
    --out "$out/$rec.png" --title "$rec: real (blue) vs simulated (orange), seed $seed, ${window} s windows"
  cp "$out/$rec.md" "$out/$rec.png" "$doc/"
  echo "compare_real_and_simulated.sh: $rec -> $doc/$rec.md, $doc/$rec.png"
done <<'LIST'
lcas_alfie_long lcas_alfie 0.5
duke_hallway_test1 duke_hallway 0.1
LIST
