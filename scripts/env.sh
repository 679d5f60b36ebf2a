# Sourced by the project's scripts: a ROS environment that works on Debian's ROS 1 without any setup by hand.
# Debian's ROS tools need /usr/bin/python3 (a pyenv python3 earlier on PATH lacks catkin_pkg and rospy).
RFID_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export RFID_ROOT
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:$PATH"
export ROS_HOSTNAME="${ROS_HOSTNAME:-localhost}"
export ROS_HOME="${ROS_HOME:-$RFID_ROOT/.ros_home}"
export ROS_LOG_DIR="${ROS_LOG_DIR:-$ROS_HOME/log}"
export PYTHONUNBUFFERED=1
mkdir -p "$ROS_LOG_DIR"
# Build configuration: BUILD_DIR / DEVEL_DIR select a build tree (the sanitizer build uses its own).
export RFID_BUILD_DIR="${RFID_BUILD_DIR:-$RFID_ROOT/build}"
export RFID_DEVEL_DIR="${RFID_DEVEL_DIR:-$RFID_ROOT/devel}"
rfid_source_devel() {
  # setup.bash reads unset variables: never source it under `set -u`.
  local had_u=0
  case $- in *u*) had_u=1; set +u ;; esac
  # shellcheck disable=SC1091
  source "$RFID_DEVEL_DIR/setup.bash"
  [ $had_u -eq 1 ] && set -u
  # roslaunch's find and rostest need the repository's top-level launch files too.
  export ROS_PACKAGE_PATH="$RFID_ROOT/src:${ROS_PACKAGE_PATH:-}"
  return 0
}
