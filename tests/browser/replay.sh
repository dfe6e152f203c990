#!/usr/bin/env bash
# The replay pages (issue 23) in headless Chromium: `climb --html`, `simulate --html` and
# `export outline --html` (both robots). Each page loads with no console message and no
# network request (Chromium's net log; probes prove both checks can fail); the picture at two
# frames differs while the same frame twice is the same picture; the readout at a frame the URL
# hash asks for is the data (the climb's CSV digit for digit, the simulation's --log, the
# outline `export outline` computes); and a page of a 20-step climb stays under 1 MB.
# Usage: replay.sh WHEELLEG
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
W="$1"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
source "$here/lib.sh"
probe_checks

# Largest page of a 20-step climb with a wheelbase (300 x 160 mm, every output step: measured
# 604877 bytes, 10364 frames).
BIG_LIMIT_BYTES=1000000

"$W" climb --tread 300 --riser 120 --wheelbase 510 --steps 3 --csv "$tmp/climb.csv" --html "$tmp/climb.html" --json >"$tmp/climb.json"
"$W" simulate --tread 300 --riser 120 --steps 2 --duration 20 --log "$tmp/sim.csv" --html "$tmp/sim.html" --json >"$tmp/sim.json"
"$W" export outline --html "$tmp/pro3.html" --json >"$tmp/pro3.json"
"$W" export outline --robot swhegpro --html "$tmp/pro.html" --json >"$tmp/pro.json"

failed=0
bad() { echo "FAIL: $*"; failed=1; }

# page NAME KIND FRAME_A FRAME_B SHOTS ARGS...: load, requests, console, readout at FRAME_A; with
# SHOTS 3 the pictures at FRAME_A, FRAME_B and FRAME_A again (moved, and the same twice), with 2
# the first two, with 0 none.
page() {
  local name=$1 kind=$2 fa=$3 fb=$4 shots=$5; shift 5
  local url="file://$tmp/$name.html"
  browse "$name-dom" --log-net-log="$tmp/$name.netlog" --dump-dom "$url#frame=$fa" >"$tmp/$name.dom" 2>"$tmp/$name.log" ||
    { bad "$name: chromium failed"; return; }
  local errors requests
  errors="$(console_errors "$tmp/$name.log")"
  [[ -z "$errors" ]] || bad "$name: console messages: $errors"
  requests="$(page_requests "$tmp/$name.netlog" || true)"
  [[ -z "$requests" ]] || bad "$name: network requests: $requests"
  python3 "$here/check_replay.py" built "$tmp/$name.dom" 1 || bad "$name: not built"
  python3 "$here/check_replay.py" readout "$tmp/$name.dom" "$fa" "$kind" "$@" || bad "$name: readout"
  ((shots > 0)) || return 0
  local f list=("$fa:a" "$fb:b")
  ((shots > 2)) && list+=("$fa:c")
  for f in "${list[@]}"; do
    # The virtual time budget lets the page finish its layout and drawing before the capture.
    browse "$name-${f#*:}" --virtual-time-budget=5000 --screenshot="$tmp/$name-${f#*:}.png" --window-size=1000,900 \
      "$url#frame=${f%%:*}" >/dev/null 2>"$tmp/$name-${f#*:}.log" || bad "$name: screenshot failed"
    errors="$(console_errors "$tmp/$name-${f#*:}.log")"
    [[ -z "$errors" ]] || bad "$name: console messages while drawing: $errors"
  done
  local moved same="(not taken)" ink
  read -r _ _ ink < <(python3 "$here/png_ink.py" "$tmp/$name-a.png")
  moved="$(python3 "$here/png_diff.py" "$tmp/$name-a.png" "$tmp/$name-b.png")"
  ((shots > 2)) && same="$(python3 "$here/png_diff.py" "$tmp/$name-a.png" "$tmp/$name-c.png")"
  echo "$name: frames $fa and $fb differ in $moved of the pixels, frame $fa twice in $same; ink $ink"
  python3 -c "import sys; sys.exit(0 if float('$ink') > 0.01 else 1)" || bad "$name: the picture is blank"
  python3 -c "import sys; sys.exit(0 if float('$moved') > 0.003 else 1)" || bad "$name: frames $fa and $fb look the same"
  if ((shots > 2)); then
    python3 -c "import sys; sys.exit(0 if float('$same') <= 0.0005 else 1)" || bad "$name: the same frame gave two pictures"
  fi
}

page climb climb 600 1100 3 "$tmp/climb.csv"
page sim sim 150 400 3 "$tmp/sim.csv"
page pro3 stroke 60 1 2 "$W" swhegpro3
page pro stroke 40 0 0 "$W" swhegpro

# A 20-step climb: the page stays under the stated size and still loads cleanly.
"$W" climb --tread 300 --riser 160 --wheelbase 510 --steps 20 --html "$tmp/big.html" --json >"$tmp/big.json"
size=$(stat -c %s "$tmp/big.html")
frames=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["html"]["frames"])' "$tmp/big.json")
echo "20-step climb: $size bytes, $frames frames (limit $BIG_LIMIT_BYTES bytes)"
((size < BIG_LIMIT_BYTES)) || bad "the 20-step climb page is $size bytes, over $BIG_LIMIT_BYTES"
browse big --dump-dom "file://$tmp/big.html#frame=$((frames - 1))" >"$tmp/big.dom" 2>"$tmp/big.log" || bad "big: chromium failed"
errors="$(console_errors "$tmp/big.log")"
[[ -z "$errors" ]] || bad "big: console messages: $errors"
python3 "$here/check_replay.py" built "$tmp/big.dom" 1 || bad "big: not built"

browse_summary
((failed == 0)) && echo "replay browser test passed"
exit "$failed"
