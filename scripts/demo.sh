#!/bin/bash
# The demo: installs what is missing, builds, runs the three pipelines on the simulator through their
# offline twins (tag mapping, trajectory, floor grid), prints one results table and writes plots. Output folder: results/demo (or $1).
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
"$here/install_deps.sh"
source "$here/env.sh"
out="${1:-$RFID_ROOT/results/demo}"
mkdir -p "$out"
"$here/build.sh" release
rfid_source_devel
/usr/bin/python3 "$here/demo.py" "$RFID_DEVEL_DIR" "$out"
