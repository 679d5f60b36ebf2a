#!/bin/bash
# Installs every Debian package this workspace needs to build, test, benchmark, plot and render.
# Safe to run again: it only calls apt-get when something is missing.
set -euo pipefail

PACKAGES=(
  build-essential cmake catkin
  libroscpp-dev ros-message-generation ros-message-runtime ros-std-msgs libstd-msgs-dev
  libgeometry-msgs-dev ros-geometry-msgs python3-geometry-msgs
  libnav-msgs-dev ros-nav-msgs python3-nav-msgs
  libsensor-msgs-dev ros-sensor-msgs python3-sensor-msgs
  libvisualization-msgs-dev ros-visualization-msgs python3-visualization-msgs
  libstd-srvs-dev ros-std-srvs python3-std-srvs
  libtf2-ros-dev libtf2-geometry-msgs-dev libtf2-msgs-dev python3-tf2-ros ros-tf2-msgs
  librosbag-dev python3-rosbag
  python3-rostest librostest-dev python3-roslaunch python3-rostopic python3-rosnode python3-rosservice rosbash
  python3-rospy python3-catkin-pkg
  libdiagnostic-updater-dev libdiagnostic-msgs-dev ros-diagnostic-msgs python3-diagnostic-msgs
  libgtest-dev libgmock-dev libbenchmark-dev libeigen3-dev libyaml-cpp-dev libboost-math-dev
  python3-matplotlib python3-numpy python3-yaml
  rviz xvfb xauth imagemagick
  clang libclang-rt-14-dev
  ros-core tf2-tools libtopic-tools-dev procps
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install_deps: installing ${#missing[@]} missing packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
