#!/bin/bash
# Runs every rostest of the top-level launch files (launch/test/*.test), one at a time, then the replay
# agreement test (replay_agreement.sh). JUnit results go to <results-dir>/launch/.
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
for test_file in "$here"/*.test; do
  name="$(basename "$test_file" .test)"
  start=$SECONDS
  # launch/ is no ROS package: --pkgdir/--package name it for rostest's result files.
  if rostest --pkgdir="$root/launch" --package=launch --results-base-dir="$results" \
       --results-filename="$name.xml" "$test_file"; then
    echo "run_launch_tests.sh: $name: PASS ($((SECONDS - start)) s)"
    passed=$((passed + 1))
  else
    echo "run_launch_tests.sh: $name: FAIL ($((SECONDS - start)) s)" >&2
    failed+=("$name")
  fi
done
start=$SECONDS
if "$here/replay_agreement.sh" "$results"; then
  echo "run_launch_tests.sh: replay_agreement: PASS ($((SECONDS - start)) s)"
  passed=$((passed + 1))
else
  echo "run_launch_tests.sh: replay_agreement: FAIL ($((SECONDS - start)) s)" >&2
  failed+=(replay_agreement)
fi
echo "run_launch_tests.sh: ${passed} passed, ${#failed[@]} failed${failed:+: ${failed[*]}}"
[ ${#failed[@]} -eq 0 ]
