#!/usr/bin/env bash
# Screenshots of the three replay page kinds for the README (docs/replay-*.png), taken by
# headless Chromium: `climb --html` (2-D), `simulate --html` (3-D, WebGL on SwiftShader) and
# `export outline --html` (the SWhegPro3 stroke). Usage: scripts/replay-screenshots.sh [WHEELLEG] [OUT_DIR]
set -euo pipefail
W=${1:-build/bin/wheelleg}
out=${2:-docs}
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
shot() {  # shot PAGE FRAME PNG
  mkdir -p "$tmp/profile"
  timeout 120 chromium --headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking \
    --disable-component-update --disable-sync --enable-unsafe-swiftshader --hide-scrollbars \
    --user-data-dir="$tmp/profile" --window-size=1000,1080 --screenshot="$3" "file://$1#frame=$2" >/dev/null 2>&1
  rm -rf "$tmp/profile"
}
"$W" climb --tread 300 --riser 120 --wheelbase 510 --steps 4 --html "$tmp/climb.html" >/dev/null
"$W" simulate --tread 300 --riser 120 --steps 4 --html "$tmp/sim.html" >/dev/null
"$W" export outline --html "$tmp/stroke.html" >/dev/null
shot "$tmp/climb.html" 1250 "$out/replay-climb.png"
shot "$tmp/sim.html" 420 "$out/replay-simulate.png"
shot "$tmp/stroke.html" 50 "$out/replay-stroke.png"
ls -l "$out"/replay-*.png
