#!/bin/bash
# The test command: installs what is missing, builds, runs every test, exits non-zero on any failure and
# when no test ran at all.
#   scripts/test.sh              release build: all gtests, rostests and launch tests; then the same suite
#                                again on the ASan+UBSan build (build_asan/, devel_asan/)
#   RFID_SANITIZE=0 scripts/test.sh   skip the sanitizer stage
#   RFID_SANITIZE=only scripts/test.sh  only the sanitizer stage
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
"$here/install_deps.sh"
source "$here/env.sh"
sanitize="${RFID_SANITIZE:-1}"

total_passed=0
total_failed=0
total_skipped=0

# Builds one configuration: `tests` alone builds only what the gtests link; the rostests and launch tests
# run the CLIs and nodes too.
build_suite() {
  "$here/build.sh" "$1" all tests
}

# The sanitizer build runs in the background while the release tests run: those mostly wait on ROS time
# (bag replays, node start-up), and the build, at the lowest CPU priority, takes only the cycles they leave.
# Built one after the other, the two stages took 56 min in CI; overlapped, the sanitizer build is mostly done
# when the release tests end.
asan_build_pid=""
asan_build_log=""
start_sanitize_build() {
  asan_build_log="$(mktemp "${TMPDIR:-/tmp}/rfid_sanitize_build.XXXXXX.log")"
  echo "test.sh: building the sanitizer configuration in the background (log: $asan_build_log)"
  nice -n 19 "$here/build.sh" sanitize all tests > "$asan_build_log" 2>&1 &
  asan_build_pid=$!
}
# Waits for the background build and shows its log (the whole log when it failed).
finish_sanitize_build() {
  local rc=0
  wait "$asan_build_pid" || rc=$?
  if [ $rc -ne 0 ]; then
    cat "$asan_build_log"
  else
    tail -n 3 "$asan_build_log"
  fi
  rm -f "$asan_build_log"
  return $rc
}

# Runs one configuration's tests and adds its counts; returns non-zero on failure or zero tests. The build
# is done by the caller (`built` says whether it succeeded).
run_suite() {
  local mode="$1" build_dir="$2" devel_dir="$3" built="$4" launch_rc=0
  local tests_start=$SECONDS
  rm -rf "$build_dir/test_results"
  if [ "$built" != "yes" ]; then
    echo "test.sh: $mode: the build failed" >&2
    total_failed=$((total_failed + 1))
    return 1
  fi
  # Tests that start ROS nodes or use both cores must not compete with each other: one at a time.
  "$here/build.sh" "$mode" run_tests -j1 || true
  # The top-level launch files belong to no catkin package: their rostests run here, into the same results.
  if [ -x "$RFID_ROOT/launch/test/run_launch_tests.sh" ]; then
    ( export RFID_DEVEL_DIR="$devel_dir" && rfid_source_devel \
        && "$RFID_ROOT/launch/test/run_launch_tests.sh" "$build_dir/test_results" ) || launch_rc=$?
  fi
  local summary rc=0
  summary=$(catkin_test_results "$build_dir/test_results" --all 2>&1) || rc=$?
  echo "$summary" | grep -v -E '^(Skipping|Ignoring)' | tail -n 40
  local tests bad skipped counts
  # The counter failing (or printing anything but three counts) fails the suite: never a pass by default.
  if ! counts=$("$here/count_test_results.py" "$build_dir/test_results"); then
    echo "test.sh: $mode: counting the test results failed" >&2
    total_failed=$((total_failed + 1))
    return 1
  fi
  read -r tests bad skipped <<< "$counts"
  if ! [[ "$tests" =~ ^[0-9]+$ && "$bad" =~ ^[0-9]+$ && "$skipped" =~ ^[0-9]+$ ]]; then
    echo "test.sh: $mode: the result counter printed '$counts', not three counts" >&2
    total_failed=$((total_failed + 1))
    return 1
  fi
  # A launch test runner that failed without writing a failing result still fails the suite.
  if [ "$launch_rc" -ne 0 ] && [ "$bad" -eq 0 ]; then bad=1; fi
  total_passed=$((total_passed + tests - bad - skipped))
  total_failed=$((total_failed + bad))
  total_skipped=$((total_skipped + skipped))
  if [ "$tests" -eq 0 ]; then
    echo "test.sh: $mode: no test results at all (did the build fail?)" >&2
    total_failed=$((total_failed + 1))
    return 1
  fi
  if [ $rc -ne 0 ] || [ $bad -ne 0 ]; then
    echo "test.sh: $mode: $bad of $tests tests failed" >&2
    return 1
  fi
  echo "test.sh: $mode: tests took $((SECONDS - tests_start)) s"
  local skip_note=""
  [ "$skipped" -gt 0 ] && skip_note=", $skipped skipped (named above)"
  echo "test.sh: $mode: all $((tests - skipped)) tests passed$skip_note"
}

status=0
checks_failed=0
if [ "$sanitize" != "only" ]; then
  built=yes
  build_suite release || built=no
  [ "$sanitize" != "0" ] && start_sanitize_build
  run_suite release "$RFID_BUILD_DIR" "$RFID_DEVEL_DIR" "$built" || status=1
fi
if [ "$sanitize" != "0" ]; then
  built=yes
  if [ -n "$asan_build_pid" ]; then
    finish_sanitize_build || built=no
  else
    build_suite sanitize || built=no
  fi
  # Leaks inside the ROS client libraries (static singletons torn down after main) are not ours: see the file.
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1"
  export LSAN_OPTIONS="suppressions=$here/sanitizers/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$here/sanitizers/ubsan.supp"
  # The replay agreement (node against twin on simulated bags, then the bags in a loop) runs in the release
  # stage only: a third of that stage's time (210 s of 570 s), and under the sanitizers it runs no code that
  # the other rostests do not (the nodes and twins on simulated bags: sim_* and replay*.test; the jumps
  # back: tag_mapper_time.test, tag_mapper_loop.test, floor_localizer_time_jump.test, trajectory_pf_sim_time.test).
  export RFID_REPLAY_AGREEMENT=0
  run_suite sanitize "$RFID_ROOT/build_asan" "$RFID_ROOT/devel_asan" "$built" || status=1
fi
# The README's parameter tables and the table-driven config/*.yaml are generated from the components'
# parameter tables (their nodes' --print-parameters, so this runs after a build): a default or range changed in
# one place only fails. A check of the tree, not a test case: it fails the suite but is not counted.
check_devel="$RFID_DEVEL_DIR"
[ "$sanitize" = "only" ] && check_devel="$RFID_ROOT/devel_asan"
if ! ASAN_OPTIONS=detect_leaks=0 /usr/bin/python3 "$here/param_tables.py" --check --devel "$check_devel"; then
  echo "test.sh: README parameter tables or config/*.yaml differ from the parameter tables: run scripts/param_tables.py" >&2
  checks_failed=$((checks_failed + 1))
  status=1
fi
echo "${total_passed} passed, ${total_failed} failed, ${total_skipped} skipped; ${checks_failed} tree checks failed; $((SECONDS / 60)) min"
exit $status
