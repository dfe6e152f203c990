#!/usr/bin/env bash
# Headless Chromium helpers of the browser tests (report.sh, replay.sh). Source after setting
# $tmp (a scratch folder). Not skipped without Chromium: scripts/install-deps.sh installs it.
command -v chromium >/dev/null || { echo "FAIL: chromium not found; scripts/install-deps.sh installs it"; exit 1; }

# browse PROFILE_NAME ARGS...: one headless run with a fresh profile. WebGL runs on SwiftShader
# (software), opted into explicitly so that Chromium does not log its deprecation notice; every
# compositor stage runs before a screenshot is taken (no tile left unpainted under load). A run
# that fails or hangs (killed after 60 s: a headless capture now and then never finishes on a
# loaded machine) is tried once more with a fresh profile; its stderr stays in the log, so a
# console message of either run still counts. Each run is listed in $tmp/browse-runs.txt.
browse() {
  local name=$1; shift
  local profile="$tmp/profile-$name" out="$tmp/browse-$name.out" try rc t0
  for try in 1 2; do
    rm -rf "$profile" "$out"
    mkdir -p "$profile"
    t0=$SECONDS
    rc=0
    timeout 60 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
      --disable-background-networking --disable-component-update --disable-sync --enable-unsafe-swiftshader \
      --hide-scrollbars --run-all-compositor-stages-before-draw --user-data-dir="$profile" --enable-logging=stderr --v=0 \
      "$@" >"$out" || rc=$?
    echo "$name $try $rc $((SECONDS - t0))" >>"$tmp/browse-runs.txt"
    ((rc == 0)) && break
  done
  cat "$out"
  rm -rf "$profile"
  return "$rc"
}

# browse_summary: how many Chromium runs, their total seconds, and every retried one.
browse_summary() {
  [[ -f "$tmp/browse-runs.txt" ]] || return 0
  awk '{n++; s+=$4; if ($3 != 0) r = r sprintf(" %s (try %s exit %s after %s s)", $1, $2, $3, $4)}
       END {printf "chromium: %d runs, %d s in all; retried:%s\n", n, s, (r == "" ? " none" : r)}' "$tmp/browse-runs.txt"
}

# console_errors LOG: every console message of the page. Chromium logs all levels as INFO, so
# any line counts, except the WebGL implementation's own performance notes ("GL Driver
# Message", from reading the canvas back for a screenshot), which no page script wrote.
console_errors() { grep -E 'CONSOLE|Uncaught|console\.error' "$1" | grep -Eiv ':INFO:CONSOLE.*"(info|log)' | grep -v 'GL Driver Message' || true; }

# page_requests NETLOG: the network requests made for the page (none may be), one URL a line.
page_requests() { python3 "$(dirname "${BASH_SOURCE[0]}")/check_replay.py" net "$1"; }

# The checks must be able to fail: a probe page logs a console error and makes a request.
probe_checks() {
  printf '<!DOCTYPE html><html><body><p>probe</p><img src="http://127.0.0.1:9/wheelleg-probe.png"><script>console.error("wheelleg-probe-error")</script></body></html>\n' \
    >"$tmp/probe.html"
  browse probe --log-net-log="$tmp/probe.netlog" --dump-dom "file://$tmp/probe.html" >"$tmp/probe.dom" 2>"$tmp/probe.log" || true
  if ! console_errors "$tmp/probe.log" | grep -q "wheelleg-probe-error"; then
    echo "FAIL: Chromium's console log does not reach stderr (probe error not seen)"; cat "$tmp/probe.log"; exit 1
  fi
  if ! { page_requests "$tmp/probe.netlog" || true; } | grep -q "wheelleg-probe.png"; then
    echo "FAIL: the net log check does not see the probe page's request"; exit 1
  fi
  echo "probes: a console error and a network request are both detected"
}
