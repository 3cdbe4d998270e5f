#!/usr/bin/env bash
# Idempotent set-up: .venv (CPython 3.12), pinned wheels, the pure packages, colcon build of ros_ws.
# Re-running with nothing changed does no work. Usage: ./setup.sh [--force]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$ROOT"
VENV="$ROOT/.venv"
STAMP="$VENV/.errand-setup-stamp"

# Everything whose change calls for a re-install or rebuild. Python sources of the pure packages and
# of errand_ros are installed editable / symlinked, so editing them needs no re-run.
fingerprint() {
  {
    echo "v3"
    cat requirements.txt
    find sim ros_ws/src -type f \( -name 'package.xml' -o -name 'setup.py' -o -name 'setup.cfg' \
      -o -name 'pyproject.toml' -o -name 'CMakeLists.txt' -o -name '*.msg' -o -name '*.srv' \
      -o -name '*.action' \) \
      -not -path '*/build/*' | LC_ALL=C sort | xargs cat
    # New or removed modules change console scripts and package lists.
    find ros_ws/src/errand_ros -name '*.py' -not -path '*/build/*' | LC_ALL=C sort
  } | sha256sum | cut -d' ' -f1
}

if [[ "${1:-}" != "--force" && -f "$STAMP" && "$(cat "$STAMP")" == "$(fingerprint)" \
      && -f ros_ws/install/setup.bash ]]; then
  exit 0
fi

find_python() {
  if command -v python3.12 >/dev/null 2>&1 && python3.12 -c 'import sys' 2>/dev/null; then
    command -v python3.12; return
  fi
  if command -v pyenv >/dev/null 2>&1; then
    local p; p="$(pyenv root)/versions"
    for d in "$p"/3.12*; do
      [[ -x "$d/bin/python3" ]] && { echo "$d/bin/python3"; return; }
    done
  fi
  for d in "$HOME"/.pyenv/versions/3.12*; do
    [[ -x "$d/bin/python3" ]] && { echo "$d/bin/python3"; return; }
  done
  return 1
}

if [[ ! -x "$VENV/bin/python" ]] || ! "$VENV/bin/python" -c 'import sys; assert sys.version_info[:2] == (3, 12)' 2>/dev/null; then
  PY="$(find_python)" || {
    echo "setup.sh: CPython 3.12 not found (ROS 2 Jazzy needs it): install python3.12, or 'pyenv install 3.12', and re-run." >&2
    exit 1
  }
  echo "setup.sh: creating .venv with $PY"
  rm -rf "$VENV"
  "$PY" -m venv "$VENV"
fi

echo "setup.sh: installing requirements.txt"
"$VENV/bin/python" -m pip install --quiet --disable-pip-version-check -r requirements.txt
echo "setup.sh: installing the pure packages (errand_spec, office_sim, errand, errand_lab)"
"$VENV/bin/python" -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation \
  -e ros_ws/src/errand_spec -e sim -e ros_ws/src/errand -e ros_ws/src/errand_lab \
  > "$VENV/.errand-pip-editable.log" 2>&1 || {
    cat "$VENV/.errand-pip-editable.log" >&2; exit 1; }

echo "setup.sh: colcon build of ros_ws"
(
  cd ros_ws
  export AMENT_PREFIX_PATH="$VENV" CMAKE_PREFIX_PATH="$VENV" PATH="$VENV/bin:$PATH"
  export VIRTUAL_ENV="$VENV"
  "$VENV/bin/colcon" --log-base log build --symlink-install \
    --event-handlers console_cohesion- status- \
    --cmake-args -DPython3_EXECUTABLE="$VENV/bin/python" -DBUILD_TESTING=OFF \
    > "$ROOT/ros_ws/colcon-build.log" 2>&1 || {
      tail -40 "$ROOT/ros_ws/colcon-build.log" >&2
      echo "setup.sh: colcon build failed; full log in ros_ws/colcon-build.log" >&2
      exit 1
    }
)
# Rerun's viewer asks to send usage analytics; this project opts out (no network here anyway).
"$VENV/bin/rerun" analytics disable > /dev/null 2>&1 || true
fingerprint > "$STAMP"
echo "setup.sh: done"
