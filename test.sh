#!/usr/bin/env bash
# Run the whole test suite: core (no ROS), node (in-process rclpy), graph (processes over DDS).
#   ./test.sh [pytest args...]      e.g.  ./test.sh tests/core   or   ./test.sh -k observation
# Exits non-zero on any failure.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$ROOT"
./setup.sh
# shellcheck disable=SC1091
source scripts/env.sh
# An isolated DDS domain for this run (graph tests take further ids from it), loopback only.
export ROS_DOMAIN_ID="${ERRAND_TEST_DOMAIN_ID:-$(( 10 + $$ % 80 ))}"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
echo "test.sh: ROS_DOMAIN_ID=$ROS_DOMAIN_ID"
exec python -m pytest "$@"
