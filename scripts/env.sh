# Source me: the errand environment (venv + the colcon workspace). Used by run.sh, test.sh, bench/.
_ERRAND_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck disable=SC1091
source "$_ERRAND_ROOT/.venv/bin/activate"
export AMENT_PREFIX_PATH="$_ERRAND_ROOT/.venv${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}"
# colcon's setup scripts read unset variables; relax nounset while sourcing them.
case $- in *u*) _errand_u=1; set +u;; *) _errand_u=0;; esac
# shellcheck disable=SC1091
source "$_ERRAND_ROOT/ros_ws/install/local_setup.bash"
[[ $_errand_u == 1 ]] && set -u
unset _errand_u
# The ROS wheels' bootstrapper (a .pth) re-executes every Python process once with these library
# paths; set them here, as it would, and each process starts once (faster, and a signal cannot
# catch a node between the two starts).
_errand_libs=("$_ERRAND_ROOT/.venv/lib" "$_ERRAND_ROOT"/.venv/lib/python3.12/site-packages/ros_*.libs)
export LD_LIBRARY_PATH="$(IFS=:; echo "${_errand_libs[*]}")${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
export _ROS_WHEELS_BOOTSTRAP_COMPLETE=1
unset _errand_libs
export ERRAND_ROOT="$_ERRAND_ROOT"
export PYTHONUNBUFFERED=1
export RCUTILS_COLORIZED_OUTPUT=0
# Fast DDS over UDP only (no shared-memory transport): a node that is stopped (SIGSTOP, a debugger)
# or killed must not leave the others' shared-memory ports full or stale; over UDP the reliable
# protocol resends once it runs again (decision 61). A user's own choice is kept.
export FASTDDS_BUILTIN_TRANSPORTS="${FASTDDS_BUILTIN_TRANSPORTS:-UDPv4}"
