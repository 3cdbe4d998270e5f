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
export ERRAND_ROOT="$_ERRAND_ROOT"
export PYTHONUNBUFFERED=1
export RCUTILS_COLORIZED_OUTPUT=0
