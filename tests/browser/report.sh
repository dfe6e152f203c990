#!/usr/bin/env bash
# Opens reports/report.html in headless Chromium (issue 12): every figure is in the DOM with an
# inline SVG and drawn paths, the page logs no console errors, and a screenshot is not blank.
# Not skipped without Chromium: scripts/install-deps.sh installs it.
# Usage: report.sh REPORT_DIR
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
report_dir="$(cd "$1" && pwd)"
report="$report_dir/report.html"
[[ -s "$report" ]] || { echo "FAIL: $report is missing (run make reproduce)"; exit 1; }
command -v chromium >/dev/null || { echo "FAIL: chromium not found; scripts/install-deps.sh installs it"; exit 1; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

browse() {  # browse PROFILE_NAME ARGS... : one headless run with a fresh profile
  local profile="$tmp/profile-$1"; shift
  mkdir -p "$profile"
  timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$profile" --enable-logging=stderr --v=0 "$@"
}
console_errors() { grep -E 'CONSOLE|Uncaught|console\.error' "$1" | grep -Eiv ':INFO:CONSOLE.*"(info|log)' || true; }

# The console check must see an error when there is one: a probe page logs one.
printf '<!DOCTYPE html><html><body><p>probe</p><script>console.error("wheelleg-probe-error")</script></body></html>\n' \
  >"$tmp/probe.html"
browse probe --dump-dom "file://$tmp/probe.html" >"$tmp/probe.dom" 2>"$tmp/probe.log" || true
if ! console_errors "$tmp/probe.log" | grep -q "wheelleg-probe-error"; then
  echo "FAIL: Chromium's console log does not reach stderr (probe error not seen)"; cat "$tmp/probe.log"; exit 1
fi

failed=0
browse dom --dump-dom "file://$report" >"$tmp/dom.html" 2>"$tmp/dom.log"
expected=$(ls "$report_dir"/figures/*.svg | wc -l)
python3 "$here/check_dom.py" "$tmp/dom.html" "$expected" || failed=1
errors="$(console_errors "$tmp/dom.log")"
if [[ -n "$errors" ]]; then echo "FAIL: console errors:"; echo "$errors"; failed=1; else echo "no console errors"; fi

browse shot --screenshot="$tmp/shot.png" --window-size=1200,1600 "file://$report" >/dev/null 2>"$tmp/shot.log"
read -r w h ink < <(python3 "$here/png_ink.py" "$tmp/shot.png")
echo "screenshot ${w}x${h}, non-white fraction $ink"
python3 -c "import sys; sys.exit(0 if float('$ink') > 0.01 else 1)" || { echo "FAIL: the screenshot is blank"; failed=1; }
errors="$(console_errors "$tmp/shot.log")"
[[ -z "$errors" ]] || { echo "FAIL: console errors while rendering:"; echo "$errors"; failed=1; }

((failed == 0)) && echo "browser test passed"
exit "$failed"
