#!/usr/bin/env bash
# make fuzz: runs every libFuzzer target of the sanitizer build.
#   scripts/run-fuzz.sh BUILD_DIR SECONDS [RUNS] [JOBS]
# Each target starts from its committed seed corpus fuzz/corpus/<target>/ (read only; new
# inputs go to BUILD_DIR/fuzz-work/<target>/). With RUNS, each runs that many inputs instead
# of SECONDS. JOBS targets run at a time (default: the number of cores), each for its own
# SECONDS. A crash, a sanitizer report, a leak or an input slower than 25 s fails the run and
# leaves the input in BUILD_DIR/fuzz-artifacts/; add it to the corpus and a unit test.
set -euo pipefail
build=$1 seconds=$2 runs=${3:-} jobs=${4:-$(nproc 2>/dev/null || echo 2)}
src=$(cd "$(dirname "$0")/.." && pwd)
targets=(robot problem rim_design grid_range attitude_log format_fixed terrain)
mkdir -p "$build/fuzz-artifacts"
limit=(-max_total_time="$seconds")
[[ -n $runs ]] && limit=(-runs="$runs")

fuzz_one() {  # fuzz_one TARGET: runs it, prints one line, exit status 0 = nothing found
  local t=$1 work="$build/fuzz-work/$1" log="$build/fuzz-work/$1.log"
  mkdir -p "$work"
  if "$build/fuzz/fuzz_$t" "${limit[@]}" -timeout=25 -rss_limit_mb=2048 -print_final_stats=1 \
       -artifact_prefix="$build/fuzz-artifacts/$t-" "$work" "$src/fuzz/corpus/$t" >"$log" 2>&1; then
    local execs
    execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
    echo "fuzz_$t: ok, $execs executions"
  else
    echo "fuzz_$t: FAILED (log: $log)"
    tail -n 40 "$log"
    return 1
  fi
}

failed=0
pids=()
for t in "${targets[@]}"; do
  fuzz_one "$t" &
  pids+=($!)
  # At most JOBS at a time: wait for the oldest before starting another.
  if (( ${#pids[@]} >= jobs )); then
    wait "${pids[0]}" || failed=1
    pids=("${pids[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || failed=1; done
exit $failed
