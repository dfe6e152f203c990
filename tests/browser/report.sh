#!/usr/bin/env bash
# Opens reports/report.html in headless Chromium (issues 12, 23): every figure is in the DOM with
# an inline SVG and drawn paths, every replay is built (its view drawn, its controls and
# readout), the page logs no console message and makes no network request (probes prove both
# checks can fail), and a screenshot is not blank.
# Not skipped without Chromium: scripts/install-deps.sh installs it.
# Usage: report.sh REPORT_DIR
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
report_dir="$(cd "$1" && pwd)"
report="$report_dir/report.html"
[[ -s "$report" ]] || { echo "FAIL: $report is missing (run make reproduce)"; exit 1; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
source "$here/lib.sh"
probe_checks

failed=0
browse dom --log-net-log="$tmp/dom.netlog" --dump-dom "file://$report" >"$tmp/dom.html" 2>"$tmp/dom.log"
expected=$(ls "$report_dir"/figures/*.svg | wc -l)
python3 "$here/check_dom.py" "$tmp/dom.html" "$expected" || failed=1
replays=$(ls "$report_dir"/replays/*.csv | wc -l)
python3 "$here/check_replay.py" built "$tmp/dom.html" "$replays" || failed=1
errors="$(console_errors "$tmp/dom.log")"
if [[ -n "$errors" ]]; then echo "FAIL: console errors:"; echo "$errors"; failed=1; else echo "no console errors"; fi
requests="$(page_requests "$tmp/dom.netlog" || true)"
if [[ -n "$requests" ]]; then echo "FAIL: network requests:"; echo "$requests"; failed=1; else echo "no network requests"; fi

browse shot --screenshot="$tmp/shot.png" --window-size=1200,1600 "file://$report" >/dev/null 2>"$tmp/shot.log"
read -r w h ink < <(python3 "$here/png_ink.py" "$tmp/shot.png")
echo "screenshot ${w}x${h}, non-white fraction $ink"
python3 -c "import sys; sys.exit(0 if float('$ink') > 0.01 else 1)" || { echo "FAIL: the screenshot is blank"; failed=1; }
errors="$(console_errors "$tmp/shot.log")"
[[ -z "$errors" ]] || { echo "FAIL: console errors while rendering:"; echo "$errors"; failed=1; }

browse_summary
((failed == 0)) && echo "browser test passed"
exit "$failed"
