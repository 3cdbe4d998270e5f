#!/usr/bin/env bash
# Screenshot of the Rerun web viewer showing a recording, for the docs:
#   scripts/rerun_screenshot.sh FILE.rrd OUT.png [X,Y]   (X,Y: click there first, e.g. a tab)
# Needs Debian's chromium (apt-get install chromium) and Node.js; installs puppeteer-core into
# .cache/puppeteer. The viewer is served on 127.0.0.1 only and stopped afterwards.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
RRD="$(realpath "$1")"; OUT="$(realpath -m "$2")"
command -v chromium >/dev/null || { echo "rerun_screenshot.sh: needs chromium (apt-get install chromium)" >&2; exit 1; }
if [[ ! -d "$ROOT/.cache/puppeteer/node_modules/puppeteer-core" ]]; then
  mkdir -p "$ROOT/.cache/puppeteer"
  (cd "$ROOT/.cache/puppeteer" && npm init -y >/dev/null && npm install --no-audit --no-fund puppeteer-core@25.16.0 >/dev/null)
fi
"$ROOT/.venv/lib/python3.12/site-packages/rerun_cli/rerun" --serve-web --bind 127.0.0.1 --web-viewer-port 9090 --port 9876 "$RRD" \
  > /tmp/errand-rerun-web.log 2>&1 &
SERVER=$!
trap 'kill $SERVER 2>/dev/null || true' EXIT
sleep 3
cp "$ROOT/scripts/rerun_screenshot.mjs" "$ROOT/.cache/puppeteer/"
node "$ROOT/.cache/puppeteer/rerun_screenshot.mjs" \
  "http://127.0.0.1:9090/?url=rerun%2Bhttp%3A%2F%2F127.0.0.1%3A9876%2Fproxy" "$OUT" 15000 "${3:-}"
