#!/bin/bash
# Issue 20 measurements on the store world (outside the CI suite; minutes): the first 10 minutes of the
# store route (store_inventory_10min, seed 1) through the offline twin in one process and as 2 and 3 shards
# (one process each, run one after the other so that each gets a core) and as shard 0 of 1000 (the per-read
# cost every shard pays), per-read CPU cost, peak memory,
# the shards' union against the single map (byte for byte in the map file), and a key=value summary.
# Usage: RFID_DEVEL_DIR=<devel with rfid_sim_reader, rfid_tag_mapper> src/rfid_tag_mapper/scripts/store_scale.sh [out-dir]
#   STORE_SCENARIO (store_inventory_10min), STORE_SEED (1), STORE_SHARDS ("2 3")
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
root="$(cd "$here/../.." && pwd)"
source "$root/scripts/env.sh"
devel="${RFID_DEVEL_DIR:-$root/devel}"
rfid_source_devel
out="${1:-$root/results/store}"
scenario="${STORE_SCENARIO:-store_inventory_10min}"
seed="${STORE_SEED:-1}"
mkdir -p "$out"
[ -f "$root/src/rfid_sim_reader/worlds/store.yaml" ] || /usr/bin/python3 "$root/src/rfid_sim_reader/scripts/make_worlds.py" store
bag="$out/${scenario}_s$seed.bag"
if [ ! -f "$bag" ]; then
  "$devel/lib/rfid_sim_reader/generate_dataset" --scenario "$scenario" --seed "$seed" --out "$bag" --quiet
fi
grep -E "inventories|reads|duration|distance" "$bag.info.yaml" | head -8
model="$root/src/rfid_sensor_model/models/liu_3d_combined.yaml"
map_tags="$devel/lib/rfid_tag_mapper/map_tags"
# Dormant clouds after 30 s as sim_store_mapping.launch (STORE_DORMANT_AFTER=0: never, the memory before it).
common=(--bag "$bag" --model "$model" --compact on --threads 1 --seed 0 --stats --dormant-after "${STORE_DORMANT_AFTER:-30}")
echo "== one process"
"$map_tags" "${common[@]}" --out "$out/single.yaml" --csv "$out/single.csv" | tee "$out/single.stats"
for n in ${STORE_SHARDS:-2 3}; do
  files=""
  for ((i = 0; i < n; i++)); do
    echo "== shard $i of $n"
    "$map_tags" "${common[@]}" --shard-count "$n" --shard-index "$i" --out "$out/shards${n}_$i.yaml" | tee "$out/shards${n}_$i.stats"
    files="$files${files:+,}$out/shards${n}_$i.yaml"
  done
  "$devel/lib/rfid_tag_mapper/tag_map_tool" --map "$files" --out "$out/shards${n}_union.yaml"
  if cmp -s "$out/single.yaml" "$out/shards${n}_union.yaml"; then
    echo "union of $n shards == single map (byte for byte): $(grep -c 'epc:' "$out/single.yaml" || true) tags"
  else
    echo "union of $n shards DIFFERS from the single map" >&2
    exit 1
  fi
done
echo "== shard 0 of 1000 (owns ~0.1 % of the tags: the cost of the reads every shard sees)"
"$map_tags" "${common[@]}" --shard-count 1000 --shard-index 0 --out "$out/shards1000_0.yaml" > "$out/overhead_1000.stats"
"$devel/lib/rfid_tag_mapper/tag_map_tool" --map "$out/single.yaml" --summary \
  --zones "$root/src/rfid_sim_reader/worlds/store.zones.yaml" --stale 300 | head -12
/usr/bin/python3 "$here/scripts/store_scale.py" "$out" | tee "$out/summary.txt"
