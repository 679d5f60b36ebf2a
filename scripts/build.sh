#!/bin/bash
# Builds the catkin workspace. Usage: scripts/build.sh [release|sanitize|fuzz] [make targets...]
#   release  (default) optimised build of everything (libraries, nodes, CLIs, tests, benchmarks)
#   sanitize ASan + UBSan build of everything but the benchmarks (nodes and rostests too), in build_asan/
#   fuzz     clang + libFuzzer + ASan + UBSan build of the ROS-free cores and the fuzz targets, in build_fuzz/
# Environment: RFID_JOBS (default: number of cores), RFID_PACKAGES (semicolon list: build only these).
set -eo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
mode="${1:-release}"
jobs="${RFID_JOBS:-$(nproc)}"
args=(-DPYTHON_EXECUTABLE=/usr/bin/python3 -DCATKIN_ENABLE_TESTING=ON)
case "$mode" in
  release)
    args+=(-DCMAKE_BUILD_TYPE=Release -DRFID_BUILD_NODES=ON -DRFID_BUILD_BENCHMARKS=ON) ;;
  sanitize)
    export RFID_BUILD_DIR="${RFID_ASAN_BUILD_DIR:-$RFID_ROOT/build_asan}" RFID_DEVEL_DIR="${RFID_ASAN_DEVEL_DIR:-$RFID_ROOT/devel_asan}"
    san="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
    # -g1 (line tables: every report still names file:line) instead of -g: a third less compile time for
    # the sanitizer build, the longest stage of the suite (TagMapper.cpp: 33 s against 47-61 s, -O2 both).
    # No -DNDEBUG: the sanitizer stage also runs every assert, Eigen's index and size checks included.
    # No benchmarks: none runs under the sanitizers (they are timed on the release build).
    args+=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DRFID_BUILD_NODES="${RFID_SANITIZE_NODES:-ON}" -DRFID_BUILD_BENCHMARKS=OFF
           "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O2 -g1"
           "-DCMAKE_CXX_FLAGS=$san" "-DCMAKE_C_FLAGS=$san"
           "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined"
           "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=address,undefined") ;;
  fuzz)
    export RFID_BUILD_DIR="${RFID_FUZZ_BUILD_DIR:-$RFID_ROOT/build_fuzz}" RFID_DEVEL_DIR="${RFID_FUZZ_DEVEL_DIR:-$RFID_ROOT/devel_fuzz}"
    san="-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -g"
    args=(-DPYTHON_EXECUTABLE=/usr/bin/python3 -DCATKIN_ENABLE_TESTING=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo
          -DRFID_BUILD_NODES=OFF -DRFID_BUILD_FUZZERS=ON
          -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++
          "-DCMAKE_CXX_FLAGS=$san" "-DCMAKE_C_FLAGS=$san"
          "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined"
          "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=address,undefined") ;;
  *) echo "build.sh: unknown mode '$mode' (release|sanitize|fuzz)" >&2; exit 2 ;;
esac
# Always passed: catkin_make caches the whitelist, so a build without RFID_PACKAGES must clear it.
args+=("-DCATKIN_WHITELIST_PACKAGES=${RFID_PACKAGES:-}")
cd "$RFID_ROOT"
start=$SECONDS
catkin_make -C "$RFID_ROOT" --source src --build "$RFID_BUILD_DIR" \
  -DCATKIN_DEVEL_PREFIX="$RFID_DEVEL_DIR" "${args[@]}" -j"$jobs" "${@:2}"
# catkin writes the environment that `run_tests` uses (catkin_generated/setup_cached.sh) at configure time
# and leaves devel/lib/python3/dist-packages out while it does not exist yet, so after a first build from
# scratch the Python rostests cannot import rfid_msgs. Configure once more when that is the case (seconds).
cached="$RFID_BUILD_DIR/catkin_generated/setup_cached.sh"
python_dir="$RFID_DEVEL_DIR/lib/python3/dist-packages"
if [ -f "$cached" ] && [ -d "$python_dir" ] && ! grep -qF "$python_dir" "$cached"; then
  cmake "$RFID_BUILD_DIR" > /dev/null
fi
echo "build.sh: $mode build finished in $((SECONDS - start)) s"
