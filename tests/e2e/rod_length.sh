#!/usr/bin/env bash
# End-to-end tests of rod-length and rod-table (issue 3).
source "$(dirname "$0")/lib.sh"

for sub in rod-length rod-table; do expect_ok "$sub" --help; done

# rod-length: one JSON object with the documented keys.
expect_ok rod-length --tread 300 --riser 120 --json
expect_json_keys tread_mm riser_mm target_T_mm extension_mm rod_length_mm achieved_T_mm residual_mm status \
  d_extension_d_tread d_extension_d_riser valid_extension_mm solver
expect_json 'd["status"] == "ok" and abs(d["extension_mm"] - 41.7300169) < 1e-6 and abs(d["residual_mm"]) < 1e-9'
expect_json 'abs(d["rod_length_mm"] - 105 - d["extension_mm"]) < 1e-12 and d["valid_extension_mm"] == [0.0, 50.0]'
expect_json 'd["solver"]["converged"] is True and d["solver"]["iterations"] > 0 and "algorithm" in d["solver"]'
expect_ok rod-length --tread 340 --riser 165 --json
expect_json 'd["status"] == "beyond_max_extension" and d["extension_mm"] == 50.0 and d["residual_mm"] < -28'
expect_json 'd["d_extension_d_tread"] == 0 and d["d_extension_d_riser"] == 0'
expect_ok rod-length --tread 260 --riser 165
expect_true "text output names the status" grep -q "beyond_max_extension" "$E2E_OUT"
run rod-length --tread 300 --riser 150 --json; cp "$E2E_OUT" "$E2E_TMP/a.json"
run rod-length --tread 300 --riser 150 --json
expect_true "rod-length output is deterministic" cmp -s "$E2E_OUT" "$E2E_TMP/a.json"

# rod-table: every format, stdout and -o.
expect_ok rod-table --no-climb --tread 240:300:20 --riser 80:165:5 --format csv
expect_true "CSV header" grep -q $'^tread_mm,riser_mm,slope_deg,type,extension_mm,status\r$' "$E2E_OUT"
expect_true "CSV rows" test "$(wc -l < "$E2E_OUT")" -eq $((1 + 4 * 18))
expect_true "CSV on stdout: error on stderr" grep -q "max_bilinear_error_mm = " "$E2E_ERR"
expect_ok rod-table --no-climb --tread 240:300:20 --riser 80:165:5 --format csv -o "$E2E_TMP/t.csv"
expect_true "-o writes nothing on stdout" test ! -s "$E2E_OUT"
expect_true "CSV file" test -s "$E2E_TMP/t.csv"
python3 - "$E2E_TMP/t.csv" <<'PY' && _e2e_ok || _e2e_bad "CSV + sidecar read back"
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
meta = json.load(open(sys.argv[1] + ".meta.json"))
assert len(rows) == 72 == meta["row_count"], len(rows)
assert meta["facts"]["max_bilinear_error_mm"] > 0
assert {r["status"] for r in rows} == {"ok", "beyond_max_extension"}
assert [a["name"] for a in meta["axes"]] == ["tread_mm", "riser_mm"]
PY
expect_ok rod-table --no-climb --tread 240:300:20 --riser 80:165:5 --format json
expect_json 'len(d["rows"]) == 72 and d["meta"]["facts"]["max_bilinear_error_mm"] > 0'
expect_ok rod-table --no-climb --tread 240:300:20 --riser 80:165:5 --format c-header -o "$E2E_TMP/t.h"
expect_true "C header compiles" gcc -std=c99 -Wall -Wextra -Werror -fsyntax-only -include "$E2E_TMP/t.h" -x c /dev/null
expect_true "C header provenance" grep -q "sha256" "$E2E_TMP/t.h"
expect_ok rod-table --no-climb --tread 240:300:20 --riser 80:165:5 --format ros2-yaml
expect_true "YAML parameters" grep -q "ros__parameters:" "$E2E_OUT"
expect_true "YAML states the error" grep -q "max_bilinear_error_mm:" "$E2E_OUT"
run rod-table --no-climb --tread 240:300:20 --riser 80:165:5 --format json; cp "$E2E_OUT" "$E2E_TMP/b.json"
run rod-table --no-climb --tread 240:300:20 --riser 80:165:5 --format json
expect_true "rod-table output is deterministic" cmp -s "$E2E_OUT" "$E2E_TMP/b.json"

# Memory stays flat as the table grows: peak RSS of a 200k-row table vs an 11 x 11 one.
python3 - "$WHEELLEG" "$E2E_TMP" <<'PY' && _e2e_ok || _e2e_bad "rod-table memory grows with the table"
import os, resource, subprocess, sys
exe, tmp = sys.argv[1], sys.argv[2]
# In the sanitizer build, AddressSanitizer's quarantine keeps freed blocks (up to 256 MB), so
# RSS would count every row's freed strings; without it RSS is live memory again.
env = dict(os.environ, ASAN_OPTIONS=os.environ.get("ASAN_OPTIONS", "") + ":quarantine_size_mb=0:thread_local_quarantine_size_kb=0")
def peak_kb(args):
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    subprocess.run([exe, "rod-table", "--no-climb"] + args, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    return max(before, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)
small = peak_kb(["--tread", "240:300:6", "--riser", "80:180:10", "--format", "ros2-yaml", "-o", tmp + "/m1.yaml"])
large = peak_kb(["--tread", "240:450:0.21", "--riser", "80:180:0.5", "--format", "ros2-yaml", "-o", tmp + "/m2.yaml"])
assert large - small < 4096, (small, large)
PY
rm -f "$E2E_TMP"/m1.yaml "$E2E_TMP"/m2.yaml

# run / reproduce include the study.
expect_ok run swhegpro3_rod_length --json
expect_json 'any(c["id"] == "rodlength.status.B1" and c["pass"] for c in d["claims"])'

# Bad input: exit 2, stdout empty, the flag named. An unreachable stair is a status (above).
expect_exit 2 "--tread" rod-length --tread 0 --riser 120
expect_exit 2 "--spoke-reading" rod-length --tread 300 --riser 120 --spoke-reading nope
expect_exit 2 "--tread" rod-length --tread -300 --riser 120
expect_exit 2 "--riser" rod-length --tread 300 --riser nan
expect_exit 2 "--riser" rod-length --tread 300 --riser inf
expect_exit 2 "--riser" rod-length --tread 300
expect_exit 2 "--robot" rod-length --tread 300 --riser 120 --robot swhegpro
expect_exit 2 "--tread.*inverted" rod-table --tread 300:240:10 --riser 80:165:5
expect_exit 2 "--riser.*STEP" rod-table --tread 240:300:10 --riser 80:165:0
expect_exit 2 "--riser.*STEP" rod-table --tread 240:300:10 --riser 80:165:-5
expect_exit 2 "--tread" rod-table --tread 0:300:10 --riser 80:165:5
expect_exit 2 "--tread" rod-table --tread abc --riser 80:165:5
expect_exit 2 "--format.*expected one of" rod-table --tread 240:300:10 --riser 80:165:5 --format xml
expect_exit 2 "--tread: every value must be at most 2000" rod-table --tread 10:10010:0.5 --riser 10:10009:1
expect_exit 2 "--tread/--riser.*1e8" rod-table --tread 10:1010:0.005 --riser 10:1000:1
expect_exit 2 "plainfile/sub" rod-table --tread 240:300:10 --riser 80:165:5 -o "$E2E_TMP/plainfile/sub/t.csv"
touch "$E2E_TMP/plainfile"
expect_exit 2 "plainfile" rod-table --tread 240:300:10 --riser 80:165:5 -o "$E2E_TMP/plainfile/t.csv"
expect_true "no partial files" test -z "$(ls -A "$E2E_TMP" | grep -v -E '^(stdout|stderr|a.json|b.json|t.csv|t.csv.meta.json|t.h|plainfile)$')"
finish
