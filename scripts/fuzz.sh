#!/bin/bash
# Builds the libFuzzer targets (scripts/build.sh fuzz) and runs each for a bounded time on its seed corpus.
# Usage: scripts/fuzz.sh [seconds per target, default 60] [target name ...]   (default: every target)
# A target's seeds: <package>/fuzz/corpus/<target>/* plus the shipped files listed in
# <package>/fuzz/corpus/<target>.seeds (paths relative to the package). Inputs that crash, leak, hang
# (> 10 s) or trip ASan/UBSan are kept in results/fuzz/<target>/ and the script exits non-zero.
# Environment: RFID_FUZZ_BUILD_DIR (default build_fuzz/), RFID_FUZZ_NO_BUILD=1 to skip the build.
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/env.sh"
seconds="${1:-60}"
shift || true
build="${RFID_FUZZ_BUILD_DIR:-$RFID_ROOT/build_fuzz}"
if [ "${RFID_FUZZ_NO_BUILD:-0}" != 1 ]; then
  "$here/build.sh" fuzz
fi
shopt -s nullglob
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for f in "$build"/fuzzers/*.package; do targets+=("$(basename "$f" .package)"); done
fi
if [ ${#targets[@]} -eq 0 ]; then
  echo "fuzz.sh: no fuzz targets in $build/fuzzers" >&2
  exit 1
fi
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
failed=()
for t in "${targets[@]}"; do
  bin="$build/fuzzers/$t"
  pkg="$(head -n1 "$build/fuzzers/$t.package")"
  out="$RFID_ROOT/results/fuzz/$t"
  rm -rf "$out"
  mkdir -p "$out/corpus" "$out/seeds"
  for f in "$pkg/fuzz/corpus/$t"/*; do cp "$f" "$out/seeds/"; done
  if [ -f "$pkg/fuzz/corpus/$t.seeds" ]; then
    while IFS= read -r line; do
      [ -z "$line" ] || [ "${line:0:1}" = "#" ] && continue
      for f in "$pkg"/$line; do cp "$f" "$out/seeds/$(echo "${f#"$pkg"/}" | tr / _)"; done
    done < "$pkg/fuzz/corpus/$t.seeds"
  fi
  dict=()
  if [ -f "$pkg/fuzz/$t.dict" ]; then dict=("-dict=$pkg/fuzz/$t.dict"); fi
  echo "fuzz.sh: $t: $(ls -A "$out/seeds" | wc -l) seeds, ${seconds} s"
  if "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
       -artifact_prefix="$out/" "${dict[@]}" "$out/corpus" "$out/seeds" > "$out/log.txt" 2>&1; then
    echo "fuzz.sh: $t: clean ($(grep -o 'stat::number_of_executed_units: *[0-9]*' "$out/log.txt" | grep -o '[0-9]*$') runs)"
  else
    echo "fuzz.sh: $t: FAILED, see $out/log.txt" >&2
    tail -n 30 "$out/log.txt" >&2
    failed+=("$t")
  fi
done
echo "fuzz.sh: ${#targets[@]} targets, ${#failed[@]} failed${failed:+: ${failed[*]}}"
[ ${#failed[@]} -eq 0 ]
