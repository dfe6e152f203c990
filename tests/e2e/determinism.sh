#!/usr/bin/env bash
# Same input -> same bytes (issue 9): two runs of every firmware table format and of
# `reproduce` give byte-identical output (reproduce: see the note at the end).
source "$(dirname "$0")/lib.sh"

same_twice() {  # same_twice LABEL FILE ARGS... (ARGS write FILE; run twice, compare)
  local label=$1 file=$2; shift 2
  rm -f "$file" "$file.meta.json"
  run "$@"
  if [[ $E2E_RC -ne 0 ]]; then _e2e_bad "$label: exit $E2E_RC: $(head -c 300 "$E2E_ERR")"; return; fi
  cp "$file" "$file.first"
  [[ -f $file.meta.json ]] && cp "$file.meta.json" "$file.meta.first"
  run "$@"
  if [[ $E2E_RC -ne 0 ]]; then _e2e_bad "$label: second run exit $E2E_RC"; return; fi
  if ! cmp -s "$file" "$file.first"; then _e2e_bad "$label: two runs differ"; return; fi
  if [[ -f $file.meta.first ]] && ! cmp -s "$file.meta.json" "$file.meta.first"; then
    _e2e_bad "$label: two runs give different sidecars"; return
  fi
  _e2e_ok
}

T=$E2E_TMP
# rod-table with climb verdicts (threaded) in every format, and without.
for fmt in csv json c-header ros2-yaml; do
  same_twice "rod-table $fmt" "$T/rod.$fmt" rod-table --tread 240:300:20 --riser 120:165:15 --format "$fmt" -o "$T/rod.$fmt"
done
same_twice "rod-table --no-climb" "$T/rod-nc.csv" rod-table --tread 200:400:5 --riser 60:200:5 --no-climb -o "$T/rod-nc.csv"
for fmt in csv json c-header ros2-yaml; do
  same_twice "rim-angle table $fmt" "$T/rim.$fmt" rim-angle --table --rod 100:130:0.5 --format "$fmt" -o "$T/rim.$fmt"
  same_twice "gait table $fmt" "$T/gait.$fmt" gait --period-s 1 --stance-s 0.5 --theta-s-deg -30 --theta-f-deg 30 \
    --format "$fmt" -o "$T/gait.$fmt"
done
# stdout tables too.
run rod-table --tread 240:300:20 --riser 120:165:15 --format c-header; cp "$E2E_OUT" "$T/stdout.first"
run rod-table --tread 240:300:20 --riser 120:165:15 --format c-header
expect_true "rod-table c-header on stdout: same bytes" cmp -s "$E2E_OUT" "$T/stdout.first"

# reproduce: not run again here. Its determinism is checked against the suite's one reproduce run
# (fixture `reproduce_fixture`) by Report.CommittedReportMatchesFreshComputation (the committed
# reports/ from another run, byte for byte) and Builtin/ProblemRun.* (every problem re-run in
# another process, its result byte for byte).
finish
