#!/bin/bash
# Regenerates test/data/navifloor_square_cw5_25s.bag, the rostest fixture: the first 25 s of the
# simulator's Heß scenario (seed 1) without /tf (the node needs only /tf_static), LZ4-compressed.
# Usage: test/make_test_bag.sh <devel dir with rfid_sim_reader built>
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
devel="${1:?usage: $0 <devel dir>}"
source "$here/../../../scripts/env.sh"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
"$devel/lib/rfid_sim_reader/generate_dataset" --scenario navifloor_square_cw5 --seed 1 --out "$tmp/full.bag"
rosbag filter "$tmp/full.bag" "$tmp/cut.bag" \
  "topic != '/tf' and t.to_sec() <= 1025.0"
mkdir -p "$tmp/out"
rosbag compress --lz4 --output-dir="$tmp/out" "$tmp/cut.bag" >/dev/null
mv "$tmp/out/cut.bag" "$here/data/navifloor_square_cw5_25s.bag"
ls -la "$here/data/navifloor_square_cw5_25s.bag"
