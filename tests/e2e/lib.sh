#!/usr/bin/env bash
# Helpers for CLI end-to-end tests. Each tests/e2e/<name>.sh sources this file and calls
# the expect_* functions; `finish` prints "N passed, N failed" and sets the exit status.
# $WHEELLEG is the binary under test.
set -u
: "${WHEELLEG:?set WHEELLEG to the wheelleg binary}"
E2E_TMP=$(mktemp -d)
trap 'rm -rf "$E2E_TMP"' EXIT
E2E_PASS=0
E2E_FAIL=0
E2E_OUT="$E2E_TMP/stdout"
E2E_ERR="$E2E_TMP/stderr"

_e2e_ok() { E2E_PASS=$((E2E_PASS + 1)); }
_e2e_bad() { E2E_FAIL=$((E2E_FAIL + 1)); echo "FAIL: $*" >&2; }

# run ARGS...: runs the binary, keeping stdout, stderr and the exit status in E2E_RC.
run() { "$WHEELLEG" "$@" >"$E2E_OUT" 2>"$E2E_ERR"; E2E_RC=$?; }

# expect_progress NAME ARGS...: progress (issue 12). Run in a pipe, the command writes nothing
# to stderr; with stderr on a pseudo-terminal (tests/pty_stderr.py) it draws the bar
# "NAME [####--] done/total  ETA|done in", completes it, and its stdout is byte-identical.
expect_progress() {
  local name=$1; shift
  local tag=progress_$E2E_PASS$E2E_FAIL
  run "$@"
  if [[ $E2E_RC -ne 0 ]]; then _e2e_bad "expected exit 0: $* (got $E2E_RC: $(head -c 300 "$E2E_ERR"))"; return; fi
  if [[ -s $E2E_ERR ]]; then _e2e_bad "stderr not empty in a pipe: $* ($(head -c 200 "$E2E_ERR"))"; return; fi
  cp "$E2E_OUT" "$E2E_TMP/$tag.pipe"
  if ! python3 "$(dirname "${BASH_SOURCE[0]}")/../pty_stderr.py" "$E2E_TMP/$tag.tty" -- "$WHEELLEG" "$@" >"$E2E_TMP/$tag.out"; then
    _e2e_bad "failed with stderr on a terminal: $*"; return
  fi
  if ! grep -aqE "$name \[[#-]{30}\] [0-9]+/[0-9]+  (ETA|done in)" "$E2E_TMP/$tag.tty"; then
    _e2e_bad "no progress bar on a terminal: $* ($(head -c 200 "$E2E_TMP/$tag.tty"))"; return
  fi
  if ! grep -aqE "$name \[#{30}\] ([0-9]+)/\1  done in" "$E2E_TMP/$tag.tty"; then
    _e2e_bad "progress bar never completes: $*"; return
  fi
  if ! cmp -s "$E2E_TMP/$tag.pipe" "$E2E_TMP/$tag.out"; then _e2e_bad "stdout changed by the terminal: $*"; return; fi
  _e2e_ok
}

# expect_ok ARGS...: exit 0.
expect_ok() {
  run "$@"
  if [[ $E2E_RC -eq 0 ]]; then _e2e_ok; else _e2e_bad "expected exit 0: $* (got $E2E_RC: $(head -c 300 "$E2E_ERR"))"; fi
}

# expect_exit CODE PATTERN ARGS...: exit CODE, stdout empty, stderr matches PATTERN (grep -E).
expect_exit() {
  local code=$1 pattern=$2; shift 2
  run "$@"
  if [[ $E2E_RC -ne $code ]]; then _e2e_bad "expected exit $code: $* (got $E2E_RC)"; return; fi
  if [[ -s $E2E_OUT ]]; then _e2e_bad "stdout not empty on error: $*"; return; fi
  if ! grep -Eq -- "$pattern" "$E2E_ERR"; then _e2e_bad "stderr of '$*' lacks /$pattern/: $(head -c 300 "$E2E_ERR")"; return; fi
  _e2e_ok
}

# expect_json_keys KEY...: the last stdout is exactly one JSON object holding every KEY.
expect_json_keys() {
  if python3 - "$E2E_OUT" "$@" <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))
assert isinstance(doc, dict), "not an object"
missing = [k for k in sys.argv[2:] if k not in doc]
assert not missing, "missing keys %s" % missing
PY
  then _e2e_ok; else _e2e_bad "JSON keys $* in: $(head -c 300 "$E2E_OUT")"; fi
}

# expect_json EXPR: a Python expression over `d` (the last stdout's JSON) is true.
expect_json() {
  if python3 - "$E2E_OUT" "$1" <<'PY'
import json, sys, math
d = json.load(open(sys.argv[1]))
assert eval(sys.argv[2]), sys.argv[2]
PY
  then _e2e_ok; else _e2e_bad "JSON check '$1' on: $(head -c 300 "$E2E_OUT")"; fi
}

# expect_true DESCRIPTION COMMAND...: a shell check.
expect_true() {
  local what=$1; shift
  if "$@"; then _e2e_ok; else _e2e_bad "$what"; fi
}

finish() {
  echo "$E2E_PASS passed, $E2E_FAIL failed"
  [[ $E2E_FAIL -eq 0 ]]
}
