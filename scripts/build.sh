#!/bin/bash
# Builds the catkin workspace. Usage: scripts/build.sh [release|sanitize]
#   release  (default) optimised build of everything (libraries, nodes, CLIs, tests, benchmarks)
#   sanitize ASan + UBSan debug build of the ROS-free core libraries and their gtests, in build_asan/
# Environment: RFID_JOBS (default: number of cores), RFID_PACKAGES (semicolon list: build only these).
set -eo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
mode="${1:-release}"
jobs="${RFID_JOBS:-$(nproc)}"
args=(-DPYTHON_EXECUTABLE=/usr/bin/python3 -DCATKIN_ENABLE_TESTING=ON)
case "$mode" in
  release)
    args+=(-DCMAKE_BUILD_TYPE=Release -DRFID_BUILD_NODES=ON) ;;
  sanitize)
    export RFID_BUILD_DIR="$RFID_ROOT/build_asan" RFID_DEVEL_DIR="$RFID_ROOT/devel_asan"
    san="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
    args+=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DRFID_BUILD_NODES=OFF
           "-DCMAKE_CXX_FLAGS=$san" "-DCMAKE_C_FLAGS=$san"
           "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined"
           "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=address,undefined") ;;
  *) echo "build.sh: unknown mode '$mode' (release|sanitize)" >&2; exit 2 ;;
esac
if [ -n "${RFID_PACKAGES:-}" ]; then args+=("-DCATKIN_WHITELIST_PACKAGES=$RFID_PACKAGES"); fi
cd "$RFID_ROOT"
start=$SECONDS
catkin_make -C "$RFID_ROOT" --source src --build "$RFID_BUILD_DIR" \
  -DCATKIN_DEVEL_PREFIX="$RFID_DEVEL_DIR" "${args[@]}" -j"$jobs" "${@:2}"
echo "build.sh: $mode build finished in $((SECONDS - start)) s"
