#!/bin/bash
# The demo: installs what is missing, builds, and runs the pipelines that exist on the simulator through
# their offline twins, then prints one results table. Output folder: results/demo (or $1).
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
"$here/install_deps.sh"
source "$here/env.sh"
out="${1:-$RFID_ROOT/results/demo}"
mkdir -p "$out"
"$here/build.sh" release
rfid_source_devel
echo "demo: no pipeline is wired into the demo yet" | tee "$out/results.md"
