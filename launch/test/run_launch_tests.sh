#!/bin/bash
# Runs every rostest of the top-level launch files (launch/test/*.test), one at a time, then the replay
# agreement test (replay_agreement.sh; RFID_REPLAY_AGREEMENT=0 leaves it out). JUnit results go to
# <results-dir>/launch/.
# Usage: launch/test/run_launch_tests.sh <results-dir>     (exit status non-zero if any test failed)
# Needs a devel space with every package (RFID_DEVEL_DIR, default devel/).
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
results="${1:?usage: $0 <results-dir>}"
source "$root/scripts/env.sh"
rfid_source_devel
mkdir -p "$results"
results="$(cd "$results" && pwd)"

passed=0
failed=()
# A test that plays a real recording from shared/ beside the checkout (as in CI) is reported as skipped,
# with the path it looked for, where that folder is absent (a clone of the repository alone).
missing_real_data() {
  local ref path
  for ref in $(grep -o '\$(dirname)/[^" ]*shared/data/real[^" ]*' "$1" | sort -u); do
    path="${ref/\$(dirname)/$here}"
    [ -e "$path" ] || { realpath -m "$path"; return 0; }
  done
  return 1
}
write_skipped() {  # <name> <reason>: one skipped JUnit case, counted by scripts/count_test_results.py
  local reason="${2//&/&amp;}"
  reason="${reason//</&lt;}"
  cat > "$results/launch/$1.xml" <<XML
<?xml version="1.0" encoding="utf-8"?>
<testsuite name="$1" tests="1" errors="0" failures="0" skipped="1"><testcase classname="launch.$1" name="$1"><skipped message="$reason"/></testcase></testsuite>
XML
}
# A test that serves TCP (the simulated LLRP reader) declares <arg name="port">: it gets a port that is free
# now, so that two suites on one machine (rostest's random master ports allow that) never share a reader.
free_port() {
  /usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1]); s.close()'
}
skipped=()
mkdir -p "$results/launch"
for test_file in "$here"/*.test; do
  name="$(basename "$test_file" .test)"
  start=$SECONDS
  if missing="$(missing_real_data "$test_file")"; then
    echo "run_launch_tests.sh: $name: SKIPPED (real recording not found: $missing)"
    write_skipped "$name" "real recording not found: $missing"
    skipped+=("$name")
    continue
  fi
  # launch/ is no ROS package: --pkgdir/--package name it for rostest's result files.
  test_args=()
  if grep -q '<arg name="port"' "$test_file"; then test_args+=("port:=$(free_port)"); fi
  if rostest --pkgdir="$root/launch" --package=launch --results-base-dir="$results" \
       --results-filename="$name.xml" "$test_file" "${test_args[@]}"; then
    echo "run_launch_tests.sh: $name: PASS ($((SECONDS - start)) s)"
    passed=$((passed + 1))
  else
    echo "run_launch_tests.sh: $name: FAIL ($((SECONDS - start)) s)" >&2
    failed+=("$name")
  fi
done
start=$SECONDS
if [ "${RFID_REPLAY_AGREEMENT:-1}" = "0" ]; then
  echo "run_launch_tests.sh: replay_agreement: not run (RFID_REPLAY_AGREEMENT=0)"
elif "$here/replay_agreement.sh" "$results"; then
  echo "run_launch_tests.sh: replay_agreement: PASS ($((SECONDS - start)) s)"
  passed=$((passed + 1))
else
  echo "run_launch_tests.sh: replay_agreement: FAIL ($((SECONDS - start)) s)" >&2
  failed+=(replay_agreement)
fi
echo "run_launch_tests.sh: ${passed} passed, ${#failed[@]} failed${failed:+: ${failed[*]}}, ${#skipped[@]} skipped${skipped:+: ${skipped[*]}}"
[ ${#failed[@]} -eq 0 ]
